// The verification stage of `rotorforge design`: every scenario flown again with the final
// gains, both controllers, on the design and the rigid-body plants; the observer read back
// from design.json and certified again; the figures of the report drawn from these runs.
#pragma once

#include <string>
#include <vector>

#include "design/runs/observed_controller.hpp"
#include "design/runs/run_scenario.hpp"
#include "design/sim/metrics.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::cli {

struct FaultEstimationRow {
  std::string scenario, law;
  double rms_error = 0, max_error = 0, rms_altitude_error = 0;
  std::vector<double> settling_times;
};

// Chattering of the shipped switching function against the sign law of (19) at the same
// gains, same scenario and plant: total variation of U1..U3 over the metrics window, each
// axis relative to its torque authority.
struct ChatteringRow {
  std::string scenario;
  double shipped = 0, sign = 0;  // sum_i TV(U_i) / A_i
  double ratio() const { return sign > 0 ? shipped / sign : 0.0; }
};

struct Verification {
  std::vector<sim::Metrics> rows;  // scenario x controller x plant
  int diverged_runs = 0;
  std::vector<FaultEstimationRow> faults;  // the take-off scenarios with both laws
  std::vector<ChatteringRow> chattering;   // noise-free tuning scenarios, design plant, bsmc
  bool certificate_checked = false, certificate_passed = false;
  std::string certificate_reason;
  std::vector<std::string> plots;  // PNG file names written into the plot folder
};

// The runs of the tuning set, with the shipped law, that are not flyable: diverged, or
// (noise-free scenarios) with rotor requests beyond the limits after simulation.transient.
// One line each, naming the scenario, plant and reason.
std::vector<std::string> unflyable_runs(const Verification& v, const spec::Spec& spec,
                                        runs::ControllerKind shipped = runs::ControllerKind::kBsmc);

// plot_dir: where traces for the plots and the PNGs go (the staging folder); the traces used
// for plotting are written as <scenario>_<controller>.csv next to them. final_spec holds the
// shipped law's gains; other_gains, when given, are the gains tuned for the other law, with
// which that law flies its rows (without them both laws fly final_spec's gains).
Verification verify_design(const spec::Spec& final_spec, const std::string& design_json,
                           const runs::TakeoffObserverGains* observer, const std::string& plot_dir,
                           runs::ControllerKind shipped = runs::ControllerKind::kBsmc,
                           const ControllerGains<double>* other_gains = nullptr);

}  // namespace rotorforge::cli
