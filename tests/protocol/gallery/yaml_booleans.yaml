name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - id: agree
    type: likert
    prompt: Do you agree?
    points: 5
    labels: [no, "yes"]
