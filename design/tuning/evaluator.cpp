#include "design/tuning/evaluator.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "design/common/errors.hpp"

namespace rotorforge::tuning {

namespace {

// FNV-1a over the points' bits: the ranks compare it to check that they evaluate the same
// points (the same optimiser path). Two doubles of 32 bits each, exact in a double.
void append_points_fingerprint(const std::vector<std::vector<double>>& xs, std::vector<double>& out) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](const void* data, std::size_t n) {
    const unsigned char* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ULL;
  };
  const std::uint64_t count = xs.size();
  mix(&count, sizeof count);
  for (const std::vector<double>& x : xs) {
    const std::uint64_t n = x.size();
    mix(&n, sizeof n);
    if (n > 0) mix(x.data(), x.size() * sizeof(double));
  }
  out.push_back(static_cast<double>(h >> 32));
  out.push_back(static_cast<double>(h & 0xffffffffULL));
}


std::string evaluation_failure_text(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "an unknown exception";
  }
}

}  // namespace

Evaluator::Evaluator(const spec::Spec& spec, const std::vector<sim::Scenario>& scenarios,
                     const DecisionSpace& space, const CostSettings& cost, runs::ControllerKind controller,
                     ThreadPool& pool, const runs::TakeoffObserverGains* observer,
                     const verify::ProcessGroup& group)
    : spec_(spec), scenarios_(scenarios), space_(space), cost_(cost), pool_(pool), group_(group) {
  run_options_.controller = controller;
  run_options_.plant = spec.plant;
  run_options_.record_trace = false;  // the metrics are all the cost needs
  observed_options_ = run_options_;
  observed_options_.observer = observer;
}

PointResult Evaluator::evaluate(const std::vector<double>& x) const {
  return evaluate_batch({x}).front();
}

std::vector<PointResult> Evaluator::evaluate_batch(const std::vector<std::vector<double>>& xs) const {
  const std::size_t S = scenarios_.size();
  std::vector<ControllerGains<double>> gains;
  gains.reserve(xs.size());
  for (const std::vector<double>& x : xs) gains.push_back(space_.decode(x, spec_.controller.gains));

  std::vector<ScenarioCost> runs(xs.size() * S);
  auto fly = [&](std::size_t job) {
    const std::size_t p = job / S, s = job % S;
    const sim::Scenario& sc = scenarios_[s];
    const bool faulty = sc.fault.kind != sim::FaultSpec::Kind::kNone;
    const sim::SimulationResult r =
        runs::run_scenario(spec_, gains[p], sc, faulty ? observed_options_ : run_options_);
    runs[job] = scenario_cost(r.metrics, sc.duration, cost_, sc.noise.enabled);
    runs[job].scenario = sc.name;
  };
  if (group_.size() == 1) {
    pool_.run(runs.size(), fly);
  } else {
    const long total = static_cast<long>(runs.size());
    long first = 0, count = 0;
    group_.block(total, first, count);
    try {
      pool_.run(static_cast<std::size_t>(count), [&](std::size_t i) { fly(static_cast<std::size_t>(first) + i); });
    } catch (...) {
      const std::exception_ptr e = std::current_exception();
      std::cerr << "rotorforge: rank " << group_.rank() << " of " << group_.size()
                << " failed in a tuning evaluation: " << evaluation_failure_text(e) << "; stopping every rank\n";
      group_.abort(exit_code_of(e));
    }
    // This rank's block: the fingerprint of the points, then its runs in job order.
    std::vector<double> mine;
    append_points_fingerprint(xs, mine);
    for (long j = first; j < first + count; ++j) pack_scenario_cost(runs[static_cast<std::size_t>(j)], mine);
    const std::vector<double> all = group_.all_gather(mine);
    std::size_t at = 0;
    for (int r = 0; r < group_.size(); ++r) {
      if (all.size() < at + 2 || std::memcmp(all.data() + at, mine.data(), 2 * sizeof(double)) != 0) {
        std::cerr << "rotorforge: rank " << group_.rank() << " of " << group_.size() << " evaluates other points than rank "
                  << r << " (the ranks lost lockstep; every rank must run the same rotorforge on the same kind of "
                     "machine); stopping every rank\n";
        group_.abort(3);
      }
      at += 2;
      long f = 0, c = 0;
      verify::ProcessGroup::block_of(total, r, group_.size(), f, c);
      for (long j = f; j < f + c; ++j) runs[static_cast<std::size_t>(j)] = unpack_scenario_cost(all, at);
    }
  }
  simulations_ += static_cast<long>(runs.size());

  std::vector<PointResult> out(xs.size());
  for (std::size_t p = 0; p < xs.size(); ++p) {
    PointResult& r = out[p];
    r.scenarios.assign(runs.begin() + static_cast<long>(p * S), runs.begin() + static_cast<long>((p + 1) * S));
    r.cost = aggregate_cost(r.scenarios, cost_.aggregate);
    r.stable = true;
    for (const ScenarioCost& c : r.scenarios) {
      r.stable = r.stable && !c.diverged;
      r.peak_tilt = std::max(r.peak_tilt, c.max_tilt);
      r.peak_rotor_speed = std::max(r.peak_rotor_speed, c.max_rotor_speed);
    }
  }
  return out;
}

}  // namespace rotorforge::tuning
