observer:
  model: custom
  A: [[0, 1], [0, 0]]
