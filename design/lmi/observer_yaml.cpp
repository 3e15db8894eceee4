#include "design/lmi/observer_yaml.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "design/common/errors.hpp"
#include "design/common/limits.hpp"
#include "design/lmi/builtin_models.hpp"
#include "design/lmi/did_you_mean.hpp"

namespace rotorforge::observer {

namespace {

std::string fmt(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

const std::vector<std::string> kTopKeys = {
    "model",      "A",          "B",         "C",
    "E",          "gamma",      "sigma",     "law",
    "objective",  "decay_rate", "pole_region", "measurement_noise",
    "noise_sample_time", "selection", "requirements"};
const std::vector<std::string> kRequirementKeys = {"step_settling_time", "sine_rms_error", "sine_frequency"};
const std::vector<std::string> kRegionKeys = {"disk_center", "disk_radius",
                                              "sector_half_angle_deg"};

// Reads one block, remembering where each key was for errors found after parsing.
class BlockReader {
 public:
  BlockReader(const YAML::Node& node, std::string file, std::string prefix)
      : node_(node), file_(std::move(file)), prefix_(std::move(prefix)) {}

  int line(const YAML::Node& n) const { return n.Mark().line + 1; }
  const std::string& file() const { return file_; }
  int line_of(const std::string& key) const { return node_[key] ? line(node_[key]) : line(node_); }
  std::string field(const std::string& key) const { return prefix_ + key; }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }
  YAML::Node get(const std::string& key) const { return node_[key]; }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(file_, line_of(key), field(key), what);
  }

  void reject_unknown(const std::vector<std::string>& known) const {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      if (!it->first.IsScalar()) {
        std::string block = prefix_;
        if (!block.empty() && block.back() == '.') block.pop_back();
        throw InputError(file_, line(it->first), block,
                         "a key must be a plain word, not a list or map");
      }
      const std::string key = it->first.Scalar();
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const std::string near = closest_match(key, known);
      throw InputError(
          file_, line(it->first), field(key),
          "unknown key" + (near.empty() ? std::string() : "; did you mean '" + near + "'?"));
    }
  }

  double number(const std::string& key) const {
    const YAML::Node n = get(key);
    double v = 0.0;
    try {
      if (!n.IsScalar()) fail(key, "must be a number");
      v = n.as<double>();
    } catch (const YAML::BadConversion&) {
      fail(key, "must be a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }

  std::string text(const std::string& key) const {
    const YAML::Node n = get(key);
    if (!n.IsScalar()) fail(key, "must be a word");
    return n.Scalar();
  }

  Eigen::MatrixXd matrix(const std::string& key) const {
    const YAML::Node n = get(key);
    const std::string shape =
        "must be a matrix: a list of rows, each a list of numbers of equal length";
    if (!n.IsSequence() || n.size() == 0) fail(key, shape);
    const std::size_t cols = n[0].IsSequence() ? n[0].size() : 0;
    if (cols == 0) fail(key, shape);
    Eigen::MatrixXd m(static_cast<Eigen::Index>(n.size()), static_cast<Eigen::Index>(cols));
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsSequence() || n[i].size() != cols)
        throw InputError(file_, line(n[i]), field(key),
                         shape + " (row " + std::to_string(i + 1) + ")");
      for (std::size_t j = 0; j < cols; ++j) {
        const YAML::Node v = n[i][j];
        double x = 0.0;
        try {
          x = v.as<double>();
        } catch (const YAML::BadConversion&) {
          throw InputError(file_, line(v), field(key),
                           "entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) +
                               ") is not a number");
        }
        if (!std::isfinite(x))
          throw InputError(file_, line(v), field(key), "entries must be finite");
        m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = x;
      }
    }
    return m;
  }

 private:
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
};

std::string dims(const Eigen::MatrixXd& m) {
  return std::to_string(m.rows()) + "x" + std::to_string(m.cols());
}

void read_model(const BlockReader& r, double drag_over_mass, ObserverProblem& p) {
  const bool gives_matrices = r.has("A") || r.has("B") || r.has("C") || r.has("E");
  const std::string model =
      r.has("model") ? r.text("model") : (gives_matrices ? "custom" : "takeoff");
  if (auto builtin = builtin_problem(model, drag_over_mass)) {
    p = *builtin;
    for (const char* k : {"A", "B", "C", "E"})
      if (r.has(k))
        r.fail(k, "is fixed by model " + model + "; use model: custom to give your own");
    return;
  }
  if (model != "custom")
    r.fail("model", "'" + model + "' is not takeoff, takeoff-printed or custom");
  p = takeoff_problem();  // for the defaults of everything but the model
  p.model = "custom";
  for (const char* k : {"A", "B", "C", "E"})
    if (!r.has(k)) r.fail(k, "is required for a custom model");
  p.A = r.matrix("A");
  p.B = r.matrix("B");
  p.C = r.matrix("C");
  p.E = r.matrix("E");
  const auto n = p.A.rows();
  if (p.A.cols() != n) r.fail("A", "must be square, it is " + dims(p.A));
  // The SDP of (51) has O(n^2) unknowns and its solve time grows like n^6: bounded before
  // any solver work (design/common/limits.hpp).
  if (n > limits::kMaxObserverStates)
    r.fail("A", "has " + std::to_string(n) + " states, more than the limit kMaxObserverStates = " +
                    std::to_string(limits::kMaxObserverStates));
  if (p.B.rows() != n)
    r.fail("B", "must have " + std::to_string(n) + " rows like A, it is " + dims(p.B));
  if (p.C.cols() != n)
    r.fail("C", "must have " + std::to_string(n) + " columns like A, it is " + dims(p.C));
  if (p.E.rows() != n)
    r.fail("E", "must have " + std::to_string(n) + " rows like A, it is " + dims(p.E));
  p.Gamma = kDefaultGamma * Eigen::MatrixXd::Identity(p.E.cols(), p.E.cols());
  p.measurement_noise = Eigen::VectorXd::Zero(p.C.rows());  // no sensor data to default from
}

// observer.measurement_noise: one standard deviation per output of y = C x, and the time the
// band-limited noise holds each sample (scenario III's convention, design/sim/noise.hpp).
void read_noise(const BlockReader& r, ObserverProblem& p) {
  const auto outputs = p.C.rows();
  if (r.has("measurement_noise")) {
    const YAML::Node n = r.get("measurement_noise");
    const std::string expected = "must be a list of " + std::to_string(outputs) +
                                 " standard deviations, one per measured output of y = C x";
    if (!n.IsSequence()) r.fail("measurement_noise", expected);
    if (static_cast<Eigen::Index>(n.size()) != outputs)
      r.fail("measurement_noise", expected + ", it has " + std::to_string(n.size()));
    p.measurement_noise.resize(outputs);
    for (std::size_t i = 0; i < n.size(); ++i) {
      double v = 0.0;
      bool number = n[i].IsScalar();
      try {
        if (number) v = n[i].as<double>();
      } catch (const YAML::BadConversion&) {
        number = false;
      }
      if (!number)
        throw InputError(r.file(), r.line(n[i]), r.field("measurement_noise"),
                         "entry " + std::to_string(i + 1) + " is not a number");
      if (!std::isfinite(v) || v < 0.0)
        throw InputError(r.file(), r.line(n[i]), r.field("measurement_noise"),
                         "entry " + std::to_string(i + 1) + " must be a finite number >= 0");
      p.measurement_noise(static_cast<Eigen::Index>(i)) = v;
    }
  }
  if (r.has("noise_sample_time")) {
    p.noise_sample_time = r.number("noise_sample_time");
    if (!(p.noise_sample_time > 0.0) || p.noise_sample_time > 1.0)
      r.fail("noise_sample_time", "must lie in (0, 1] s");
  }
}

// observer.requirements: what the simulated selection must meet (observer_problem.hpp).
void read_requirements(const BlockReader& r, const std::string& file, ObserverProblem& p) {
  if (!r.has("requirements")) return;
  const YAML::Node node = r.get("requirements");
  if (!node.IsMap())
    r.fail("requirements", "must be a map with step_settling_time, sine_rms_error, sine_frequency");
  const BlockReader q(node, file, r.field("requirements."));
  q.reject_unknown(kRequirementKeys);
  EstimationRequirements& req = p.requirements;
  if (q.has("step_settling_time")) {
    req.step_settling_time = q.number("step_settling_time");
    if (!(*req.step_settling_time > 0.0)) q.fail("step_settling_time", "must be > 0 s");
  }
  if (q.has("sine_rms_error")) {
    req.sine_rms_error = q.number("sine_rms_error");
    if (!(*req.sine_rms_error > 0.0)) q.fail("sine_rms_error", "must be > 0");
  }
  if (q.has("sine_frequency")) {
    req.sine_frequency = q.number("sine_frequency");
    // The selection's runs last 25 s and the error is taken from 10 s on: at least a few
    // periods of the sine must fall in that window, and a sine far beyond the sample rate
    // is no fault a 1 kHz observer estimates.
    if (!(req.sine_frequency >= 0.1 && req.sine_frequency <= 100.0))
      q.fail("sine_frequency", "must lie in [0.1, 100] rad/s");
    if (!req.sine_rms_error) q.fail("sine_frequency", "needs sine_rms_error, the requirement it belongs to");
  }
  // The selection simulates the take-off observer's sizes (design/observer/estimation_cost.hpp).
  if (p.A.rows() != 2 || p.B.cols() != 1 || p.C.rows() != 2 || p.E.cols() != 1)
    r.fail("requirements", "are met by the simulated selection, which simulates the take-off observer's sizes (2 "
                           "states, 1 input, 2 outputs, 1 fault); this observer has other sizes");
  if (!p.select_by_simulation)
    r.fail("requirements", "are met by the simulated selection, which this block turns off (selection: none, or "
                           "gamma, decay_rate, objective or pole_region given); set selection: simulated");
}

void read_gains(const BlockReader& r, ObserverProblem& p) {
  const auto nf = p.E.cols();
  if (r.has("gamma")) {
    p.Gamma = r.get("gamma").IsScalar() ? r.number("gamma") * Eigen::MatrixXd::Identity(nf, nf)
                                        : r.matrix("gamma");
    if (p.Gamma.rows() != nf || p.Gamma.cols() != nf)
      r.fail("gamma", "must be a number or " + std::to_string(nf) + "x" + std::to_string(nf) +
                          " (one row per fault), it is " + dims(p.Gamma));
    const bool symmetric = (p.Gamma - p.Gamma.transpose()).norm() <= 1e-12 * (1.0 + p.Gamma.norm());
    if (!symmetric ||
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p.Gamma).eigenvalues().minCoeff() <= 0.0)
      r.fail("gamma", "must be symmetric positive definite (Theorem 4.1: Gamma > 0)");
  }
  if (r.has("sigma")) {
    p.sigma = r.number("sigma");
    if (!(p.sigma > 0.0)) r.fail("sigma", "must be > 0");
  }
  if (r.has("law")) {
    const std::string law = r.text("law");
    const auto l = law_from_name(law);
    if (!l) r.fail("law", "'" + law + "' is not adaptive or fast");
    p.law = *l;
  }
  if (r.has("selection")) {
    const std::string how = r.text("selection");
    if (how != "simulated" && how != "none") r.fail("selection", "'" + how + "' is not simulated or none");
    p.select_by_simulation = how == "simulated";
  } else {
    // A block that sets the learning rate or the LMI objective itself is designed as given.
    p.select_by_simulation =
        !(r.has("gamma") || r.has("decay_rate") || r.has("objective") || r.has("pole_region"));
  }
}

void read_objective(const BlockReader& r, const std::string& file, ObserverProblem& p) {
  Objective& o = p.objective;
  if (r.has("objective")) {
    const std::string name = r.text("objective");
    const auto k = objective_from_name(name);
    if (!k) r.fail("objective", "'" + name + "' is not feasibility, decay_rate, min_gain or hinf");
    o.kind = *k;
  }
  if (r.has("decay_rate")) {
    o.decay_rate = r.number("decay_rate");
    if (o.decay_rate < 0.0) r.fail("decay_rate", "must be >= 0");
  }
  if (!r.has("pole_region")) return;
  const YAML::Node node = r.get("pole_region");
  o.region = PoleRegion{};  // given explicitly: replaces the default region
  if (node.IsNull()) return;
  if (!node.IsMap())
    r.fail("pole_region", "must be a map with disk_center, disk_radius, sector_half_angle_deg");
  const BlockReader g(node, file, r.field("pole_region."));
  g.reject_unknown(kRegionKeys);
  if (g.has("disk_center")) o.region.disk_center = g.number("disk_center");
  if (g.has("disk_radius")) {
    o.region.disk_radius = g.number("disk_radius");
    if (!(*o.region.disk_radius > 0.0)) g.fail("disk_radius", "must be > 0");
  }
  if (o.region.disk_center.has_value() != o.region.disk_radius.has_value())
    g.fail(o.region.disk_center ? "disk_center" : "disk_radius",
           "a disk needs both disk_center and disk_radius");
  if (g.has("sector_half_angle_deg")) {
    o.region.sector_half_angle_deg = g.number("sector_half_angle_deg");
    const double th = *o.region.sector_half_angle_deg;
    if (!(th > 0.0 && th < 90.0)) g.fail("sector_half_angle_deg", "must lie in (0, 90) degrees");
  }
}

}  // namespace

const std::vector<SpecKey>& observer_spec_keys() {
  static const std::vector<SpecKey> keys = {
      {"model", "takeoff, takeoff-printed or custom", "takeoff (custom when A, B, C or E is given)",
       "-",
       "take-off model (58)-(60) with the corrected A (ERRATA 12-13), the same with A as printed "
       "in (59), or your own A, B, C, E"},
      {"A", "matrix n x n", "take-off model", "1/s", "state matrix of (44); custom models only"},
      {"B", "matrix n x m", "take-off model", "-", "input matrix of (44); custom models only"},
      {"C", "matrix p x n", "take-off model (I2)", "-",
       "output matrix of (44), y = C x; custom models only"},
      {"E", "matrix n x r", "take-off model ([0; 1])", "-",
       "fault distribution matrix of (44); custom models only"},
      {"gamma", "number or matrix r x r", fmt(kDefaultGamma), "-",
       "learning rate Gamma of the fault law (49), symmetric positive definite; a number g means g "
       "I. Its scale is the design's, normalised to norm(E^T P E) = 1"},
      {"sigma", "number", fmt(kDefaultSigma), "1/s",
       "integral weight of the fast law df^/dt = -Gamma F (de_y/dt + sigma e_y)"},
      {"law", "adaptive or fast", "adaptive", "-",
       "fault law: (49) for constant faults, or the fast proportional-integral law"},
      {"objective", "feasibility, decay_rate, min_gain or hinf", "decay_rate", "-",
       "what the LMI design optimises: any solution, the largest decay rate inside the disk, "
       "the smallest norm of Y, or the smallest L2 gain from measurement noise to the state "
       "estimation error (bounded real lemma)"},
      {"decay_rate", "number", fmt(kDefaultDecayRate), "1/s",
       "least decay rate alpha of the estimation error (He(P A - Y C) + 2 alpha P < 0); imposed by "
       "every objective when > 0"},
      {"pole_region", "map", "disk and sector below", "-",
       "LMI region for eig(A - L C) (Chilali-Gahinet); giving it replaces the default, {} removes "
       "it"},
      {"measurement_noise", "list of p numbers", "[" + fmt(kDefaultAltitudeNoise) + ", " +
       fmt(kDefaultClimbRateNoise) + "] (take-off), zeros (custom)", "units of y",
       "standard deviation of the noise on each measured output of y = C x, band-limited (held for "
       "noise_sample_time); flown by the -noisy scenarios and by the design's observer selection"},
      {"noise_sample_time", "number", fmt(kDefaultNoiseSampleTime), "s",
       "time each sample of the measurement noise is held (scenario III's band-limited noise)"},
      {"selection", "simulated or none", "simulated (none when gamma, decay_rate, objective or pole_region is given)",
       "-",
       "how rotorforge design sets gamma and decay_rate: chosen on a grid by the simulated "
       "estimation error over steps, a ramp and sines under measurement_noise, every candidate "
       "certified; or none, as given here (lmi and generate always use them as given)"},
      {"requirements", "map", "none", "-",
       "what the simulated selection must meet without noise, by the fault scenarios' metrics: "
       "the candidates that meet them compete on the noisy cost; when none does, the design "
       "says so and takes the least cost"},
      {"requirements.step_settling_time", "number", "none", "s",
       "every step of Fig. 9's schedule settles (the error f^ - f within 5 % of the step) within this time"},
      {"requirements.sine_rms_error", "number", "none", "units of f",
       "RMS of f^ - f over t >= 10 s on 1.5 sin(w t), w = sine_frequency"},
      {"requirements.sine_frequency", "number", "1", "rad/s",
       "w of the sine requirement, in [0.1, 100] (Fig. 10: 1)"},
      {"pole_region.disk_center", "number", fmt(kDefaultDiskCenter), "rad/s",
       "center of the disk on the real axis"},
      {"pole_region.disk_radius", "number", fmt(kDefaultDiskRadius), "rad/s",
       "radius of the disk (> 0)"},
      {"pole_region.sector_half_angle_deg", "number", fmt(kDefaultSectorHalfAngleDeg), "deg",
       "half-angle of the sector about the negative real axis, in (0, 90); damping ratio >= "
       "cos(angle)"},
  };
  return keys;
}

ObserverProblem observer_problem_from_yaml(const YAML::Node& block, const std::string& file,
                                           double drag_over_mass) {
  if (!block || block.IsNull()) return takeoff_problem(drag_over_mass);
  if (!block.IsMap())
    throw InputError(file, block.Mark().line + 1, "observer", "must be a map of keys");
  const BlockReader r(block, file, "observer.");
  r.reject_unknown(kTopKeys);
  ObserverProblem p;
  read_model(r, drag_over_mass, p);
  read_gains(r, p);
  read_objective(r, file, p);
  read_noise(r, p);
  read_requirements(r, file, p);
  return p;
}

}  // namespace rotorforge::observer
