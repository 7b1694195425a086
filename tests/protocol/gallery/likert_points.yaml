name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: s, type: likert, prompt: "How?", points: 20}
