#include "design/cli/campaign_report.hpp"

#include <cstdio>
#include <sstream>

#include "design/report/number_text.hpp"

namespace rotorforge::cli {

namespace {


std::string distribution_text(const nlohmann::ordered_json& d) {
  const std::string kind = d["distribution"].get<std::string>();
  if (kind == "fixed") return "fixed " + report::number_text(d["value"].get<double>());
  if (kind == "uniform") return "uniform [" + report::number_text(d["min"].get<double>()) + ", " + report::number_text(d["max"].get<double>()) + "]";
  if (kind == "normal") return "normal (" + report::number_text(d["mean"].get<double>()) + ", " + report::number_text(d["stddev"].get<double>()) + ")";
  return "truncated normal (" + report::number_text(d["mean"].get<double>()) + ", " + report::number_text(d["stddev"].get<double>()) + ") on [" +
         report::number_text(d["min"].get<double>()) + ", " + report::number_text(d["max"].get<double>()) + "]";
}

}  // namespace

std::string campaign_report_markdown(const CampaignRun& run, const spec::VerificationSettings& v,
                                     const std::vector<std::string>& plots, const std::string& files_prefix) {
  const nlohmann::ordered_json& s = run.summary;
  std::ostringstream o;
  std::string scenarios;
  for (const std::string& n : v.scenarios) scenarios += (scenarios.empty() ? "" : ", ") + n;
  o << "## Monte Carlo verification\n\n"
    << s["draws"].get<long>() << " draws (seed " << s["seed"].get<std::uint64_t>() << ") of the plant, each flying "
    << scenarios << " with the final gains; a draw passes when every scenario keeps its RMS position error within "
    << report::number_text(v.max_rms_position_error) << " m, its largest error within " << report::number_text(v.max_position_error)
    << " m, does not diverge and asks the rotors beyond their limits after the transient on at most "
    << report::number_text(100 * v.max_saturation_after_transient) << " % of the steps (`rotorforge verify`, docs/verification.md).\n\n";
  o << "**Pass rate " << report::number_text(100 * s["pass_rate"].get<double>(), "%.1f") << " %** (" << s["passed"].get<long>() << " of "
    << s["draws"].get<long>() << "; 95 % Wilson interval " << report::number_text(100 * s["pass_rate_wilson_95"][0].get<double>(), "%.1f")
    << " .. " << report::number_text(100 * s["pass_rate_wilson_95"][1].get<double>(), "%.1f") << " %). Failures by criterion: ";
  const auto& f = s["failures_by_criterion"];
  o << f["diverged"].get<long>() << " diverged, " << f["rms"].get<long>() << " RMS, " << f["max"].get<long>()
    << " largest error, " << f["saturation"].get<long>() << " rotor limits.\n\n";
  o << "| parameter | distribution |\n| --- | --- |\n";
  // The parameters the campaign varies, and any fixed away from its nominal value (a ratio's
  // is 1, an offset's, a wind's or a motor lag's 0: a vehicle's own lag is listed).
  const auto& table = spec::verification_parameters();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const spec::Distribution& d = v.parameters[i];
    const bool at_nominal = d.kind == spec::Distribution::Kind::kFixed && d.value == (table[i].scale ? 1.0 : 0.0);
    if (!at_nominal) o << "| " << table[i].key << " | " << distribution_text(s["parameters"][table[i].key]) << " |\n";
  }
  const auto& n = s["sensor_noise"];
  o << "| sensor noise (std) | angle " << report::number_text(n["angle"].get<double>()) << " rad, rate " << report::number_text(n["rate"].get<double>())
    << " rad/s, position " << report::number_text(n["position"].get<double>()) << " m, velocity " << report::number_text(n["velocity"].get<double>())
    << " m/s |\n\n";
  o << "| metric (worst scenario of a draw) | mean | p50 | p95 | p99 | max |\n| --- | ---: | ---: | ---: | ---: | ---: |\n";
  for (const char* m : {"rms_position_error", "max_position_error", "saturation_after_transient"}) {
    const auto& p = s["percentiles"][m];
    if (!p.contains("p50")) continue;
    o << "| " << m << " | " << report::number_text(p["mean"].get<double>()) << " | " << report::number_text(p["p50"].get<double>()) << " | "
      << report::number_text(p["p95"].get<double>()) << " | " << report::number_text(p["p99"].get<double>()) << " | " << report::number_text(p["max"].get<double>()) << " |\n";
  }
  o << "\nWorst draws by RMS error:";
  for (const auto& w : s["worst_draws"]["rms_position_error"])
    o << " " << w["draw"].get<long>() << " (" << report::number_text(w["value"].get<double>()) << " m)";
  o << "; replay one with `rotorforge verify DESIGN.json --draw K -o DIR`. Every draw: [" << files_prefix
    << "draws.csv](" << files_prefix << "draws.csv), summary: [" << files_prefix << "summary.json](" << files_prefix
    << "summary.json).\n\n";
  for (const std::string& p : plots) o << "![" << p << "](" << p << ")\n\n";
  return o.str();
}

}  // namespace rotorforge::cli
