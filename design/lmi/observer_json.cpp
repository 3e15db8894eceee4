#include "design/lmi/observer_json.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "design/common/bounded_read.hpp"
#include "design/common/errors.hpp"
#include "design/common/limits.hpp"
#include "design/lmi/builtin_models.hpp"

namespace rotorforge::observer {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

ordered_json matrix_to_json(const Eigen::MatrixXd& m) {
  ordered_json rows = ordered_json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    ordered_json row = ordered_json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

Eigen::MatrixXd matrix_from_json(const json& j, const std::string& file, const std::string& field) {
  const std::string shape_error =
      "must be a matrix: an array of rows, each an array of numbers of equal length";
  if (!j.is_array()) throw InputError(file, 0, field, shape_error);
  const auto rows = static_cast<Eigen::Index>(j.size());
  const auto cols = rows > 0 && j[0].is_array() ? static_cast<Eigen::Index>(j[0].size()) : 0;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i) {
    const json& row = j[static_cast<std::size_t>(i)];
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols)
      throw InputError(file, 0, field, shape_error + " (row " + std::to_string(i + 1) + ")");
    for (Eigen::Index k = 0; k < cols; ++k) {
      const json& v = row[static_cast<std::size_t>(k)];
      if (!v.is_number())
        throw InputError(
            file, 0, field,
            "entry (" + std::to_string(i + 1) + ", " + std::to_string(k + 1) + ") is not a number");
      m(i, k) = v.get<double>();
    }
  }
  return m;
}

double number_from_json(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_number()) throw InputError(file, 0, field, "must be a number");
  return j.get<double>();
}

std::string string_from_json(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_string()) throw InputError(file, 0, field, "must be a string");
  return j.get<std::string>();
}

ordered_json objective_to_json(const Objective& o, double value) {
  ordered_json region = ordered_json::object();
  if (o.region.disk_center) region["disk_center"] = *o.region.disk_center;
  if (o.region.disk_radius) region["disk_radius"] = *o.region.disk_radius;
  if (o.region.sector_half_angle_deg)
    region["sector_half_angle_deg"] = *o.region.sector_half_angle_deg;
  return ordered_json{{"kind", objective_name(o.kind)},
              {"value", value},
              {"decay_rate", o.decay_rate},
              {"pole_region", region}};
}

void objective_from_json(const json& j, const std::string& file, CheckInput& in) {
  if (!j.is_object()) throw InputError(file, 0, "objective", "must be an object");
  if (!j.contains("kind")) throw InputError(file, 0, "objective.kind", "is missing");
  const std::string kind = string_from_json(j["kind"], file, "objective.kind");
  const auto k = objective_from_name(kind);
  if (!k)
    throw InputError(file, 0, "objective.kind",
                     "'" + kind + "' is not feasibility, decay_rate, min_gain or hinf");
  Objective& o = in.problem.objective;
  o = Objective{};
  o.kind = *k;
  if (*k != ObjectiveKind::feasibility) {
    if (!j.contains("value"))
      throw InputError(file, 0, "objective.value", "is missing (the certified alpha or t)");
    in.objective_value = number_from_json(j["value"], file, "objective.value");
  }
  if (j.contains("decay_rate"))
    o.decay_rate = number_from_json(j["decay_rate"], file, "objective.decay_rate");
  if (j.contains("pole_region")) {
    const json& r = j["pole_region"];
    if (!r.is_object()) throw InputError(file, 0, "objective.pole_region", "must be an object");
    auto opt = [&](const char* key, std::optional<double>& dst) {
      if (r.contains(key))
        dst = number_from_json(r[key], file, std::string("objective.pole_region.") + key);
    };
    opt("disk_center", o.region.disk_center);
    opt("disk_radius", o.region.disk_radius);
    opt("sector_half_angle_deg", o.region.sector_half_angle_deg);
  }
}

}  // namespace

ordered_json certificate_to_json(const Certificate& c) {
  ordered_json conditions = ordered_json::array();
  for (const auto& k : c.conditions)
    conditions.push_back(ordered_json{{"name", k.name},
                              {"meaning", k.meaning},
                              {"value", k.value},
                              {"relation", relation_symbol(k.relation)},
                              {"limit", k.limit},
                              {"passed", k.passed},
                              {"explanation", k.explanation}});
  ordered_json poles = ordered_json::array();
  for (const auto& z : c.poles) poles.push_back(ordered_json::array({z.real(), z.imag()}));
  return ordered_json{{"passed", c.passed},
              {"first_failure", c.first_failure},
              {"reason", c.reason},
              {"min_eig_P", c.min_eig_P},
              {"lyapunov_max_eig", c.lyapunov_max_eig},
              {"equality_residual", c.equality_residual},
              {"spectral_abscissa", c.spectral_abscissa},
              {"discrete_spectral_radius", c.discrete_spectral_radius},
              {"poles", poles},
              {"conditions", conditions}};
}

ordered_json design_to_json(const ObserverDesign& d) {
  const ObserverProblem& p = d.problem;
  return ordered_json{
      {"format", "rotorforge-observer"},
      {"version", 1},
      {"model", p.model},
      {"A", matrix_to_json(p.A)},
      {"B", matrix_to_json(p.B)},
      {"C", matrix_to_json(p.C)},
      {"E", matrix_to_json(p.E)},
      {"P", matrix_to_json(d.P)},
      {"Y", matrix_to_json(d.Y)},
      {"F", matrix_to_json(d.F)},
      {"L", matrix_to_json(d.L)},
      {"Gamma", matrix_to_json(p.Gamma)},
      {"GammaF", matrix_to_json(d.gamma_f())},
      {"sigma", p.sigma},
      {"law", law_name(p.law)},
      {"sample_period", p.sample_period},
      {"objective", objective_to_json(p.objective, d.objective_value)},
      {"solver",
       ordered_json{{"name", "CSDP"}, {"solve_seconds", d.solve_seconds}, {"calls", d.solver_calls}}},
      {"certificate", certificate_to_json(d.certificate)}};
}

CheckInput check_input_from_json(const json& j, const std::string& file) {
  if (!j.is_object()) throw InputError(file, 0, "", "must hold a JSON object");
  CheckInput in;
  ObserverProblem& p = in.problem;
  std::string model = "custom";
  if (j.contains("model")) model = string_from_json(j["model"], file, "model");
  if (auto builtin = builtin_problem(model)) p = *builtin;
  p.model = model;
  p.objective = Objective{};
  p.objective.kind = ObjectiveKind::feasibility;
  const bool custom = !builtin_problem(model).has_value();
  auto matrix = [&](const char* key, bool required, Eigen::MatrixXd& dst) {
    if (j.contains(key))
      dst = matrix_from_json(j[key], file, key);
    else if (required)
      throw InputError(file, 0, key, "is missing");
  };
  matrix("A", custom, p.A);
  if (p.A.rows() > limits::kMaxObserverStates)
    throw InputError(file, 0, "A", "has " + std::to_string(p.A.rows()) +
                                       " states, more than the limit kMaxObserverStates = " +
                                       std::to_string(limits::kMaxObserverStates));
  matrix("C", custom, p.C);
  matrix("E", custom, p.E);
  if (custom) p.B = Eigen::MatrixXd::Zero(p.A.rows(), 0);
  matrix("B", false, p.B);
  if (custom || !j.contains("Gamma"))
    p.Gamma = kDefaultGamma * Eigen::MatrixXd::Identity(p.E.cols(), p.E.cols());
  if (j.contains("Gamma")) {
    p.Gamma = j["Gamma"].is_number() ? Eigen::MatrixXd::Constant(1, 1, j["Gamma"].get<double>())
                                     : matrix_from_json(j["Gamma"], file, "Gamma");
  }
  if (j.contains("sigma")) p.sigma = number_from_json(j["sigma"], file, "sigma");
  if (j.contains("sample_period")) {
    p.sample_period = number_from_json(j["sample_period"], file, "sample_period");
    if (!(p.sample_period >= 0.0))
      throw InputError(file, 0, "sample_period", "must be >= 0 (0: certify the continuous observer only)");
  }
  if (j.contains("law")) {
    const std::string law = string_from_json(j["law"], file, "law");
    const auto l = law_from_name(law);
    if (!l) throw InputError(file, 0, "law", "'" + law + "' is not adaptive or fast");
    p.law = *l;
  }
  if (j.contains("objective")) objective_from_json(j["objective"], file, in);

  matrix("P", true, in.gains.P);
  matrix("F", true, in.gains.F);
  const bool has_y = j.contains("Y"), has_l = j.contains("L");
  if (!has_y && !has_l) throw InputError(file, 0, "Y", "is missing (give Y, or L with Y = P L)");
  if (has_l) in.gains.L = matrix_from_json(j["L"], file, "L");
  if (has_y) {
    in.gains.Y = matrix_from_json(j["Y"], file, "Y");
  } else {
    if (in.gains.L->rows() != in.gains.P.cols())
      throw InputError(file, 0, "L",
                       "must have as many rows as P (" + std::to_string(in.gains.P.cols()) + ")");
    in.gains.Y = in.gains.P * *in.gains.L;  // (52): L = P^-1 Y
  }
  return in;
}

CheckInput read_check_input(const std::string& path) {
  const std::string text = read_bounded(path, limits::kMaxDesignJsonBytes, "", "kMaxDesignJsonBytes");
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t upto =
        std::min(text.size(), e.byte > 0 ? std::size_t(e.byte - 1) : std::size_t(0));
    const int line = 1 + static_cast<int>(std::count(
                             text.begin(), text.begin() + static_cast<std::ptrdiff_t>(upto), '\n'));
    throw InputError(path, line, "", std::string("is not valid JSON: ") + e.what());
  } catch (const json::exception& e) {  // a number beyond double, and the like
    throw InputError(path, 0, "", std::string("is not valid JSON: ") + e.what());
  }
  return check_input_from_json(j, path);
}

}  // namespace rotorforge::observer
