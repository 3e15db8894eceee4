#include "design/verify/campaign_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "design/verify/statistics.hpp"

namespace rotorforge::verify {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

const char* kind_name(spec::Distribution::Kind k) {
  switch (k) {
    case spec::Distribution::Kind::kFixed: return "fixed";
    case spec::Distribution::Kind::kUniform: return "uniform";
    case spec::Distribution::Kind::kNormal: return "normal";
    case spec::Distribution::Kind::kTruncatedNormal: return "truncated_normal";
  }
  return "?";
}

nlohmann::ordered_json distribution_json(const spec::Distribution& d) {
  nlohmann::ordered_json j;
  j["distribution"] = kind_name(d.kind);
  switch (d.kind) {
    case spec::Distribution::Kind::kFixed: j["value"] = d.value; break;
    case spec::Distribution::Kind::kUniform: j["min"] = d.min; j["max"] = d.max; break;
    case spec::Distribution::Kind::kNormal: j["mean"] = d.mean; j["stddev"] = d.stddev; break;
    case spec::Distribution::Kind::kTruncatedNormal:
      j["mean"] = d.mean; j["stddev"] = d.stddev; j["min"] = d.min; j["max"] = d.max;
      break;
  }
  return j;
}

nlohmann::ordered_json percentiles_json(const std::vector<double>& values) {
  nlohmann::ordered_json j;
  j["count"] = values.size();
  if (values.empty()) return j;
  double sum = 0;
  for (double v : values) sum += v;  // in draw order: the same sum for the same results
  j["mean"] = sum / static_cast<double>(values.size());
  for (const auto& [name, q] : std::vector<std::pair<const char*, double>>{
           {"p50", 50}, {"p90", 90}, {"p95", 95}, {"p99", 99}, {"max", 100}})
    j[name] = percentile(values, q);
  return j;
}

// The `count` draws with the largest finite values (ties: lower index first).
nlohmann::ordered_json worst_json(const std::vector<DrawResult>& results, double (DrawResult::*metric)() const noexcept,
                                  std::size_t count) {
  std::vector<std::pair<double, long>> v;
  for (const DrawResult& r : results) {
    const double x = (r.*metric)();
    if (std::isfinite(x)) v.emplace_back(x, r.index);
  }
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  nlohmann::ordered_json j = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < std::min(count, v.size()); ++i) j.push_back({{"draw", v[i].second}, {"value", v[i].first}});
  return j;
}

}  // namespace

std::string draws_csv(const std::vector<DrawResult>& results, const spec::VerificationSettings& v) {
  std::string out = "draw,passed,failed";
  for (const char* n : DrawParameters::names()) out += std::string(",") + n;
  for (const std::string& sc : v.scenarios)
    for (const char* n : ScenarioOutcome::names()) out += "," + sc + ":" + n;
  out += "\n";
  for (const DrawResult& r : results) {
    out += std::to_string(r.index) + (r.passed() ? ",1," : ",0,") + failure_text(r.failures);
    for (double x : r.parameters.to_array()) out += "," + number(x);
    for (const ScenarioOutcome& o : r.scenarios) {
      for (double x : {o.rms_position_error, o.max_position_error, o.final_position_error, o.saturation_after_transient,
                       o.max_tilt, o.max_rotor_speed})
        out += "," + number(x);
      out += o.diverged ? ",1," : ",0,";
      out += number(o.divergence_time);
    }
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json summary_json(const std::vector<DrawResult>& results, const spec::VerificationSettings& v,
                                    std::uint64_t seed, const std::string& spec_file) {
  nlohmann::ordered_json j;
  j["spec"] = spec_file;
  j["seed"] = seed;
  j["draws"] = results.size();
  j["scenarios"] = v.scenarios;
  long passed = 0, diverged = 0, rms = 0, max = 0, sat = 0;
  std::vector<double> rms_values, max_values, sat_values;
  nlohmann::ordered_json diverged_draws = nlohmann::ordered_json::array();
  for (const DrawResult& r : results) {
    passed += r.passed() ? 1 : 0;
    diverged += (r.failures & kFailDiverged) ? 1 : 0;
    rms += (r.failures & kFailRms) ? 1 : 0;
    max += (r.failures & kFailMaxError) ? 1 : 0;
    sat += (r.failures & kFailSaturation) ? 1 : 0;
    if (r.failures & kFailDiverged) {
      if (diverged_draws.size() < 20) diverged_draws.push_back(r.index);
    } else {
      rms_values.push_back(r.worst_rms());
      max_values.push_back(r.worst_max_error());
    }
    sat_values.push_back(r.worst_saturation());
  }
  const long n = static_cast<long>(results.size());
  j["passed"] = passed;
  j["failed"] = n - passed;
  j["pass_rate"] = n > 0 ? static_cast<double>(passed) / static_cast<double>(n) : 0.0;
  const std::array<double, 2> w = wilson_interval(passed, n);
  j["pass_rate_wilson_95"] = {w[0], w[1]};
  j["failures_by_criterion"] = {{"diverged", diverged}, {"rms", rms}, {"max", max}, {"saturation", sat}};
  j["criteria"] = {{"max_rms_position_error", v.max_rms_position_error},
                   {"max_position_error", v.max_position_error},
                   {"max_saturation_after_transient", v.max_saturation_after_transient},
                   {"diverged", "always fails"}};
  // Over the draws that did not diverge (a diverged run has no error to rank), worst scenario.
  j["percentiles"] = {{"rms_position_error", percentiles_json(rms_values)},
                      {"max_position_error", percentiles_json(max_values)},
                      {"saturation_after_transient", percentiles_json(sat_values)}};
  j["worst_draws"] = {{"rms_position_error", worst_json(results, &DrawResult::worst_rms, 5)},
                      {"max_position_error", worst_json(results, &DrawResult::worst_max_error, 5)},
                      {"saturation_after_transient", worst_json(results, &DrawResult::worst_saturation, 5)},
                      {"diverged", diverged_draws}};
  nlohmann::ordered_json params;
  const auto& table = spec::verification_parameters();
  for (std::size_t i = 0; i < table.size(); ++i) params[table[i].key] = distribution_json(v.parameters[i]);
  j["parameters"] = params;
  j["sensor_noise"] = {{"angle", v.sensor_angle}, {"rate", v.sensor_rate}, {"position", v.sensor_position},
                       {"velocity", v.sensor_velocity}};
  return j;
}

nlohmann::ordered_json draw_json(const DrawResult& r, const spec::VerificationSettings& v, std::uint64_t seed) {
  nlohmann::ordered_json j;
  j["draw"] = r.index;
  j["seed"] = seed;
  j["passed"] = r.passed();
  j["failed"] = failure_text(r.failures);
  nlohmann::ordered_json p;
  const auto values = r.parameters.to_array();
  for (int i = 0; i < DrawParameters::kSize; ++i) p[DrawParameters::names()[static_cast<std::size_t>(i)]] = values[static_cast<std::size_t>(i)];
  j["parameters"] = p;
  nlohmann::ordered_json sc;
  for (std::size_t i = 0; i < r.scenarios.size(); ++i) {
    const ScenarioOutcome& o = r.scenarios[i];
    sc[v.scenarios[i]] = {{"rms_position_error", o.rms_position_error},
                          {"max_position_error", o.max_position_error},
                          {"final_position_error", o.final_position_error},
                          {"saturation_after_transient", o.saturation_after_transient},
                          {"max_tilt", o.max_tilt},
                          {"max_rotor_speed", o.max_rotor_speed},
                          {"diverged", o.diverged},
                          {"divergence_time", o.divergence_time},
                          {"failed", failure_text(judge(o, v))}};
  }
  j["scenarios"] = sc;
  return j;
}

}  // namespace rotorforge::verify
