// The benchmarks' common starting point: the built-in paper spec (examples/paper.yaml,
// Table 1 case 1, sign switching, 1 ms RK4 step and sample period), its scenarios, and the
// runtime controller configuration it gives for scenario paper-I.
#pragma once

#include "design/sim/scenario.hpp"
#include "design/spec/spec.hpp"
#include "runtime/controller.hpp"

namespace rotorforge::bench {

// Loaded once; every benchmark sees the same spec.
const spec::Spec& paper_spec();
// The spec's scenario of that name (paper-I, paper-II, paper-III, ...).
const sim::Scenario& paper_scenario(const char* name);
// The sliding-mode controller of Section III configured as run_scenario does for paper-I.
ControllerConfig<double> paper_controller_config();

// The same configuration in another scalar type (float for the embedded build).
template <class T>
ControllerConfig<T> cast_config(const ControllerConfig<double>& d) {
  ControllerConfig<T> c{};
  const VehicleParams<double>& v = d.vehicle;
  c.vehicle.mass = static_cast<T>(v.mass);
  c.vehicle.arm_length = static_cast<T>(v.arm_length);
  c.vehicle.thrust_coefficient = static_cast<T>(v.thrust_coefficient);
  c.vehicle.drag_torque_coefficient = static_cast<T>(v.drag_torque_coefficient);
  c.vehicle.rotor_inertia = static_cast<T>(v.rotor_inertia);
  c.vehicle.gravity = static_cast<T>(v.gravity);
  for (int i = 0; i < 3; ++i) {
    c.vehicle.inertia[i] = static_cast<T>(v.inertia[i]);
    c.vehicle.rotational_drag[i] = static_cast<T>(v.rotational_drag[i]);
    c.vehicle.translational_drag[i] = static_cast<T>(v.translational_drag[i]);
    c.gains.c[i] = static_cast<T>(d.gains.c[i]);
    c.gains.k[i] = static_cast<T>(d.gains.k[i]);
    c.gains.k_bs[i] = static_cast<T>(d.gains.k_bs[i]);
  }
  for (int j = 0; j < 6; ++j) c.gains.rho[j] = static_cast<T>(d.gains.rho[j]);
  c.gains.boundary_layer = static_cast<T>(d.gains.boundary_layer);
  c.gains.filter_frequency = static_cast<T>(d.gains.filter_frequency);
  c.gains.feedforward_frequency = static_cast<T>(d.gains.feedforward_frequency);
  c.gains.filter_damping = static_cast<T>(d.gains.filter_damping);
  c.gains.control_filter_bandwidth = static_cast<T>(d.gains.control_filter_bandwidth);
  c.switching = d.switching;
  c.law = d.law;
  c.control_filter = d.control_filter;
  c.sample_period = static_cast<T>(d.sample_period);
  c.max_rotor_speed = static_cast<T>(d.max_rotor_speed);
  c.max_tilt = static_cast<T>(d.max_tilt);
  c.min_vertical_acceleration = static_cast<T>(d.min_vertical_acceleration);
  return c;
}

}  // namespace rotorforge::bench
