name: g
blocks:
  - name: main
    trials: [slow, fast, fast]
    constraints: {no_immediate_repeat: true}
