#include "design/tuning/tuning_output.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "design/common/version.hpp"
#include "design/report/gnuplot.hpp"

namespace rotorforge::tuning {

namespace {

nlohmann::json scenario_json(const ScenarioCost& c) {
  nlohmann::json j = {{"scenario", c.scenario},   {"cost", c.cost},         {"tracking", c.tracking},
                      {"chattering", c.chattering}, {"saturation", c.saturation}, {"tilt_penalty", c.tilt},
                      {"diverged", c.diverged},   {"max_tilt", c.max_tilt}, {"max_rotor_speed", c.max_rotor_speed}};
  if (c.diverged) {
    j["divergence_time"] = c.divergence_time;
    j["divergence_reason"] = c.divergence_reason;
  }
  return j;
}

nlohmann::json point_json(const PointResult& p) {
  nlohmann::json runs = nlohmann::json::array();
  for (const ScenarioCost& c : p.scenarios) runs.push_back(scenario_json(c));
  return {{"aggregate", p.cost},
          {"stable", p.stable},
          {"peak_tilt", p.peak_tilt},
          {"peak_rotor_speed", p.peak_rotor_speed},
          {"scenarios", runs}};
}

nlohmann::json ipopt_json(const IpoptOutcome& ip) {
  if (!ip.ran) return {{"ran", false}, {"skipped_because", ip.skipped_because}};
  return {{"ran", true},
          {"status", ip.status},
          {"iterations", ip.iterations},
          {"switching", ip.switching},
          {"gradient", ip.gradient},
          {"smoothed_start_cost", ip.smoothed_start_cost},
          {"smoothed_final_cost", ip.smoothed_final_cost},
          {"point_evaluations", ip.point_evaluations},
          {"gradient_evaluations", ip.gradient_evaluations},
          {"feasible", ip.feasible},
          {"cost_before", ip.cost_before},
          {"cost_after", ip.cost_after},
          {"peak_tilt", ip.peak_tilt},
          {"peak_rotor_speed", ip.peak_rotor_speed},
          {"accepted", ip.accepted},
          {"improved", ip.accepted},
          {"improvement", ip.improvement},
          {"relative_improvement", ip.relative_improvement}};
}

}  // namespace

nlohmann::json gains_block(const ControllerGains<double>& g) {
  return {{"c", {g.c[0], g.c[1], g.c[2]}},
          {"k", {g.k[0], g.k[1], g.k[2]}},
          {"rho", {g.rho[0], g.rho[1], g.rho[2], g.rho[3], g.rho[4], g.rho[5]}},
          {"k_bs", {g.k_bs[0], g.k_bs[1], g.k_bs[2]}},
          {"eta", {g.eta[0], g.eta[1], g.eta[2]}},
          {"integral", {g.integral[0], g.integral[1], g.integral[2]}},
          {"boundary_layer", g.boundary_layer},
          {"command_filter", {{"frequency", g.filter_frequency}, {"feedforward_frequency", g.feedforward_frequency}}}};
}

nlohmann::json gains_json(const TuningResult& r, const spec::Spec& spec) {
  nlohmann::json tuned = nlohmann::json::array();
  for (std::size_t i = 0; i < r.entries.size(); ++i) {
    const DecisionEntry& e = r.entries[i];
    tuned.push_back({{"gain", e.label},
                     {"start", gain_entry(r.start_gains, e.gain, e.index)},
                     {"value", gain_entry(r.gains, e.gain, e.index)},
                     {"min", e.min},
                     {"max", e.max}});
  }
  nlohmann::json scenarios = nlohmann::json::array();
  for (const sim::Scenario& s : r.scenarios) scenarios.push_back({{"name", s.name}, {"description", s.description}});
  nlohmann::json stages = nlohmann::json::array();
  for (const StageReport& s : r.stages)
    stages.push_back({{"stage", s.stage},
                      {"algorithm", s.algorithm},
                      {"nlopt_algorithm", s.nlopt_name},
                      {"stop_reason", s.stop_reason},
                      {"evaluations", s.evaluations},
                      {"best_cost", s.best_cost}});
  const spec::TuningSettings& t = spec.tuning;
  return {{"tool", std::string("rotorforge ") + kVersion},
          {"spec", spec.file},
          {"controller", gains_block(r.gains)},
          {"controller_law", runs::to_string(r.controller)},
          {"tuned", tuned},
          {"start_clamped_into_bounds", r.start_clamped},
          {"cost", {{"tracking", t.cost},
                    {"aggregate", t.aggregate},
                    {"chattering_weight", t.chattering_weight},
                    {"saturation_weight", t.saturation_weight},
                    {"tilt_limit", t.tilt_limit},
                    {"divergence_penalty", t.divergence_penalty}}},
          {"scenarios", scenarios},
          {"start_cost", point_json(r.start)},
          {"final_cost", point_json(r.final)},
          {"improvement", r.start.cost - r.final.cost},
          {"evaluations", r.evaluations},
          {"budget", r.budget},
          {"simulations", r.simulations},
          {"seed", r.seed},
          {"threads", r.threads},
          {"stages", stages},
          {"ipopt", ipopt_json(r.ipopt)},
          {"wall_time_s", r.wall_time_s}};
}

std::string history_csv(const TuningResult& r) {
  std::ostringstream s;
  s << "evaluation,cost,best_cost,stage\n";
  char buf[96];
  for (const HistoryRow& h : r.history) {
    std::snprintf(buf, sizeof buf, "%ld,%.17g,%.17g,", h.evaluation, h.cost, h.best_cost);
    s << buf << h.stage << "\n";
  }
  return s.str();
}

bool plot_convergence(const std::string& dir) {
  if (!report::gnuplot_available()) {
    std::cerr << "warning: gnuplot not found; convergence.png skipped\n";
    return false;
  }
  // Log scale: diverged points cost 1e4 and more, good gains a small fraction of one.
  const std::string script =
      "set terminal pngcairo size 900,560 font 'Sans,10'\n"
      "set output 'convergence.png'\n"
      "set datafile separator ','\n"
      "set key autotitle columnhead top right\n"
      "set grid\nset logscale y\n"
      "set title 'rotorforge tune: cost per evaluation'\n"
      "set xlabel 'evaluation'\nset ylabel 'cost'\n"
      "plot 'history.csv' using 1:2 with points pt 7 ps 0.5 lc rgb '#9aa5b1' title 'cost', "
      "'' using 1:3 with steps lw 2 lc rgb '#1f4fd8' title 'best cost'\n";
  return report::run_gnuplot(script, dir);
}

}  // namespace rotorforge::tuning
