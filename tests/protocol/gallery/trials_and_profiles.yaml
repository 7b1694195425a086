name: g
blocks:
  - name: main
    trials: [slow]
    profiles: [fast]
