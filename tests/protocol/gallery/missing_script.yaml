name: g
input:
  source: scripted:files/nothing.csv
blocks:
  - {name: main, trials: [slow]}
