// A Monte Carlo campaign: every draw flies every scenario of verification.scenarios with the
// spec's controller (its gains; the fault observer when a scenario has a fault) on the draw's
// plant (its mass, inertia, drag, rotors and their lag, wind, noise, start) and is judged
// by the pass criteria. A draw's outcome is a function of (spec, seed, draw index) alone, and
// results are stored by index, so the answer does not depend on threads, ranks or order.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "design/runs/run_scenario.hpp"
#include "design/sim/simulator.hpp"
#include "design/spec/spec.hpp"
#include "design/verify/draw_parameters.hpp"

namespace rotorforge::verify {

// What one scenario of a draw gave (the metrics the criteria and the summary read).
struct ScenarioOutcome {
  double rms_position_error = 0, max_position_error = 0, final_position_error = 0;
  double saturation_after_transient = 0, max_tilt = 0, max_rotor_speed = 0;
  bool diverged = false;
  double divergence_time = 0;  // [s]; 0 when it did not diverge

  static constexpr int kSize = 8;
  static const std::array<const char*, kSize>& names();
};

// Failure bits of a draw (draws.csv `failed`): which criteria some scenario missed.
enum FailureBit : unsigned {
  kFailDiverged = 1u << 0,
  kFailRms = 1u << 1,
  kFailMaxError = 1u << 2,
  kFailSaturation = 1u << 3,
};
std::string failure_text(unsigned bits);  // "diverged|rms|max|saturation" or "" when it passed

struct DrawResult {
  long index = 0;
  DrawParameters parameters;
  std::vector<ScenarioOutcome> scenarios;  // in verification.scenarios order
  unsigned failures = 0;
  bool passed() const noexcept { return failures == 0; }
  // The worst over scenarios (a diverged scenario counts as infinite error).
  double worst_rms() const noexcept;
  double worst_max_error() const noexcept;
  double worst_saturation() const noexcept;

  // Flat form for merging across processes: index, failures, parameters, outcomes.
  static std::size_t flat_size(std::size_t scenario_count) noexcept;
  void flatten(double* out) const noexcept;
  static DrawResult unflatten(const double* in, std::size_t scenario_count);
};

// How the controller flies: the spec's law with its gains, on the spec's plant, with the
// observer for scenarios with a fault (null: none needed or none designed), and for the
// rotor-loss scenarios the all-rotor observer a design.json shipped (null: the one designed
// for the spec's vehicle, as `simulate` without --design flies).
struct CampaignSetup {
  const spec::Spec* spec = nullptr;
  const runs::TakeoffObserverGains* observer = nullptr;
  const runs::RotorObserverGains* rotor_observer = nullptr;
  model::PlantModel plant = model::PlantModel::kDesign;
  std::uint64_t seed = 1;
};

ScenarioOutcome outcome_of(const sim::Metrics& m) noexcept;
unsigned judge(const ScenarioOutcome& o, const spec::VerificationSettings& v) noexcept;

// Flies draw `index` alone on the scalar engine. With traces (for --draw K), `traces` gets
// each scenario's full run.
DrawResult run_draw(const CampaignSetup& setup, long index, std::vector<sim::SimulationResult>* traces = nullptr);

// Called after each finished draw with (done, total); from worker threads, one at a time.
using DrawProgress = std::function<void(long done, long total)>;

// Flies draws [first, first + count) on `threads` threads (0: one per core), each thread
// flying batches of sim::kBatchLanes draws on the batched engine (runs::run_scenario_batch);
// the result holds them in index order, each with the numbers run_draw gives it.
std::vector<DrawResult> run_draws(const CampaignSetup& setup, long first, long count, int threads,
                                  const DrawProgress& progress = {});

}  // namespace rotorforge::verify
