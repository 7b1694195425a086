format: padlab-calibration
axes:
  x: {usage: x, dead_zone: 5}
