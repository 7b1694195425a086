name: g
input:
  source: scripted:files/bad_moves.csv
blocks:
  - {name: main, trials: [slow]}
