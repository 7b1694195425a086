# yaml-language-server: $schema=../schemas/profile.schema.json
# Positive: the agent favours positive emotions. Joy, relief, satisfaction and
# admiration react like neutral (linear, 30 %). The negative emotions attack
# slowly (5 %: 200 frames = 3.3 s to the apex) and their curve stays at zero
# until N = 0.6: a negative expression shows only for a large gesture held for
# a while. Mirror of negative (dimension: valence).
name: positive
description: Favours positive emotions - negative ones attack slowly and need large gestures.
defaults:
  inc: 0.3
  dec: 0.3
  curve: linear
groups:
  negative:
    inc: 0.05
    curve: [[0, 0], [0.6, 0], [0.8, 0.1], [1, 1]]
