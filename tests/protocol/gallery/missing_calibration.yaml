name: g
input:
  calibration: files/nowhere.yaml
blocks:
  - {name: main, trials: [slow]}
