name: broken
defaults:
  inc: 2
  dec: 0.3
  curve: linear
