name: g
seed: -1
version: [1, 2]
blocks:
  - {name: main, trials: [slow]}
