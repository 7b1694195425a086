name: g
agents:
  A: {profile: slow}
  B: {profile: slow, face: round}
blocks:
  - {name: main, profiles: [slow]}
