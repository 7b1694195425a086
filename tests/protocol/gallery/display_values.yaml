name: g
display:
  size: [1024]
  background: grey
  units: pixels
  monitor: {width_cm: 0}
blocks:
  - {name: main, trials: [slow]}
