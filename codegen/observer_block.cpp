#include "codegen/observer_block.hpp"

#include <cmath>

#include "design/common/limits.hpp"

namespace rotorforge::codegen {

Json matrix_to_json(const Matrix& m) {
  Json rows = Json::array();
  for (int r = 0; r < m.rows; ++r) {
    Json row = Json::array();
    for (int c = 0; c < m.cols; ++c) row.push_back(m.at(r, c));
    rows.push_back(row);
  }
  return rows;
}

Matrix matrix_from_json(const Json& v, const JsonFields& in, const std::string& field) {
  if (!v.is_array() || v.empty()) in.fail(field, "expected a matrix as a non-empty list of rows");
  Matrix m;
  m.rows = static_cast<int>(v.size());
  for (std::size_t r = 0; r < v.size(); ++r) {
    const std::string row_name = JsonFields::element(field, r);
    if (!v[r].is_array() || v[r].empty()) in.fail(row_name, "expected a row as a non-empty list of numbers");
    if (r == 0) m.cols = static_cast<int>(v[r].size());
    if (static_cast<int>(v[r].size()) != m.cols)
      in.fail(row_name, "has " + std::to_string(v[r].size()) + " entries, the first row " + std::to_string(m.cols));
    for (std::size_t c = 0; c < v[r].size(); ++c)
      m.data.push_back(in.number_value(v[r][c], JsonFields::element(row_name, c)));
  }
  return m;
}

Json observer_to_json(const ObserverDesign& o) {
  Json j = Json::object();
  j["model"] = o.model;
  j["law"] = o.law;
  j["sigma"] = o.sigma;
  j["sample_period"] = o.sample_period;
  j["A"] = matrix_to_json(o.A);
  j["B"] = matrix_to_json(o.B);
  j["C"] = matrix_to_json(o.C);
  j["E"] = matrix_to_json(o.E);
  j["P"] = matrix_to_json(o.P);
  j["Y"] = matrix_to_json(o.Y);
  j["F"] = matrix_to_json(o.F);
  j["L"] = matrix_to_json(o.L);
  j["Gamma"] = matrix_to_json(o.Gamma);
  j["GammaF"] = matrix_to_json(o.GammaF);
  j["certificate"] = o.certificate;
  if (!o.selection.is_null()) j["selection"] = o.selection;
  return j;
}

void check_selection_common(const Json& sel, const JsonFields& in, const std::string& sp) {
  if (sel.contains("requirements")) {
    const std::string rp = JsonFields::child(sp, "requirements");
    const Json& req = in.object(sel, "requirements", sp);
    in.only(req, {"step_settling_time", "sine_rms_error"}, rp);
    for (const char* k : {"step_settling_time", "sine_rms_error"})
      if (req.contains(k) && !(in.number(req, k, rp) > 0.0)) in.fail(JsonFields::child(rp, k), "must be > 0");
  }
  for (const char* k : {"candidates", "certified_candidates"})
    if (in.integer(sel, k, sp) < 0) in.fail(JsonFields::child(sp, k), "must be >= 0");
}

ObserverLawFields observer_law_from_json(const Json& block, const JsonFields& in, const std::string& path) {
  ObserverLawFields f;
  f.law = in.string(block, "law", path);
  if (f.law != "adaptive" && f.law != "fast")
    in.fail(JsonFields::child(path, "law"), "expected adaptive or fast, got `" + f.law + "`");
  f.sigma = in.number(block, "sigma", path);
  if (!(f.sigma > 0)) in.fail(JsonFields::child(path, "sigma"), "must be positive");
  f.sample_period = in.number(block, "sample_period", path);
  if (!(f.sample_period > 0)) in.fail(JsonFields::child(path, "sample_period"), "must be positive");
  return f;
}

ObserverDesign observer_from_json(const Json& block, const JsonFields& in, const std::string& path) {
  in.only(block, {"model", "law", "sigma", "sample_period", "A", "B", "C", "E", "P", "Y", "F", "L", "Gamma",
                  "GammaF", "certificate", "selection"},
          path);
  ObserverDesign o;
  o.model = in.string(block, "model", path);
  // The model's name is printed in a comment of the header; only the known models exist.
  if (o.model != "takeoff" && o.model != "takeoff-printed" && o.model != "custom")
    in.fail(JsonFields::child(path, "model"), "expected takeoff, takeoff-printed or custom");
  const ObserverLawFields law = observer_law_from_json(block, in, path);
  o.law = law.law;
  o.sigma = law.sigma;
  o.sample_period = law.sample_period;

  auto read = [&](const char* key) {
    return matrix_from_json(in.field(block, key, path), in, JsonFields::child(path, key));
  };
  o.A = read("A");
  // The observer's arrays are written into the header: bounded like the LMI that made them.
  if (o.A.rows > limits::kMaxObserverStates)
    in.fail(JsonFields::child(path, "A"), "has " + std::to_string(o.A.rows) +
                                              " states, more than the limit kMaxObserverStates = " +
                                              std::to_string(limits::kMaxObserverStates));
  o.B = read("B"); o.C = read("C"); o.E = read("E");
  o.P = read("P"); o.Y = read("Y"); o.F = read("F"); o.L = read("L"); o.Gamma = read("Gamma");
  o.GammaF = read("GammaF");

  const int n = o.A.rows, m = o.B.cols, p = o.C.rows, r = o.E.cols;
  auto shape = [&](const Matrix& x, const char* key, int rows, int cols, const char* why) {
    if (x.rows != rows || x.cols != cols)
      in.fail(JsonFields::child(path, key), "expected " + std::to_string(rows) + " x " + std::to_string(cols) +
                                                " (" + why + "), got " + std::to_string(x.rows) + " x " +
                                                std::to_string(x.cols));
  };
  shape(o.A, "A", n, n, "A is square");
  shape(o.B, "B", n, m, "n x m, n the size of A");
  shape(o.C, "C", p, n, "p x n");
  shape(o.E, "E", n, r, "n x r");
  shape(o.P, "P", n, n, "n x n, (51)");
  shape(o.Y, "Y", n, p, "n x p, (51)");
  shape(o.F, "F", r, p, "r x p, (51)");
  shape(o.L, "L", n, p, "n x p, (52)");
  shape(o.Gamma, "Gamma", r, r, "r x r, (49)");
  shape(o.GammaF, "GammaF", r, p, "r x p, Gamma F of (49)");
  // GammaF is stored (not recomputed) so that the header runs the very numbers the design
  // tool simulated; it must still be Gamma F.
  for (int i = 0; i < r; ++i)
    for (int j = 0; j < p; ++j) {
      double s = 0.0, scale = 0.0;
      for (int k = 0; k < r; ++k) {
        s += o.Gamma.at(i, k) * o.F.at(k, j);
        scale += std::fabs(o.Gamma.at(i, k) * o.F.at(k, j));
      }
      if (std::fabs(s - o.GammaF.at(i, j)) > 1e-12 * scale)
        in.fail(JsonFields::element(JsonFields::child(path, "GammaF"), static_cast<std::size_t>(i)),
                "is not the product Gamma F");
    }

  const Json& cert = in.object(block, "certificate", path);
  in.boolean(cert, "passed", JsonFields::child(path, "certificate"));
  o.certificate = cert;
  // Optional (designs whose Gamma was given have none): the figures of the selection.
  if (block.contains("selection")) {
    const std::string sp = JsonFields::child(path, "selection");
    const Json& sel = in.object(block, "selection", path);
    in.only(sel, {"gamma", "decay_rate", "objective", "noise_free_rms_error", "noisy_rms_error", "step_settling_time",
                  "sine_rms_error", "sine_frequency", "requirements", "requirements_met", "measurement_noise",
                  "candidates", "certified_candidates", "seconds"},
            sp);
    for (const char* k : {"gamma", "decay_rate", "noise_free_rms_error", "noisy_rms_error", "seconds"})
      if (!(in.number(sel, k, sp) >= 0.0)) in.fail(JsonFields::child(sp, k), "must be >= 0");
    // The LMI objective the chosen candidate was solved with at its decay rate: any solution
    // (feasibility) or the least bound on ||Y|| (min_gain), both with the decay rate and region.
    const std::string objective = in.string(sel, "objective", sp);
    if (objective != "feasibility" && objective != "min_gain")
      in.fail(JsonFields::child(sp, "objective"), "expected feasibility or min_gain, got `" + objective + "`");
    // The requirement figures (observer.requirements); step_settling_time is null when a step
    // never settles.
    for (const char* k : {"step_settling_time", "sine_rms_error", "sine_frequency"})
      if (sel.contains(k) && !(k == std::string("step_settling_time") && sel[k].is_null()) &&
          !(in.number(sel, k, sp) >= 0.0))
        in.fail(JsonFields::child(sp, k), "must be >= 0");
    check_selection_common(sel, in, sp);
    if (sel.contains("requirements")) in.boolean(sel, "requirements_met", sp);
    in.numbers(sel, "measurement_noise", sp, static_cast<std::size_t>(p));
    // What is flown is Gamma: the selection must say the same.
    if (r == 1 && std::fabs(in.number(sel, "gamma", sp) - o.Gamma.at(0, 0)) > 1e-12 * o.Gamma.at(0, 0))
      in.fail(JsonFields::child(sp, "gamma"), "differs from Gamma, the learning rate the observer runs");
    o.selection = sel;
  }
  return o;
}

}  // namespace rotorforge::codegen
