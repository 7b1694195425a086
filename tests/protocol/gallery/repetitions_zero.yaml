name: g
blocks:
  - {name: main, trials: [slow], repetitions: 0}
