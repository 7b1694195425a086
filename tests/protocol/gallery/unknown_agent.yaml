name: g
agents:
  Anna: {profile: slow}
  Bert: {profile: fast}
blocks:
  - {name: main, trials: [Anna, Berta]}
