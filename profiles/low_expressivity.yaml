# yaml-language-server: $schema=../schemas/profile.schema.json
# Low expressivity: the face moves at the neutral speed but never reaches the
# apex. The curve rises gently and caps at 0.4 of the full expression at the
# corner (B(1) = 0.4), so even the largest gesture shows a subdued face.
# Control points: slope 0.6 at N = 0 (x1 = 0.5, y1 = 0.3), flattening
# towards the cap. Pair with high_expressivity (dimension: expressivity).
name: low_expressivity
description: Subdued face - curves capped at 40 % of the apex, medium rates.
defaults:
  inc: 0.3
  dec: 0.3
  curve: [[0, 0], [0.5, 0.3], [1, 0.4]]
