name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: duration, type: slider, prompt: "How long?"}
  - {id: my answer, type: slider, prompt: "What?"}
