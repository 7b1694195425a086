name: g
blocks:
  - name: main
    trials: [slow, slow, slow, fast]
    order: random
    constraints: {no_immediate_repeat: true}
