// Software-in-the-loop flight: the generated controller (header sil_controller.hpp, namespace
// sil; from the design.json given as SIL_DESIGN, or from examples/paper.yaml) flies the
// paper's reference {cos t, sin t, 0.5 t, sin 0.5 t} (Section V.A) against rotorforge's
// simulated plant, in scenario I (the nominal vehicle) and scenario II (plant inertia 25 %
// below nominal). Prints the tracking metrics over the window [5, 20] s; exits with 1 when a
// run diverges or its RMS position error exceeds kMaxRmsPositionError.
#include <cstdio>
#include <string>

#include "design/sim/scenario.hpp"
#include "design/sim/simulator.hpp"
#include "in_the_loop.hpp"
#include "runtime/vehicle.hpp"
#include "sil_controller.hpp"

namespace {

// The spec's starting gains track the helix to about 2 cm on both scenarios, the tuned ones
// to about 1.2 cm; 5 cm leaves room for other gains while still catching a controller that
// does not track.
constexpr double kMaxRmsPositionError = 0.05;  // [m]

}  // namespace

int main() {
  // examples/paper.yaml is Table 1, case 1: the vehicle the controller was designed for and
  // the nominal plant of the scenarios.
  const rotorforge::VehicleParams<double> vehicle = rotorforge::paper_vehicle<double>();
  rotorforge::sim::SimulationOptions options;
  options.step = 1e-3;                                  // RK4 step of the plant [s]
  options.control_period = sil::Controller::kSamplePeriod;
  options.window = {5.0, 20.0};
  options.trace_period = 0.0;
  options.controller_name = "generated sil::Controller";

  int failures = 0;
  std::printf("%-10s %14s %14s %14s %14s  %s\n", "scenario", "rms_pos [m]", "max_pos [m]", "rms_yaw [rad]",
              "final_pos [m]", "verdict");
  for (const char* name : {"paper-I", "paper-II"}) {
    const rotorforge::sim::Scenario* scenario =
        rotorforge::sim::find_scenario(rotorforge::sim::builtin_scenarios(), name);
    if (!scenario) {
      std::fprintf(stderr, "sil_flight: rotorforge has no scenario %s\n", name);
      return 2;
    }
    in_the_loop::Flown<sil::Controller, sil::Reference, sil::Scalar> controller;
    const rotorforge::sim::SimulationResult r = rotorforge::sim::simulate(*scenario, vehicle, controller, options);
    const rotorforge::sim::Metrics& m = r.metrics;
    const bool ok = !m.divergence.diverged && m.rms_position_error <= kMaxRmsPositionError;
    const std::string verdict = m.divergence.diverged ? "DIVERGED: " + m.divergence.reason
                                                      : (ok ? "ok" : "RMS error above the bound");
    std::printf("%-10s %14.6f %14.6f %14.6f %14.6f  %s\n", name, m.rms_position_error, m.max_position_error,
                m.rms_yaw_error, m.final_position_error, verdict.c_str());
    if (!ok) ++failures;
  }
  std::printf("bound: RMS position error <= %.3f m over [5, 20] s\n", kMaxRmsPositionError);
  return failures == 0 ? 0 : 1;
}
