// The scenarios of the tuning cost: tuning.scenarios as the spec defines them, then
// tuning.monte_carlo seeded draws of plant perturbations around scenario III (Section V.A:
// inertia scaled per axis uniformly in [0.75, 1.45], the span of scenarios II and III, mass
// scaled in [0.9, 1.1], each draw with its own noise seed). Everything is derived from
// tuning.seed, so a spec and a seed give the same set on every machine.
#pragma once

#include <cstdint>
#include <vector>

#include "design/sim/scenario.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::tuning {

struct PerturbationRanges {
  double inertia_min = 0.75, inertia_max = 1.45;
  double mass_min = 0.9, mass_max = 1.1;
};

// The named scenarios (InputError naming tuning.scenarios for an unknown name), then the
// draws, named mc-1, mc-2, ... Throws InputError when the set is empty.
std::vector<sim::Scenario> tuning_scenarios(const spec::Spec& spec);

// `count` draws based on `base`, from a generator seeded with `seed`.
std::vector<sim::Scenario> monte_carlo_draws(const sim::Scenario& base, int count, std::uint64_t seed,
                                             const PerturbationRanges& ranges = {});

}  // namespace rotorforge::tuning
