# The design the generated-header property test flies (generated_command_finiteness_test.cpp):
# rotor limits, the saturation switching function and the control filter on, so that the
# clipping and filter paths of the generated code are exercised too.
controller:
  switching: saturation
  boundary_layer: 0.05
  max_tilt: 0.8
  control_filter: {enabled: true, bandwidth: 8.0}
codegen:
  namespace: hostile_double
  scalar: double
vehicle:
  preset: paper
  max_rotor_speed: 1900
