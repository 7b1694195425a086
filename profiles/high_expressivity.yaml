# yaml-language-server: $schema=../schemas/profile.schema.json
# High expressivity: a small gesture already shows a strong expression. The
# curve's first handle (0.15, 0.9) makes it rise steeply (slope 6 at N = 0)
# and it reaches the full apex at the corner (B(1) = 1); B(0.3) is about 0.67.
# Same medium rates as neutral, so only the amplitude differs from
# low_expressivity (dimension: expressivity).
name: high_expressivity
description: Strong face - reaches the apex early in the gesture, medium rates.
defaults:
  inc: 0.3
  dec: 0.3
  curve: [[0, 0], [0.15, 0.9], [1, 1]]
