name: g
agents:
  A: {profile: slow}
  B: {profile: fast}
blocks:
  - {name: main, trials: [A, slow]}
