name: g
input:
  source: hid:044G:1
blocks:
  - {name: main, trials: [slow]}
