# yaml-language-server: $schema=../schemas/profile.schema.json
# Slow: every emotion attacks and decays at 3 % per frame-rule step, i.e.
# 10 / 0.03 = 333 frames = 5.6 s from neutral to the apex at 60 Hz. The curve
# is linear so that only the timing differs from fast (dimension: speed).
name: slow
description: Sluggish face - all emotions attack and decay at 3 %, linear curves.
defaults:
  inc: 0.03
  dec: 0.03
  curve: linear
