# yaml-language-server: $schema=../schemas/profile.schema.json
# Negative: the agent favours negative emotions. Fear, distress, anger and
# reproach react like neutral (linear, 30 %). The positive emotions attack
# slowly (5 %: 200 frames = 3.3 s to the apex) and their curve stays at zero
# until N = 0.6 (control points at y = 0 up to x = 0.6): a positive expression
# shows only for a large gesture held for a while. They decay at the normal
# rate so the face falls back quickly. Mirror of positive (dimension: valence).
name: negative
description: Favours negative emotions - positive ones attack slowly and need large gestures.
defaults:
  inc: 0.3
  dec: 0.3
  curve: linear
groups:
  positive:
    inc: 0.05
    curve: [[0, 0], [0.6, 0], [0.8, 0.1], [1, 1]]
