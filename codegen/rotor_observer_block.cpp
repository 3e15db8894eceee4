#include "codegen/rotor_observer_block.hpp"

#include <cmath>

#include "codegen/observer_block.hpp"

namespace rotorforge::codegen {

namespace {

constexpr int kN = RotorObserverBlock::kStates;
constexpr int kR = RotorObserverBlock::kFaults;

struct Shape {
  const char* key;
  int rows, cols;
  const char* why;
};

// The sizes of FaultObserver<8, 4, 8, 4> (runtime/fault_observer.hpp): 8 states
// [phi, dphi, theta, dtheta, psi, dpsi, z, dz], 4 inputs, the 8 states measured, 4 faults.
const Shape kShapes[] = {{"A", kN, kN, "8 states"},         {"B", kN, kR, "8 states x 4 inputs"},
                         {"C", kN, kN, "8 outputs x 8 states"}, {"E", kN, kR, "8 states x 4 faults"},
                         {"L", kN, kN, "8 states x 8 outputs, (52)"},
                         {"GammaF", kR, kN, "4 faults x 8 outputs, Gamma F of the fault law"}};

const Matrix& matrix_of(const RotorObserverBlock& o, const std::string& key) {
  if (key == "A") return o.A;
  if (key == "B") return o.B;
  if (key == "C") return o.C;
  if (key == "E") return o.E;
  if (key == "L") return o.L;
  return o.GammaF;
}

Matrix& matrix_of(RotorObserverBlock& o, const std::string& key) {
  return const_cast<Matrix&>(matrix_of(static_cast<const RotorObserverBlock&>(o), key));
}

std::string size_text(int rows, int cols) { return std::to_string(rows) + " x " + std::to_string(cols); }

}  // namespace

Json rotor_observer_to_json(const RotorObserverBlock& o) {
  Json j = Json::object();
  j["law"] = o.law;
  j["sigma"] = o.sigma;
  j["sample_period"] = o.sample_period;
  for (const Shape& s : kShapes) j[s.key] = matrix_to_json(matrix_of(o, s.key));
  j["Gamma"] = o.Gamma;
  Json cert = Json::object();
  cert["decay_rate"] = o.decay_rate;
  cert["spectral_radius"] = o.spectral_radius;
  j["certificate"] = cert;
  if (!o.selection.is_null()) j["selection"] = o.selection;
  return j;
}

namespace {

// The selection record (design/observer/selection_json.hpp, channel_selection_to_json):
// strict like the rest; each channel's chosen gamma must be the Gamma the block runs.
void check_selection(const Json& sel, const std::vector<double>& gamma, const JsonFields& in, const std::string& sp) {
  in.only(sel, {"channels", "measurement_noise", "noise_sample_time", "requirements", "requirements_met",
                "candidates", "certified_candidates"},
          sp);
  const std::string cp = JsonFields::child(sp, "channels");
  const Json& channels = in.field(sel, "channels", sp);
  if (!channels.is_array() || channels.size() != static_cast<std::size_t>(kR))
    in.fail(cp, "expected a list of " + std::to_string(kR) + " channels (one per fault)");
  for (std::size_t i = 0; i < channels.size(); ++i) {
    const std::string ep = JsonFields::element(cp, i);
    if (!channels[i].is_object()) in.fail(ep, "expected an object");
    const Json& c = channels[i];
    in.only(c, {"gamma", "noise_free_rms_error", "noisy_rms_error", "noise_rms_error", "step_settling_time",
                "meets_requirements"},
            ep);
    for (const char* k : {"gamma", "noise_free_rms_error", "noisy_rms_error", "noise_rms_error"})
      if (!(in.number(c, k, ep) >= 0.0)) in.fail(JsonFields::child(ep, k), "must be >= 0");
    // null: a step that never settles.
    if (!in.field(c, "step_settling_time", ep).is_null() && !(in.number(c, "step_settling_time", ep) >= 0.0))
      in.fail(JsonFields::child(ep, "step_settling_time"), "must be >= 0 or null (never settles)");
    in.boolean(c, "meets_requirements", ep);
    const double g = in.number(c, "gamma", ep);
    if (std::fabs(g - gamma[i]) > 1e-12 * gamma[i])
      in.fail(JsonFields::child(ep, "gamma"), "differs from Gamma[" + std::to_string(i) +
                                                  "], the learning rate the observer runs");
  }
  const std::vector<double> noise = in.numbers(sel, "measurement_noise", sp, static_cast<std::size_t>(kN));
  for (std::size_t i = 0; i < noise.size(); ++i)
    if (!(noise[i] >= 0.0)) in.fail(JsonFields::element(JsonFields::child(sp, "measurement_noise"), i), "must be >= 0");
  if (!(in.number(sel, "noise_sample_time", sp) > 0.0))
    in.fail(JsonFields::child(sp, "noise_sample_time"), "must be positive");
  check_selection_common(sel, in, sp);
  in.boolean(sel, "requirements_met", sp);
}

}  // namespace

RotorObserverBlock rotor_observer_from_json(const Json& block, const JsonFields& in, const std::string& path) {
  in.only(block, {"law", "sigma", "sample_period", "A", "B", "C", "E", "L", "GammaF", "Gamma", "certificate",
                  "selection"},
          path);
  RotorObserverBlock o;
  const ObserverLawFields law = observer_law_from_json(block, in, path);
  o.law = law.law;
  o.sigma = law.sigma;
  o.sample_period = law.sample_period;
  for (const Shape& s : kShapes) {
    const std::string field = JsonFields::child(path, s.key);
    Matrix m = matrix_from_json(in.field(block, s.key, path), in, field);
    if (m.rows != s.rows || m.cols != s.cols)
      in.fail(field, "expected " + size_text(s.rows, s.cols) + " (" + s.why + "), got " + size_text(m.rows, m.cols));
    matrix_of(o, s.key) = std::move(m);
  }
  o.Gamma = in.numbers(block, "Gamma", path, static_cast<std::size_t>(kR));
  for (std::size_t i = 0; i < o.Gamma.size(); ++i)
    if (!(o.Gamma[i] > 0.0))
      in.fail(JsonFields::element(JsonFields::child(path, "Gamma"), i),
              "must be positive (the learning rate of fault channel " + std::to_string(i + 1) + ", Theorem 4.1)");
  const std::string cp = JsonFields::child(path, "certificate");
  const Json& cert = in.object(block, "certificate", path);
  in.only(cert, {"decay_rate", "spectral_radius"}, cp);
  o.decay_rate = in.number(cert, "decay_rate", cp);
  if (!(o.decay_rate > 0)) in.fail(JsonFields::child(cp, "decay_rate"), "must be positive (a certified decay rate)");
  o.spectral_radius = in.number(cert, "spectral_radius", cp);
  if (!(o.spectral_radius >= 0 && o.spectral_radius < 1))
    in.fail(JsonFields::child(cp, "spectral_radius"), "must be in [0, 1) (a stable sampled observer)");
  if (block.contains("selection")) {
    const std::string sp = JsonFields::child(path, "selection");
    check_selection(in.object(block, "selection", path), o.Gamma, in, sp);
    o.selection = block["selection"];
  }
  return o;
}

BlockProblem rotor_observer_problem(const RotorObserverBlock& o) {
  const std::string p = "rotor_observer";
  if (o.law != "adaptive" && o.law != "fast") return {p + ".law", "expected adaptive or fast"};
  if (!(o.sigma > 0) || !std::isfinite(o.sigma)) return {p + ".sigma", "must be positive and finite"};
  if (!(o.sample_period > 0) || !std::isfinite(o.sample_period))
    return {p + ".sample_period", "must be positive and finite"};
  for (const Shape& s : kShapes) {
    const Matrix& m = matrix_of(o, s.key);
    const std::string field = p + "." + s.key;
    if (m.rows != s.rows || m.cols != s.cols || m.data.size() != static_cast<std::size_t>(s.rows * s.cols))
      return {field, "expected " + size_text(s.rows, s.cols) + " (" + s.why + "), got " + size_text(m.rows, m.cols)};
    for (std::size_t i = 0; i < m.data.size(); ++i)
      if (!std::isfinite(m.data[i]))
        return {JsonFields::element(JsonFields::element(field, i / static_cast<std::size_t>(s.cols)),
                                    i % static_cast<std::size_t>(s.cols)),
                "expected a finite number"};
  }
  if (o.Gamma.size() != static_cast<std::size_t>(kR))
    return {p + ".Gamma", "expected " + std::to_string(kR) + " learning rates (one per fault channel), got " +
                              std::to_string(o.Gamma.size())};
  for (std::size_t i = 0; i < o.Gamma.size(); ++i)
    if (!(o.Gamma[i] > 0) || !std::isfinite(o.Gamma[i]))
      return {JsonFields::element(p + ".Gamma", i), "must be positive and finite"};
  if (!(o.decay_rate > 0) || !std::isfinite(o.decay_rate))
    return {p + ".certificate.decay_rate", "must be positive (a certified decay rate)"};
  if (!(o.spectral_radius >= 0 && o.spectral_radius < 1))
    return {p + ".certificate.spectral_radius", "must be in [0, 1) (a stable sampled observer)"};
  return {};
}

}  // namespace rotorforge::codegen
