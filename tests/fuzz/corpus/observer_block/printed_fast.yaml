observer:
  model: takeoff-printed
  law: fast
  sigma: 5
  gamma: 10
