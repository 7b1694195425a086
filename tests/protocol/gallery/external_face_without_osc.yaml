name: g
blocks:
  - {name: main, trials: [slow]}
streams:
  external_face: true
