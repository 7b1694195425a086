name: g
agents:
  A: {profile: slwo}
blocks:
  - {name: main, trials: [A]}
