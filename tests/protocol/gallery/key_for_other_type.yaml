name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: s, type: slider, prompt: "How?", points: 7}
