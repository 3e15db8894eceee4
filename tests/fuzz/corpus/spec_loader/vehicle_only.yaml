vehicle:
  mass: 1.5
  inertia: [0.02, 0.02, 0.04]
  arm_length: 0.25
