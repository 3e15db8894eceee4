# The paper's design, as a rotorforge spec: "Robust Backstepping Sliding Mode Control and
# Observer-Based Fault Estimation for a Quadrotor UAV" (Chen et al., IEEE TIE 63(8), 2016).
# This file is built into the tool: `rotorforge design` without a SPEC uses it, and
# `rotorforge spec --print` prints it as a starting point. Every key is documented in
# docs/spec.md. The vehicle block is the `paper` preset written out (docs/vehicles.md): a spec
# gives every physical vehicle key or names a preset; any other key left out takes its default.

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
  max_rotor_speed: 1924               # rad/s, thrust-to-weight 2.25 (ERRATA "values the paper leaves out")
  min_rotor_speed: 0
  frame: plus                         # rotor 1 at +x, 2 at -y, 3 at -x, 4 at +y (eq. 10)

plant:
  model: design                       # design (eq. 9) | rigid_body (2b) and (4) exactly
  actuators: clipped                  # clipped: the rotors get the prioritised allocation within their limits;
                                      # ideal: any Omega^2, negative too (the paper; examples/paper-original.yaml)

simulation:
  duration: 20.0                      # s
  step: 0.001                         # RK4 step, s
  initial_state: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
  window: [5.0, 20.0]                 # metrics window, s
  seed: 1                             # noise of scenario III

controller:                           # Section III; starting gains for the tuner (docs/tuning.md)
  # The pole-placement rule's gains for this vehicle (tuning.start: rule, docs/tuning.md):
  # bandwidth sqrt(A_i / 0.01 rad) from the torque authority A = [1.57, 1.57, 0.30] rad/s^2.
  c: [12.5, 12.5, 5.5]
  k: [0.052, 0.052, 0.01]
  eta: [12.5, 12.5, 5.5]              # proportional reaching term U_i += eta_i s_i
  rho: [2.1, 2.1, 2.1, 2.1, 2.1, 2.1]
  integral: [1.1, 1.1, 1.1]           # integral action on the position errors (1/s^2)
  integral_limit: 1.0
  thrust_scaling: true                # v2, v4 scaled by the z integral's thrust estimate (mass errors)
  k_bs: [12.5, 12.5, 5.5]             # standard backstepping, for comparison
  switching: saturation               # sign (as printed) | saturation | tanh
  boundary_layer: 0.021
  command_filter: {frequency: 3.1, damping: 1.0, feedforward_frequency: 50}   # the rest / the reference's own angle
  desired_angle: raw                  # attitude error on the raw desired angle, as the paper's text
  tilt_yaw: measured
  yaw_governor: {acceleration: 0.1, frequency: 1.1}   # a third of the yaw authority, runtime/yaw_governor.hpp
  reference_ramp: 5.0                 # s, from the start state onto the reference
  max_tilt: 0.5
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
  parameters: [c, eta, rho, integral, command_filter.frequency, command_filter.feedforward_frequency]
  bounds:                             # wider than the key table's: the tuner ends at c = 40 and a 5 rad/s filter
    c: [0.5, 100]
    command_filter.frequency: [1, 200]

observer:                             # Section IV, take-off fault estimation
  model: takeoff                      # (58)-(60) with ERRATA item 12; takeoff-printed for (59) as printed
  requirements:                       # what the designed observer must do without noise (Figs. 9, 10);
    step_settling_time: 1.0           # s, each fault step within 5 %; the design meets both at the
    sine_rms_error: 0.005             # least cost under measurement_noise (docs/observer.md)

codegen:
  namespace: paper_bsmc
  scalar: double
