name: g
blocks:
  - {name: main, trials: [slow]}
trial:
  duration: 10
  min_duration: 12
  end: either
