name: g
blocks:
  - {name: main, trials: [slow]}
trial:
  duration: 10
  end: button
