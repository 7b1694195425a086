# PADlab face "Ada": the default agent. Geometry factors scale the base head
# (1.0 = base); colours are sRGB in [0, 1]. See docs/face.md for every key.
face:
  name: Ada
  description: Default agent - medium proportions, light skin, blue-grey eyes, brown hair.
  geometry:
    width: 1.0
    height: 1.0
    depth: 1.0
    lower_face: 1.0
    jaw_width: 1.0
    nose_length: 1.0
    mouth_width: 1.0
    lip_fullness: 1.0
    eye_size: 1.0
    hair_volume: 1.1
    hair_length: 0.45
    spacing_mm: 3.0
  skin:
    tone: [0.80, 0.60, 0.49]
    lip_tone: [0.65, 0.39, 0.37]
  eyes:
    iris: [0.30, 0.42, 0.55]
  brows:
    colour: [0.16, 0.11, 0.07]
  hair:
    colour: [0.22, 0.14, 0.08]
