name: g
blocks:
  - name: main
    trials: [slow]
    repetitions: 3
    order: latin_square
    constraints: {no_immediate_repeat: true}
