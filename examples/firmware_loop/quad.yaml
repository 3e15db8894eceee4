# The vehicle of the firmware-loop example: a 450-class X quadrotor (PX4 SIH's defaults,
# docs/vehicles.md) with a convex thrust curve, so that the normalised motor commands differ
# from the thrust fractions. The gains are a design's (below), written here so that
# `rotorforge generate` renders them without a tuning run.
vehicle:
  preset: generic-450
  thrust_curve: 0.3                   # PX4 THR_MDL_FAC

controller:
  # The design's gains (rotorforge design with tuning.scenarios [paper-I-offset, paper-I],
  # budget 40), rounded to 4 digits.
  c: [39.65, 39.65, 13.05]
  k: [0.4589, 0.4589, 0.4789]
  eta: [10.0, 10.0, 10.0]
  rho: [7.581, 6.548, 7.581, 6.548, 20.31, 17.62]
  integral: [0.6944, 0.6944, 0.6944]
  k_bs: [10.0, 10.0, 10.0]
  boundary_layer: 0.02681
  command_filter: {frequency: 8.0, damping: 1.0}
  yaw_governor: {acceleration: 2.18, frequency: 1.0}
  reference_ramp: 2.0                 # s, from the vehicle's state onto the reference
  sample_period: 0.002                # 500 Hz

codegen:
  namespace: quad
  scalar: float
