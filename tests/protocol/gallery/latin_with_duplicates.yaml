name: g
blocks:
  - name: main
    trials: [slow, fast, slow]
    order: latin_square
