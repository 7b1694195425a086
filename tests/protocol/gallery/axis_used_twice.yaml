name: g
input:
  axis_map: {pleasure: x, arousal: -x}
blocks:
  - {name: main, trials: [slow]}
