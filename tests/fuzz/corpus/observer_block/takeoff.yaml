observer:
  model: takeoff
