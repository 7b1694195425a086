name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: s, type: slider, prompt: "How?", min: 1, max: 1}
