{vehicle: {mass: 2.0, inertia: [1.25, 1.25, 2.5]}, simulation: {duration: 5, step: 0.002, window: [1, 5]}, controller: {sample_period: 0.004, switching: tanh, boundary_layer: 0.1}}
