#include "design/tuning/scenario_set.hpp"

#include <cstdio>
#include <random>

#include "design/common/errors.hpp"

namespace rotorforge::tuning {

namespace {

// A uniform draw in [0, 1) from the top 53 bits. std::mt19937_64's sequence is fixed by the
// standard, while std::uniform_real_distribution's mapping is not: this one is the same
// with every standard library.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

std::vector<sim::Scenario> monte_carlo_draws(const sim::Scenario& base, int count, std::uint64_t seed,
                                             const PerturbationRanges& r) {
  std::mt19937_64 rng(seed);
  std::vector<sim::Scenario> out;
  for (int i = 0; i < count; ++i) {
    sim::Scenario s = base;
    for (double& j : s.inertia_scale) j = r.inertia_min + (r.inertia_max - r.inertia_min) * unit(rng);
    s.mass_scale = r.mass_min + (r.mass_max - r.mass_min) * unit(rng);
    s.noise.seed = rng();
    s.name = "mc-" + std::to_string(i + 1);
    char d[160];
    std::snprintf(d, sizeof d, "%s with inertia x [%.3f, %.3f, %.3f], mass x %.3f, noise seed %llu",
                  base.name.c_str(), s.inertia_scale[0], s.inertia_scale[1], s.inertia_scale[2],
                  s.mass_scale, static_cast<unsigned long long>(s.noise.seed));
    s.description = d;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<sim::Scenario> tuning_scenarios(const spec::Spec& spec) {
  const spec::TuningSettings& t = spec.tuning;
  std::vector<sim::Scenario> out;
  for (const std::string& name : t.scenarios) {
    const sim::Scenario* s = sim::find_scenario(spec.scenarios, name);
    if (!s) throw InputError(spec.file, t.line, "tuning.scenarios", "no scenario named `" + name + "`");
    out.push_back(*s);
  }
  if (t.monte_carlo > 0) {
    const sim::Scenario* base = sim::find_scenario(spec.scenarios, "paper-III");
    if (!base) throw InputError(spec.file, t.line, "tuning.monte_carlo", "the draws need the scenario paper-III");
    for (sim::Scenario& s : monte_carlo_draws(*base, t.monte_carlo, t.seed)) out.push_back(std::move(s));
  }
  if (out.empty())
    throw InputError(spec.file, t.line, "tuning.scenarios", "the cost needs at least one scenario (or tuning.monte_carlo > 0)");
  return out;
}

}  // namespace rotorforge::tuning
