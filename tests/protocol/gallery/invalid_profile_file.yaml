name: g
agents:
  A: {profile: files/broken_profile.yaml}
blocks:
  - {name: main, trials: [A]}
