// Test-only closed loop: a runtime Controller<T> flying the test plant on the paper's
// Section V reference, and the metrics the tests assert on.
#ifndef ROTORFORGE_TESTS_RUNTIME_CLOSED_LOOP_HPP
#define ROTORFORGE_TESTS_RUNTIME_CLOSED_LOOP_HPP

#include <cmath>
#include <complex>
#include <limits>

#include "runtime/controller.hpp"
#include "tests/runtime/test_plant.hpp"

namespace rotorforge {
namespace testing {

// The controller configuration for Table 1 case 1 with the default gains.
template <class T>
ControllerConfig<T> paper_config(T sample_period = T(0.001)) {
  ControllerConfig<T> c{};
  c.vehicle = paper_vehicle<T>();
  c.gains = default_gains<T>();
  c.switching = Switching::kSign;
  c.law = AttitudeLaw::kSlidingMode;
  c.control_filter = false;
  c.sample_period = sample_period;
  c.max_rotor_speed = std::numeric_limits<T>::infinity();
  c.max_tilt = T(1.2);
  c.min_vertical_acceleration = T(0.1) * c.vehicle.gravity;
  return c;
}

// The built-in spec's kind of setting (docs/tuning.md): the attitude error on the raw desired
// angle, the tilt from the measured yaw, saturation switching and the pole-placement gains
// for Table 1's vehicle (c = eta = [12.5, 12.5, 5.5], k = 0.05, rho = 2.1).
inline ControllerConfig<double> builtin_kind_config() {
  ControllerConfig<double> c = paper_config<double>();
  c.switching = Switching::kSaturation;
  c.desired_angle_raw = true;
  c.tilt_from_measured_yaw = true;
  for (int i = 0; i < 3; ++i) {
    c.gains.c[i] = c.gains.eta[i] = i < 2 ? 12.5 : 5.5;
    c.gains.k[i] = 0.05;
  }
  c.gains.boundary_layer = 0.021;
  for (double& r : c.gains.rho) r = 2.1;
  return c;
}

// The RMS tracking error a command filter of natural frequency wn leaves on the paper's helix
// (derived in controller_tracking_test.cpp): its lag 2 zeta / wn on the 1 m/s^2 centripetal
// acceleration seen from the yawing frame (RMS sqrt(9/8)), through the position-error dynamics
// z'' + (rho1 + rho2) z' + (1 + rho1 rho2) z = delta at 1 rad/s.
inline double lag_error_estimate(const ControllerGains<double>& g, double wn) {
  const double rho1 = g.rho[0], rho2 = g.rho[1];
  const std::complex<double> s(0.0, 1.0);
  const double gain = 1.0 / std::abs(s * s + (rho1 + rho2) * s + 1.0 + rho1 * rho2);
  return 2.0 * g.filter_damping / wn * std::sqrt(9.0 / 8.0) * gain;
}

struct TrackingResult {
  double rms_position_error = 0.0;  // over the window
  double max_position_error = 0.0;  // over the window
  double rms_yaw_error = 0.0;       // over the window
  double saturated_fraction = 0.0;  // samples with kStatusRotorSaturated, whole run
  bool finite = true;
};

// How the plant receives the command.
enum class Actuation {
  kInputs,  // U1..U4 into (9) directly, as in the paper (no rotor limits)
  kRotors   // the clipped Omega_i^2 through the plant's own mixer (physical)
};

// Flies the reference from hover at the origin for `duration` seconds; errors are taken
// over [window_start, duration]. The plant's mass is plant_mass_scale times the
// controller's model's.
template <class T>
TrackingResult fly_paper_reference(const ControllerConfig<T>& config, Actuation actuation,
                                   double duration = 20.0, double window_start = 5.0,
                                   double plant_mass_scale = 1.0) {
  Controller<T> controller(config);
  VehicleParams<double> plant_vehicle = paper_vehicle<double>();
  plant_vehicle.mass *= plant_mass_scale;
  const TestPlant plant(plant_vehicle);
  const double h = static_cast<double>(config.sample_period);
  const int steps = static_cast<int>(std::lround(duration / h));
  double x[12] = {};
  TrackingResult out;
  double sum_e2 = 0.0, sum_yaw2 = 0.0;
  int in_window = 0, saturated = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = k * h;
    const Reference<double> r = paper_reference(t);
    T xs[12];
    for (int i = 0; i < 12; ++i) xs[i] = static_cast<T>(x[i]);
    const Command<T> cmd = controller.update(xs, reference_cast<Reference<T>>(r));
    if (cmd.status & kStatusRotorSaturated) ++saturated;
    if (t >= window_start) {
      const double ex = r.position[0] - x[kX], ey = r.position[1] - x[kY];
      const double ez = r.position[2] - x[kZ];
      const double e = std::sqrt(ex * ex + ey * ey + ez * ez);
      sum_e2 += e * e;
      if (e > out.max_position_error) out.max_position_error = e;
      const double eyaw = r.yaw - x[kPsi];
      sum_yaw2 += eyaw * eyaw;
      ++in_window;
    }
    if (actuation == Actuation::kInputs) {
      double u[4];
      for (int i = 0; i < 4; ++i) u[i] = static_cast<double>(cmd.u[i]);
      plant.step_inputs(x, u, static_cast<double>(controller.diagnostics().gyro_speed), h);
    } else {
      double w[4];
      for (int i = 0; i < 4; ++i) w[i] = static_cast<double>(cmd.rotor_speed_squared[i]);
      plant.step_rotors(x, w, h);
    }
    for (int i = 0; i < 12; ++i) out.finite = out.finite && std::isfinite(x[i]);
    if (!out.finite) break;
  }
  out.rms_position_error = in_window > 0 ? std::sqrt(sum_e2 / in_window)
                                         : std::numeric_limits<double>::infinity();
  out.rms_yaw_error = in_window > 0 ? std::sqrt(sum_yaw2 / in_window)
                                    : std::numeric_limits<double>::infinity();
  if (!out.finite) out.rms_position_error = std::numeric_limits<double>::infinity();
  out.saturated_fraction = static_cast<double>(saturated) / steps;
  return out;
}

}  // namespace testing
}  // namespace rotorforge

#endif  // ROTORFORGE_TESTS_RUNTIME_CLOSED_LOOP_HPP
