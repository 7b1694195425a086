name: g
agents:
  A: 3
  B: {profile: slow, colour: red}
blocks:
  - {name: main, trials: [B]}
