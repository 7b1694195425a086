name: g
blocks:
  - {name: main, trials: [slow], repetitions: 3}
questions:
  - {id: which, type: choice, prompt: Which one, options: profiles}
