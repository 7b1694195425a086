name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - id: pick
    type: choice
    prompt: Which?
    options:
      - {id: a, label: First}
      - {id: a, label: Second}
      - {id: c, label: First}
