name: g
blokcs:
  - {name: main, trials: [slow]}
