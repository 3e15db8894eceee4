// A runtime ControllerConfig<double> in another scalar type (float for the embedded build),
// every field: the vehicle with its rotor layout and motor model, every gain, every setting.
// The benchmarks and the tests that fly a float controller beside the double one use it, so
// that both fly the same controller.
#pragma once

#include "runtime/controller.hpp"

namespace rotorforge {

template <class T>
ControllerConfig<T> config_cast(const ControllerConfig<double>& d) {
  ControllerConfig<T> c{};
  const VehicleParams<double>& v = d.vehicle;
  c.vehicle.mass = T(v.mass);
  c.vehicle.arm_length = T(v.arm_length);
  c.vehicle.thrust_coefficient = T(v.thrust_coefficient);
  c.vehicle.drag_torque_coefficient = T(v.drag_torque_coefficient);
  c.vehicle.rotor_inertia = T(v.rotor_inertia);
  c.vehicle.gravity = T(v.gravity);
  c.vehicle.motor_time_constant = T(v.motor_time_constant);
  c.vehicle.thrust_curve = T(v.thrust_curve);
  for (int i = 0; i < 3; ++i) {
    c.vehicle.inertia[i] = T(v.inertia[i]);
    c.vehicle.rotational_drag[i] = T(v.rotational_drag[i]);
    c.vehicle.translational_drag[i] = T(v.translational_drag[i]);
  }
  for (int i = 0; i < 4; ++i) {
    c.vehicle.rotor_position[i][0] = T(v.rotor_position[i][0]);
    c.vehicle.rotor_position[i][1] = T(v.rotor_position[i][1]);
    c.vehicle.rotor_spin[i] = T(v.rotor_spin[i]);
    c.vehicle.rotor_thrust_coefficient[i] = T(v.rotor_thrust_coefficient[i]);
    c.vehicle.rotor_drag_torque_coefficient[i] = T(v.rotor_drag_torque_coefficient[i]);
  }
  const ControllerGains<double>& g = d.gains;
  for (int i = 0; i < 3; ++i) {
    c.gains.c[i] = T(g.c[i]);
    c.gains.k[i] = T(g.k[i]);
    c.gains.k_bs[i] = T(g.k_bs[i]);
    c.gains.eta[i] = T(g.eta[i]);
    c.gains.integral[i] = T(g.integral[i]);
  }
  for (int i = 0; i < 6; ++i) c.gains.rho[i] = T(g.rho[i]);
  c.gains.boundary_layer = T(g.boundary_layer);
  c.gains.filter_frequency = T(g.filter_frequency);
  c.gains.feedforward_frequency = T(g.feedforward_frequency);
  c.gains.filter_damping = T(g.filter_damping);
  c.gains.control_filter_bandwidth = T(g.control_filter_bandwidth);
  c.switching = d.switching;
  c.law = d.law;
  c.control_filter = d.control_filter;
  c.sample_period = T(d.sample_period);
  c.max_rotor_speed = T(d.max_rotor_speed);
  c.min_rotor_speed = T(d.min_rotor_speed);
  c.max_tilt = T(d.max_tilt);
  c.min_vertical_acceleration = T(d.min_vertical_acceleration);
  c.desired_angle_raw = d.desired_angle_raw;
  c.tilt_from_measured_yaw = d.tilt_from_measured_yaw;
  c.thrust_scaling = d.thrust_scaling;
  c.reference_ramp = T(d.reference_ramp);
  c.integral_limit = T(d.integral_limit);
  for (int i = 0; i < 3; ++i) c.acceleration_limit[i] = T(d.acceleration_limit[i]);
  c.yaw_governor_frequency = T(d.yaw_governor_frequency);
  return c;
}

}  // namespace rotorforge
