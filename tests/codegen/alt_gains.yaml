# A second design for the code-generation tests: other gains, saturation switching, the
# control filter on, no observer, its own namespace. Compiled next to the paper's header to
# show that two generated controllers coexist in one program.
controller:
  c: [3.0, 3.0, 2.5]
  k: [0.4, 0.4, 0.2]
  rho: [1.5, 2.5, 1.5, 2.5, 2.0, 3.0]
  k_bs: [2.0, 2.0, 2.0]
  switching: saturation
  boundary_layer: 0.1
  command_filter: {frequency: 25.0, damping: 0.9}
  control_filter: {enabled: true, bandwidth: 8.0}
  sample_period: 0.002

simulation:
  step: 0.001

codegen:
  namespace: alt_ctrl
  scalar: double
vehicle:
  preset: paper
  max_rotor_speed: 1924.0
