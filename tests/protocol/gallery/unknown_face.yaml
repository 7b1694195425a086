name: g
agents:
  A: {profile: slow, face: roundd}
blocks:
  - {name: main, trials: [A]}
