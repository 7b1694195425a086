name: my study
blocks:
  - {name: main, trials: [slow]}
