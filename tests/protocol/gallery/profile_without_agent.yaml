name: g
agents:
  A: {profile: slow}
blocks:
  - {name: main, profiles: [slow, fast]}
