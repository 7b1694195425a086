# yaml-language-server: $schema=../schemas/profile.schema.json
# The practice / reference profile: the face follows the stick faithfully.
# Linear curves (target = activation) and medium rates: 10 / 0.3 = 33 frames,
# about 0.56 s from neutral to the full expression at 60 Hz, and the same back.
name: neutral
description: Reference for practice trials - linear curves, medium attack and decay.
defaults:
  inc: 0.3
  dec: 0.3
  curve: linear
