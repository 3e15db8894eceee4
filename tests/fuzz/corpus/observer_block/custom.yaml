observer:
  model: custom
  A: [[0, 1], [0, -0.005]]
  B: [[0], [1]]
  C: [[1, 0], [0, 1]]
  E: [[0], [1]]
  gamma: [[20]]
  law: adaptive
  objective: decay_rate
  decay_rate: 0.5
  pole_region: {disk_center: -5, disk_radius: 5, sector_half_angle_deg: 45}
