// Writes what the Python comparisons (bench/compare/) need, so that they fly and solve
// exactly what the C++ benchmarks do, from one source:
//   OUT_DIR/paper_case.json    examples/paper-original.yaml's vehicle, controller settings,
//                              RK4 step, metrics window and paper-I duration, and the RMS
//                              position error rotorforge's own run of paper-I gives. The
//                              paper's law with ideal actuators, not the built-in design's
//                              richer law with clipped rotors: the Python ports fly the
//                              paper's law, so both sides of the comparison fly the same
//                              case (bench_batch's closed_loop_*/paper-original rows)
//   OUT_DIR/lmi_problems.json  the observer problems of bench_lmi (observer_problems.hpp)
//                              with the strict margin design_observer solves (51) with,
//                              posed with the min_gain objective
// Usage: export_bench_inputs OUT_DIR
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/observer_problems.hpp"
#include "bench/paper_setup.hpp"
#include "design/common/setting_names.hpp"
#include "design/lmi/builtin_models.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/runs/run_scenario.hpp"

namespace {

using nlohmann::json;
using namespace rotorforge;

json matrix(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

json triple(const double (&v)[3]) { return {v[0], v[1], v[2]}; }

json paper_case() {
  const spec::Spec s = spec::load_spec(ROTORFORGE_SOURCE_DIR "/examples/paper-original.yaml");
  const sim::Scenario& sc = *sim::find_scenario(s.scenarios, "paper-I");
  const ControllerConfig<double> c = s.controller_config(AttitudeLaw::kSlidingMode, sc.control_filter);
  const VehicleParams<double>& v = s.vehicle;
  const ControllerGains<double>& g = c.gains;
  runs::RunOptions opt;
  opt.record_trace = false;
  const sim::SimulationResult r = runs::run_scenario(s, sc, opt);
  json j;
  j["vehicle"] = {{"mass", v.mass},
                  {"arm_length", v.arm_length},
                  {"thrust_coefficient", v.thrust_coefficient},
                  {"drag_torque_coefficient", v.drag_torque_coefficient},
                  {"inertia", triple(v.inertia)},
                  {"rotor_inertia", v.rotor_inertia},
                  {"rotational_drag", triple(v.rotational_drag)},
                  {"translational_drag", triple(v.translational_drag)},
                  {"gravity", v.gravity}};
  j["controller"] = {{"c", triple(g.c)},
                     {"k", triple(g.k)},
                     {"rho", {g.rho[0], g.rho[1], g.rho[2], g.rho[3], g.rho[4], g.rho[5]}},
                     {"boundary_layer", g.boundary_layer},
                     {"filter_frequency", g.filter_frequency},
                     {"filter_damping", g.filter_damping},
                     {"switching", switching_name(c.switching)},
                     {"law", law_name(c.law)},
                     {"control_filter", c.control_filter},
                     {"sample_period", c.sample_period},
                     {"max_rotor_speed", std::isinf(c.max_rotor_speed) ? json(nullptr) : json(c.max_rotor_speed)},
                     {"max_tilt", c.max_tilt},
                     {"min_vertical_acceleration", c.min_vertical_acceleration}};
  j["simulation"] = {{"step", s.simulation.step},
                     {"window", {s.simulation.window[0], s.simulation.window[1]}},
                     {"duration", sc.duration},
                     {"ideal_actuators", s.ideal_actuators},
                     {"plant", model::to_string(s.plant)}};
  j["rotorforge_paper_I"] = {{"rms_position_error", r.metrics.rms_position_error},
                             {"rms_yaw_error", r.metrics.rms_yaw_error},
                             {"diverged", r.metrics.divergence.diverged}};
  return j;
}

json lmi_problems() {
  auto problem = [](const std::string& name, const observer::ObserverProblem& p) {
    return json{{"name", name}, {"A", matrix(p.A)}, {"C", matrix(p.C)}, {"E", matrix(p.E)}};
  };
  json j;
  j["strict_margin"] = observer::DesignOptions{}.strict_margin;
  j["normalisation"] = "P >= I";
  j["objective"] = "min_gain: minimise t with [[t I, Y], [Y^T, t I]] >= 0";
  j["decay_rate"] = observer::kDefaultDecayRate;
  json list = json::array();
  list.push_back(problem("takeoff", bench::takeoff_observer()));
  list.push_back(problem("hover12", bench::hover_observer()));
  for (int n : bench::random_series_sizes())
    list.push_back(problem("random/" + std::to_string(n), bench::random_observer(n, bench::random_series_seed(n))));
  j["problems"] = list;
  return j;
}

bool write(const std::string& path, const json& j) {
  std::ofstream out(path);
  out << j.dump(1) << "\n";
  if (!out) std::cerr << "export_bench_inputs: cannot write " << path << "\n";
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: export_bench_inputs OUT_DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  const bool ok = write(dir + "/paper_case.json", paper_case()) && write(dir + "/lmi_problems.json", lmi_problems());
  return ok ? 0 : 1;
}
