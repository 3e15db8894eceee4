#include "design/cli/common_options.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <nlohmann/json.hpp>

#include "codegen/design_file.hpp"
#include "codegen/observer_from_spec.hpp"
#include "design/common/bounded_read.hpp"
#include "design/common/errors.hpp"
#include "design/common/limits.hpp"
#include "design/common/output_dir.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/lmi/observer_yaml.hpp"
#include "design/observer/selection_json.hpp"
#include "design/spec/key_table.hpp"

namespace rotorforge::cli {

namespace {

// Reads gain `name` (table path controller.<name>) of `n` entries into out.
void read_gain(const nlohmann::json& block, const std::string& name, double* out, int n, const std::string& file) {
  const spec::KeyInfo* k = spec::find_key("controller." + name);
  const nlohmann::json* v = &block;
  std::string rest = name;
  for (std::size_t dot; (dot = rest.find('.')) != std::string::npos; rest = rest.substr(dot + 1)) {
    const std::string head = rest.substr(0, dot);
    if (!v->contains(head) || !(*v)[head].is_object()) return;  // absent: keep the spec's value
    v = &(*v)[head];
  }
  if (!v->contains(rest)) return;
  const nlohmann::json& g = (*v)[rest];
  const std::string field = "controller." + name;
  auto check = [&](const nlohmann::json& e) {
    if (!e.is_number()) throw InputError(file, 0, field, "expected a number");
    const double x = e.get<double>();
    if (!std::isfinite(x)) throw InputError(file, 0, field, "expected a finite number");
    const std::string why = k ? spec::bounds_violation(*k, x, e.dump()) : "";
    if (!why.empty()) throw InputError(file, 0, field, why);
    return x;
  };
  if (n == 1) {
    out[0] = check(g);
    return;
  }
  if (!g.is_array() || static_cast<int>(g.size()) != n)
    throw InputError(file, 0, field, "expected a list of " + std::to_string(n) + " numbers");
  for (int i = 0; i < n; ++i) out[i] = check(g[i]);
}

}  // namespace

void apply_gains_json(spec::Spec& s, const std::string& json_text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {  // syntax errors and number overflow
    throw InputError(file, 0, "(syntax)", std::string("malformed JSON: ") + e.what());
  }
  if (j.is_object() && j.contains("format") && j["format"] == "rotorforge-design")
    throw InputError(file, 0, "format",
                     "this is a design.json, not a gains.json: its gains (controller.gains.*.value) would go unused; "
                     "give the gains.json that `rotorforge tune` or `design` writes");
  if (!j.is_object() || !j.contains("controller") || !j["controller"].is_object())
    throw InputError(file, 0, "controller", "a gains file needs a `controller` block");
  const nlohmann::json& c = j["controller"];
  // Every key is a gain this reader applies: a misspelt or foreign one would be ignored.
  static const char* const kGains[] = {"c", "k", "rho", "k_bs", "eta", "integral", "boundary_layer", "command_filter"};
  std::vector<std::string> known(std::begin(kGains), std::end(kGains));
  for (const auto& [key, value] : c.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      std::string msg = "unknown gain `" + key + "`";
      const std::string near = spec::suggest(key, known);
      if (!near.empty()) msg += "; did you mean `" + near + "`?";
      throw InputError(file, 0, "controller." + key, msg + " (known: c, k, rho, k_bs, eta, integral, boundary_layer, "
                                                         "command_filter.frequency, command_filter.feedforward_frequency)");
    }
    if (key == "command_filter") {
      if (!value.is_object()) throw InputError(file, 0, "controller.command_filter", "expected a block {\"frequency\": ...}");
      for (const auto& [sub, unused] : value.items())
        if (sub != "frequency" && sub != "feedforward_frequency")
          throw InputError(file, 0, "controller.command_filter." + sub,
                           "unknown gain; expected `frequency` or `feedforward_frequency`");
    }
  }
  ControllerGains<double>& g = s.controller.gains;
  read_gain(c, "c", g.c, 3, file);
  read_gain(c, "k", g.k, 3, file);
  read_gain(c, "rho", g.rho, 6, file);
  read_gain(c, "k_bs", g.k_bs, 3, file);
  read_gain(c, "eta", g.eta, 3, file);
  read_gain(c, "integral", g.integral, 3, file);
  read_gain(c, "boundary_layer", &g.boundary_layer, 1, file);
  read_gain(c, "command_filter.frequency", &g.filter_frequency, 1, file);
  read_gain(c, "command_filter.feedforward_frequency", &g.feedforward_frequency, 1, file);
}

spec::Spec load_spec_with_gains(const std::string& spec_file, const std::string& gains_file) {
  spec::Spec s = spec::load_spec(spec_file);
  if (!gains_file.empty())
    apply_gains_json(s, read_bounded(gains_file, limits::kMaxDesignJsonBytes, "--gains", "kMaxDesignJsonBytes"),
                     gains_file);
  return s;
}

model::PlantModel parse_plant(const std::string& name) {
  if (name == "design") return model::PlantModel::kDesign;
  if (name == "rigid_body") return model::PlantModel::kRigidBody;
  throw InputError("", 0, "--plant", "unknown plant `" + name + "`; expected design or rigid_body");
}

void add_tuning_overrides(CLI::App* c, TuningOverrides& o) {
  o.budget = c->add_option("--budget", o.budget_value, "Cost evaluations of the NLopt stages (overrides tuning.budget)");
  o.seed = c->add_option("--seed", o.seed_value, "Seed of the global stage and the Monte Carlo draws (overrides tuning.seed)");
  o.threads = c->add_option("--threads", o.threads_value, "Simulation threads, 0: one per core (overrides tuning.threads)");
}

void apply_tuning_overrides(const TuningOverrides& o, spec::Spec& s) {
  if (o.budget && o.budget->count() > 0) {
    if (o.budget_value < 1) throw InputError("", 0, "--budget", "needs at least one evaluation");
    // The same upper bound as the spec's tuning.budget (the key table is its one source).
    const spec::KeyInfo* k = spec::find_key("tuning.budget");
    if (k && static_cast<double>(o.budget_value) > k->max)
      throw InputError("", 0, "--budget", "value " + std::to_string(o.budget_value) + " is more than " +
                                              std::to_string(static_cast<long long>(k->max)) +
                                              " evaluations, the limit of tuning.budget");
    s.tuning.budget = o.budget_value;
    if (const std::string why = spec::tuning_work_problem(s); !why.empty()) throw InputError("", 0, "--budget", why);
  }
  if (o.seed && o.seed->count() > 0) {
    if (o.seed_value < 0 || o.seed_value > 4294967295LL) throw InputError("", 0, "--seed", "must lie in [0, 4294967295]");
    s.tuning.seed = static_cast<std::uint64_t>(o.seed_value);
  }
  if (o.threads && o.threads->count() > 0) {
    if (o.threads_value < 0 || o.threads_value > 1024) throw InputError("", 0, "--threads", "must lie in [0, 1024]");
    s.tuning.threads = o.threads_value;
  }
}

void set_measurement_noise(const observer::ObserverProblem& p, runs::TakeoffObserverGains& g) {
  for (int i = 0; i < 2 && i < p.measurement_noise.size(); ++i) g.noise_std[static_cast<std::size_t>(i)] = p.measurement_noise(i);
  g.noise_sample_time = p.noise_sample_time;
}

runs::TakeoffObserverGains takeoff_gains(const observer::ObserverDesign& d) {
  const observer::ObserverProblem& p = d.problem;
  if (p.A.rows() != 2 || p.B.cols() != 1 || p.C.rows() != 2 || p.E.cols() != 1)
    throw InputError("", 0, "observer",
                     "the fault scenarios fly the take-off observer of (58)-(60): 2 states, 1 input, 2 outputs, "
                     "1 fault; this observer has other sizes");
  const Eigen::MatrixXd gf = d.gamma_f();
  runs::TakeoffObserverGains g;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      g.A[i * 2 + j] = p.A(i, j);
      g.C[i * 2 + j] = p.C(i, j);
      g.L[i * 2 + j] = d.L(i, j);
    }
    g.B[i] = p.B(i, 0);
    g.E[i] = p.E(i, 0);
    g.gamma_f[i] = gf(0, i);
  }
  g.sigma = p.sigma;
  g.law = p.law == observer::Law::fast ? FaultLaw::kFast : FaultLaw::kAdaptive;
  set_measurement_noise(p, g);
  return g;
}

runs::TakeoffObserverGains takeoff_observer(const spec::Spec& s, const std::string& observer_law) {
  observer::ObserverProblem p = codegen::observer_problem_of(s);
  if (!observer_law.empty()) p.law = *observer::law_from_name(observer_law);
  if (p.A.rows() != 2 || p.B.cols() != 1 || p.C.rows() != 2 || p.E.cols() != 1)
    throw InputError(s.file, s.observer_line, "observer",
                     "the fault scenarios fly the take-off observer of (58)-(60): 2 states, 1 input, 2 outputs, "
                     "1 fault; this observer has other sizes");
  return takeoff_gains(observer::design_observer(p));
}

codegen::RotorObserverBlock rotor_observer_block(const runs::RotorObserverDesign& r, double sample_period) {
  codegen::RotorObserverBlock b;
  b.law = r.gains.law == FaultLaw::kFast ? "fast" : "adaptive";
  b.sigma = r.gains.sigma;
  b.sample_period = sample_period;
  auto matrix = [](const double* v, int rows, int cols) {
    codegen::Matrix m;
    m.rows = rows;
    m.cols = cols;
    m.data.assign(v, v + rows * cols);
    return m;
  };
  b.A = matrix(r.gains.A.data(), 8, 8);
  b.B = matrix(r.gains.B.data(), 8, 4);
  b.C = matrix(r.gains.C.data(), 8, 8);
  b.E = matrix(r.gains.E.data(), 8, 4);
  b.L = matrix(r.gains.L.data(), 8, 8);
  b.GammaF = matrix(r.gains.gamma_f.data(), 4, 8);
  b.Gamma.assign(r.gamma.begin(), r.gamma.end());
  b.selection = observer::channel_selection_to_json(r.selection);
  b.decay_rate = r.decay_rate;
  b.spectral_radius = r.spectral_radius;
  return b;
}

runs::RotorObserverGains rotor_observer_gains(const codegen::RotorObserverBlock& b) {
  runs::RotorObserverGains g;
  std::copy(b.A.data.begin(), b.A.data.end(), g.A.begin());
  std::copy(b.B.data.begin(), b.B.data.end(), g.B.begin());
  std::copy(b.C.data.begin(), b.C.data.end(), g.C.begin());
  std::copy(b.E.data.begin(), b.E.data.end(), g.E.begin());
  std::copy(b.L.data.begin(), b.L.data.end(), g.L.begin());
  std::copy(b.GammaF.data.begin(), b.GammaF.data.end(), g.gamma_f.begin());
  g.sigma = b.sigma;
  g.law = b.law == "fast" ? FaultLaw::kFast : FaultLaw::kAdaptive;
  return g;
}

std::optional<runs::TakeoffObserverGains> apply_design_json(spec::Spec& s, const std::string& design_file,
                                                            std::optional<runs::RotorObserverGains>* rotors) {
  const codegen::Design d = codegen::read_design_json(
      read_bounded(design_file, limits::kMaxDesignJsonBytes, "--design", "kMaxDesignJsonBytes"), design_file);
  s.controller.gains = d.gains;
  s.controller.sample_period = d.sample_period;
  // The reader checked the block's sizes (8 x 8, 8 x 4, 4 x 8) and its sample period.
  if (rotors) *rotors = d.rotor_observer ? std::optional(rotor_observer_gains(*d.rotor_observer)) : std::nullopt;
  if (!d.observer) return std::nullopt;
  const codegen::ObserverDesign& o = *d.observer;
  if (o.state_size() != 2 || o.input_size() != 1 || o.output_size() != 2 || o.fault_size() != 1)
    throw InputError(design_file, 0, "observer",
                     "the fault scenarios fly the take-off observer of (58)-(60): 2 states, 1 input, 2 outputs, 1 "
                     "fault; this design's observer has other sizes");
  if (std::fabs(o.sample_period - d.sample_period) > 1e-15 * d.sample_period)
    throw InputError(design_file, 0, "observer.sample_period", "differs from controller.sample_period");
  runs::TakeoffObserverGains g;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      g.A[i * 2 + j] = o.A.at(i, j);
      g.C[i * 2 + j] = o.C.at(i, j);
      g.L[i * 2 + j] = o.L.at(i, j);
    }
    g.B[i] = o.B.at(i, 0);
    g.E[i] = o.E.at(i, 0);
    g.gamma_f[i] = o.GammaF.at(0, i);
  }
  g.sigma = o.sigma;
  g.law = o.law == "fast" ? FaultLaw::kFast : FaultLaw::kAdaptive;
  // The noise is the sensors' (the spec's), not the design's: a design is flown through the
  // measurement noise of the spec it is simulated with.
  set_measurement_noise(codegen::observer_problem_of(s), g);
  return g;
}

sim::SimulationResult run_with_observer(const spec::Spec& s, const sim::Scenario& sc,
                                        const runs::RunOptions& ro, const std::string& observer_law,
                                        const runs::TakeoffObserverGains* shipped) {
  if (!observer_law.empty() && observer_law != "adaptive" && observer_law != "fast")
    throw InputError("", 0, "--observer-law", "expected adaptive or fast, got `" + observer_law + "`");
  if (sc.fault.kind == sim::FaultSpec::Kind::kNone || ro.controller == runs::ControllerKind::kOpenLoop)
    return runs::run_scenario(s, sc, ro);
  const runs::TakeoffObserverGains gains = shipped ? *shipped : takeoff_observer(s, observer_law);
  runs::RunOptions with = ro;
  with.observer = &gains;
  return runs::run_scenario(s, sc, with);
}

}  // namespace rotorforge::cli
