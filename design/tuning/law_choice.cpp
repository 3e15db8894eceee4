#include "design/tuning/law_choice.hpp"

#include <algorithm>
#include <cstdio>

namespace rotorforge::tuning {

const TuningResult* LawChoice::result_for(runs::ControllerKind k) const {
  for (const TuningResult& r : results)
    if (r.controller == k) return &r;
  return nullptr;
}

std::vector<std::string> other_law_parameters(const std::vector<std::string>& parameters) {
  const bool backstepping = std::find(parameters.begin(), parameters.end(), "k_bs") != parameters.end();
  std::vector<std::string> out;
  bool placed = false;
  for (const std::string& p : parameters) {
    const bool own = backstepping ? p == "k_bs" : (p == "k" || p == "eta" || p == "boundary_layer");
    if (!own) {
      out.push_back(p);
      continue;
    }
    if (placed) continue;
    placed = true;
    if (backstepping) {
      out.push_back("k");
      out.push_back("eta");
    } else {
      out.push_back("k_bs");
    }
  }
  return out;
}

LawChoice tune_laws(const spec::Spec& spec,
                    const std::function<void(const std::string&, const TuningProgress&)>& progress,
                    const runs::TakeoffObserverGains* observer, const verify::ProcessGroup& group) {
  LawChoice choice;
  auto run = [&](const spec::Spec& s) {
    // The law follows from the gain list (tuner.hpp); its name labels the progress.
    const bool bs = std::find(s.tuning.parameters.begin(), s.tuning.parameters.end(), "k_bs") != s.tuning.parameters.end();
    const std::string law = bs ? "backstepping" : "bsmc";
    choice.results.push_back(tune(s, [&](const TuningProgress& p) { if (progress) progress(law, p); }, observer, group));
  };
  run(spec);
  const std::vector<std::string> other = other_law_parameters(spec.tuning.parameters);
  if (spec.tuning.compare_laws && other != spec.tuning.parameters) {
    spec::Spec s = spec;
    s.tuning.parameters = other;
    run(s);
  }
  if (choice.results.size() == 1) {
    choice.reason = "Only the law of tuning.parameters was tuned (tuning.compare_laws is false).";
    return choice;
  }
  const TuningResult& a = choice.results[0];
  const TuningResult& b = choice.results[1];
  choice.chosen = b.final.cost < a.final.cost ? 1 : 0;
  const TuningResult& w = choice.results[choice.chosen];
  const TuningResult& l = choice.results[1 - choice.chosen];
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "Both laws tuned on the same scenarios and cost: %s reached %.4g, %s %.4g; the design ships %s, "
                "the lower cost (%.3gx).",
                runs::to_string(a.controller), a.final.cost, runs::to_string(b.controller), b.final.cost,
                runs::to_string(w.controller), w.final.cost > 0 ? l.final.cost / w.final.cost : 0.0);
  choice.reason = buf;
  return choice;
}

}  // namespace rotorforge::tuning
