name: g
seed: 1
seed: 2
blocks:
  - {name: main, trials: [slow]}
