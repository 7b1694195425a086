name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: s, type: slider, prompt: "How?", ticks: [0, 0.5, 1], labels: [low, mid, high, max]}
