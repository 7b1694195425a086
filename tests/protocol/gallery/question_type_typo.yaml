name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: s, type: slidr, prompt: "How?"}
