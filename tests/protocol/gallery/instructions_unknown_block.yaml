name: g
blocks:
  - {name: main, trials: [slow]}
instructions:
  blocks:
    mian: Here we go.
