# The eight emotions at the corners of the Pleasure-Arousal-Dominance cube.
#
# Signs follow Courgeon, Martin & Jacquemin (AAMAS 2008), Figure 4: the
# negative emotions on the P- face, each mirrored on the P+ face. They agree
# with ALMA's OCC->PAD table (Gebhard 2005) except that ALMA puts relief and
# satisfaction in the same octant. Every emotion below must be listed once;
# a study may move an emotion to another vector (any non-zero point of the
# cube), and the model, logs and analysis follow this file.
emotions:
  fear:         [-1,  1, -1]
  distress:     [-1, -1, -1]
  anger:        [-1,  1,  1]
  reproach:     [-1, -1,  1]
  joy:          [ 1,  1,  1]
  relief:       [ 1, -1,  1]
  satisfaction: [ 1, -1, -1]
  admiration:   [ 1,  1, -1]
