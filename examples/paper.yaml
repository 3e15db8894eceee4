# The paper's design, as a rotorforge spec: "Robust Backstepping Sliding Mode Control and
# Observer-Based Fault Estimation for a Quadrotor UAV" (Chen et al., IEEE TIE 63(8), 2016).
# This file is built into the tool: `rotorforge design` without a SPEC uses it, and
# `rotorforge spec --print` prints it as a starting point. Every key is documented in
# docs/spec.md; a key left out takes its default.

vehicle:                              # Table 1, case 1; ERRATA.md defaults for the rest
  mass: 2.0                           # kg
  arm_length: 0.2                     # m
  thrust_coefficient: 2.98e-6         # kappa, N s^2/rad^2
  drag_torque_coefficient: 1.14e-7    # tau, N m s^2/rad^2
  inertia: [1.25, 1.25, 2.5]          # Jx, Jy, Jz, kg m^2
  rotor_inertia: 3.357e-5             # J_r, kg m^2
  rotational_drag: [0.012, 0.012, 0.012]   # d_phi, d_theta, d_psi
  translational_drag: [0.01, 0.01, 0.01]   # d_x, d_y, d_z
  gravity: 9.81

plant:
  model: design                       # design (eq. 9) | rigid_body (2b) and (4) exactly
  actuators: ideal                    # ideal (no rotor limits, as the paper) | clipped to [0, max_rotor_speed^2]

simulation:
  duration: 20.0                      # s
  step: 0.001                         # RK4 step, s
  initial_state: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  window: [5.0, 20.0]                 # metrics window, s
  seed: 1                             # noise of scenario III

controller:                           # Section III; starting gains for the tuner
  c: [2.0, 2.0, 2.0]
  k: [0.3, 0.3, 0.3]
  rho: [2.0, 2.0, 2.0, 2.0, 2.0, 2.0]
  k_bs: [1.0, 1.0, 1.0]               # standard backstepping, for comparison
  switching: sign                     # sign (as printed) | saturation | tanh
  boundary_layer: 0.05
  command_filter: {frequency: 20.0, damping: 1.0}
  control_filter: {enabled: false, bandwidth: 8.0}
  sample_period: 0.001

tuning:
  global_algorithm: crs2
  local_algorithm: bobyqa
  budget: 1200                        # cost evaluations (about a minute on 2 cores)
  seed: 1
  scenarios: [paper-I, paper-I-offset, paper-II, paper-II-filtered, paper-III]   # with an initial offset, so the reaching phase counts
  monte_carlo: 2
  aggregate: mean
  chattering_weight: 1.0e-6           # sign switching chatters by design; weigh tracking first
  parameters: [c, k, rho, command_filter.frequency]   # boundary_layer has no effect with sign switching

observer:                             # Section IV, take-off fault estimation
  model: takeoff                      # (58)-(60) with ERRATA item 12; takeoff-printed for (59) as printed

codegen:
  namespace: paper_bsmc
  scalar: double
