#include "design/lmi/builtin_models.hpp"

namespace rotorforge::observer {

namespace {

ObserverProblem takeoff_with(const Eigen::MatrixXd& a, const std::string& name) {
  ObserverProblem p;
  p.model = name;
  p.A = a;
  p.B = Eigen::MatrixXd(2, 1);
  p.B << 0.0, 1.0;
  p.C = Eigen::MatrixXd::Identity(2, 2);
  p.E = Eigen::MatrixXd(2, 1);
  p.E << 0.0, 1.0;
  p.Gamma = Eigen::MatrixXd::Constant(1, 1, kDefaultGamma);
  p.sigma = kDefaultSigma;
  p.law = Law::adaptive;
  p.objective = default_objective();
  p.measurement_noise = Eigen::Vector2d(kDefaultAltitudeNoise, kDefaultClimbRateNoise);
  p.noise_sample_time = kDefaultNoiseSampleTime;
  return p;
}

}  // namespace

Objective default_objective() {
  Objective o;
  o.kind = ObjectiveKind::decay_rate;
  o.decay_rate = kDefaultDecayRate;
  o.region.disk_center = kDefaultDiskCenter;
  o.region.disk_radius = kDefaultDiskRadius;
  o.region.sector_half_angle_deg = kDefaultSectorHalfAngleDeg;
  return o;
}

ObserverProblem takeoff_problem(double drag_over_mass) {
  Eigen::MatrixXd a(2, 2);
  a << 0.0, 1.0, 0.0, -drag_over_mass;  // (58): dz2/dt = u - (d_z/m) z2, ERRATA 12
  return takeoff_with(a, "takeoff");
}

ObserverProblem takeoff_printed_problem(double drag_over_mass) {
  Eigen::MatrixXd a(2, 2);
  a << 0.0, 1.0, -drag_over_mass, 0.0;  // (59) as printed
  return takeoff_with(a, "takeoff-printed");
}

std::optional<ObserverProblem> builtin_problem(const std::string& model, double drag_over_mass) {
  if (model == "takeoff") return takeoff_problem(drag_over_mass);
  if (model == "takeoff-printed") return takeoff_printed_problem(drag_over_mass);
  return std::nullopt;
}

Eigen::MatrixXd paper_gain_L() {
  Eigen::MatrixXd l(2, 2);
  l << 0.5, -22.5519, 23.5469, 0.5;  // (61)
  return l;
}

Eigen::MatrixXd paper_gain_F() {
  Eigen::MatrixXd f(1, 2);
  f << 0.0, 1.0;  // (61)
  return f;
}

}  // namespace rotorforge::observer
