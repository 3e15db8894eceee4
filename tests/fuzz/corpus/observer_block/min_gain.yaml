observer:
  model: takeoff
  objective: min_gain
  pole_region: {disk_center: -3, disk_radius: 2.5}
