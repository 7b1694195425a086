name: g
blocks:
  - name: main
    profiles: [slow, fast]
    order: rand
