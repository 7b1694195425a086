name: g
blocks: []
