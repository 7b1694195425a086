name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: rating, type: slider, prompt: "How much?"}
  - {id: rating, type: likert, prompt: "How much again?"}
