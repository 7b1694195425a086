name: g
blocks:
  - {name: main, trials: [slow]}
questions:
  - {id: speed, type: slider, prompt: "How fast?"}
  - {id: speed_rt, type: slider, prompt: Clash}
