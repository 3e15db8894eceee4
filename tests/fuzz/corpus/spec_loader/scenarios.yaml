simulation:
  duration: 3.0
  window: [0.5, 3.0]
  seed: 7
scenarios:
  - name: hover-noisy
    description: hover at 1 m with noise on x and z
    duration: 2.0
    initial_state: [0.1, 0, -0.1, 0, 0, 0, 0, 0, 0, 0, 0, 0]
    reference: {type: hover, point: [0, 0, 1], yaw: 0.3}
    noise: {enabled: true, power: 0.01, sample_time: 0.01, clip: 0.5, channels: [x, z], seed: 3}
  - name: climb-steps
    base: climb-step-fault
    mass_scale: 1.2
    inertia_scale: [0.75, 0.75, 1.45]
    fault: {type: steps, times: [0, 1, 2], levels: [0, 1.5, 0.5]}
  - name: sine
    reference: {type: climb, point: [1, 1, 2], climb_rate: 0.4}
    fault: {type: sine, amplitude: 0.5, frequency: 2}
    control_filter: true
    fault_compensation: true
