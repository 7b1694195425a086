name: g
blocks:
  - {name: main, trials: [slow]}
  - {name: main, trials: [fast]}
