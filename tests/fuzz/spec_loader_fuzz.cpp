// libFuzzer target: spec::load_spec_text on arbitrary bytes. Beyond the parser contract
// (fuzz_contract.hpp), a spec that loads must hold what the key table promises to every
// later stage: positive, finite masses, inertias, steps and durations, and a window whose
// end is after its start (docs/spec.md; the simulator divides by these); scenario names that
// are plain names and descriptions without control characters (they reach file names and
// gnuplot scripts); and step counts within the limits (design/common/limits.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "design/common/limits.hpp"
#include "design/common/text_checks.hpp"
#include "design/spec/spec.hpp"
#include "tests/fuzz/fuzz_contract.hpp"

namespace {

bool positive_finite(double v) { return std::isfinite(v) && v > 0.0; }

void check_loaded(const rotorforge::spec::Spec& s) {
  bool ok = positive_finite(s.vehicle.mass) && positive_finite(s.vehicle.gravity) &&
            positive_finite(s.simulation.step) && positive_finite(s.simulation.duration) &&
            positive_finite(s.controller.sample_period) && s.simulation.window[1] > s.simulation.window[0];
  for (double j : s.vehicle.inertia) ok = ok && positive_finite(j);
  double total = 0;
  for (const auto& sc : s.scenarios) {
    ok = ok && positive_finite(sc.duration) && rotorforge::name_problem(sc.name).empty() &&
         rotorforge::text_problem(sc.description).empty() &&
         sc.duration / s.simulation.step <= rotorforge::limits::kMaxStepsPerRun;
    total += sc.duration / s.simulation.step;
  }
  ok = ok && total <= rotorforge::limits::kMaxStepsPerSpec && rotorforge::spec::tuning_work_problem(s).empty();
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  rotorforge::fuzz::expect_contract("fuzz.yaml", [&] { check_loaded(rotorforge::spec::load_spec_text(text, "fuzz.yaml")); });
  return 0;
}
