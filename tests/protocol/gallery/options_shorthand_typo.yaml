name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: pick, type: choice, prompt: "Which?", options: profile}
