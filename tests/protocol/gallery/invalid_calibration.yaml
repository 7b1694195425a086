name: g
input:
  calibration: files/broken_calibration.yaml
blocks:
  - {name: main, trials: [slow]}
