// Fault-tolerant take-off (Section IV and V.B): the vehicle climbs to 5 m and hovers while
// an additive thrust fault follows the steps of Fig. 9 (1, then 1.5 from 7 s, 0.5 after
// 20 s, in m/s^2). The generated FaultObserver estimates the fault from the altitude and
// climb rate with the take-off model (58)-(60), y = [z, dz], u = U4 - g, and the generated
// Controller subtracts the estimate from U4. Prints the fault-estimation errors and the
// altitude error with and without the compensation; exits with 1 when a run diverges, when
// the estimate does not settle after every step of the fault within kMaxSettlingTime, or
// when the compensated take-off misses the reference by more than kMaxAltitudeRmsError.
#include <cstdio>
#include <string>

#include "design/sim/scenario.hpp"
#include "design/sim/simulator.hpp"
#include "in_the_loop.hpp"
#include "runtime/vehicle.hpp"
#include "takeoff_controller.hpp"

namespace {

// Settling: |f - f_hat| back within 5 % of the step's size (design/sim/metrics.hpp). The
// paper's observer settles in about 2.8 s after each step.
constexpr double kMaxSettlingTime = 5.0;  // [s]
// RMS altitude error over [5, 30] s with the estimate subtracted from U4: about 2.6 cm,
// against about 23 cm without it.
constexpr double kMaxAltitudeRmsError = 0.05;  // [m]

struct FaultTolerantTakeoff {
  takeoff::Controller controller;
  takeoff::FaultObserver observer;
  bool compensate = true;
  double gravity = 9.81;

  rotorforge::Command<double> update(const double (&x)[12], const rotorforge::Reference<double>& r) {
    // The estimate of the previous sample: what is known when this command is computed.
    controller.set_thrust_fault_estimate(compensate ? observer.fault_estimate()[0] : 0.0);
    const takeoff::Command c = controller.update(x, rotorforge::reference_cast<takeoff::Reference>(r));
    const double y[2] = {x[rotorforge::kZ], x[rotorforge::kDZ]};
    const double u[1] = {c.u[3] - gravity};  // (58): the commanded U4 less gravity
    observer.update(y, u);
    return in_the_loop::to_simulator(c);
  }
  // The simulator records f and f_hat for the metrics when the controller has this.
  double fault_estimate() const { return observer.fault_estimate()[0]; }
};

}  // namespace

int main() {
  const rotorforge::VehicleParams<double> vehicle = rotorforge::paper_vehicle<double>();
  const rotorforge::sim::Scenario* scenario =
      rotorforge::sim::find_scenario(rotorforge::sim::builtin_scenarios(), "climb-step-fault");
  if (!scenario) {
    std::fprintf(stderr, "takeoff_fault: rotorforge has no scenario climb-step-fault\n");
    return 2;
  }
  rotorforge::sim::SimulationOptions options;
  options.step = 1e-3;
  options.control_period = takeoff::Controller::kSamplePeriod;
  options.window = {5.0, scenario->duration};
  options.trace_period = 0.0;
  options.controller_name = "generated takeoff::Controller + FaultObserver";

  int failures = 0;
  std::printf("%-14s %16s %16s %18s  %s\n", "compensation", "fault_rms [m/s2]", "fault_max [m/s2]",
              "rms_altitude [m]", "fault settling times [s]");
  for (const bool compensate : {false, true}) {
    FaultTolerantTakeoff loop;
    loop.compensate = compensate;
    loop.gravity = vehicle.gravity;
    const rotorforge::sim::SimulationResult r = rotorforge::sim::simulate(*scenario, vehicle, loop, options);
    const rotorforge::sim::Metrics& m = r.metrics;
    std::string settling;
    for (double t : m.fault_settling_times) {
      char text[32];
      std::snprintf(text, sizeof text, "%.2f ", t);  // nan: never settled
      settling += text;
    }
    if (m.divergence.diverged) settling += "DIVERGED: " + m.divergence.reason;
    std::printf("%-14s %16.6f %16.6f %18.6f  %s\n", compensate ? "on" : "off", m.fault_rms_error,
                m.fault_max_error, m.rms_altitude_error, settling.c_str());
    bool settled = !m.fault_settling_times.empty();
    for (double t : m.fault_settling_times) settled = settled && t <= kMaxSettlingTime;  // false for NaN
    if (m.divergence.diverged || !settled) ++failures;
    if (compensate && !(m.rms_altitude_error <= kMaxAltitudeRmsError)) ++failures;
  }
  std::printf("bounds: every fault step settles within %.1f s; with compensation, RMS altitude error <= %.2f m\n",
              kMaxSettlingTime, kMaxAltitudeRmsError);
  return failures == 0 ? 0 : 1;
}
