#include "codegen/observer_from_spec.hpp"

#include "design/lmi/observer_json.hpp"
#include "design/lmi/observer_yaml.hpp"

namespace rotorforge::codegen {

namespace {

Matrix from_eigen(const Eigen::MatrixXd& m) {
  Matrix out;
  out.rows = static_cast<int>(m.rows());
  out.cols = static_cast<int>(m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out.data.push_back(m(i, j));
  return out;
}

}  // namespace

ObserverDesign observer_design_block(const observer::ObserverDesign& d, double sample_period) {
  ObserverDesign o;
  o.model = d.problem.model;
  o.law = observer::law_name(d.problem.law);
  o.sigma = d.problem.sigma;
  o.sample_period = sample_period;
  o.A = from_eigen(d.problem.A);
  o.B = from_eigen(d.problem.B);
  o.C = from_eigen(d.problem.C);
  o.E = from_eigen(d.problem.E);
  o.P = from_eigen(d.P);
  o.Y = from_eigen(d.Y);
  o.F = from_eigen(d.F);
  o.L = from_eigen(d.L);
  o.Gamma = from_eigen(d.problem.Gamma);
  o.GammaF = from_eigen(d.gamma_f());
  // Through a string, so that the ordered JSON keeps the LMI layer's key order.
  o.certificate = nlohmann::ordered_json::parse(observer::certificate_to_json(d.certificate).dump());
  return o;
}

observer::ObserverProblem observer_problem_of(const spec::Spec& s) {
  observer::ObserverProblem p =
      observer::observer_problem_from_yaml(s.observer, s.file, observer::takeoff_drag_over_mass(s.vehicle));
  p.sample_period = s.controller.sample_period;  // the certificate covers the observer that runs
  return p;
}

std::optional<ObserverDesign> observer_from_spec(const spec::Spec& s) {
  if (!s.observer || s.observer.IsNull()) return std::nullopt;
  const observer::ObserverProblem problem = observer_problem_of(s);
  return observer_design_block(observer::design_observer(problem), s.controller.sample_period);
}

}  // namespace rotorforge::codegen
