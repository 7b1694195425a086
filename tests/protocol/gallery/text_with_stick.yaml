name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: note, type: text, prompt: "Comments?", response: stick}
