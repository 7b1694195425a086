# yaml-language-server: $schema=../schemas/profile.schema.json
# Fast: every emotion attacks and decays at 100 %, i.e. 10 frames = 0.17 s
# from neutral to the apex at 60 Hz (the paper's fastest setting). Linear
# curve, so only the timing differs from slow (dimension: speed).
name: fast
description: Snappy face - all emotions attack and decay at 100 %, linear curves.
defaults:
  inc: 1.0
  dec: 1.0
  curve: linear
