name: g
input:
  source: joystik
blocks:
  - {name: main, trials: [slow]}
