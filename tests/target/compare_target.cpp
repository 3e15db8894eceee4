// compare_target OUTPUT [--bit-identical] [--counts FILE] [--budget] [--summary FILE]
//
// Checks what the Cortex-M4F program printed (firmware/replay_main.cpp) against the host
// build of the same generated header run on the same replay table:
//   * every case has its command, in order, and none is NaN or infinite;
//   * the status bits are equal;
//   * each field lies within the bound of command_bound.hpp (docs/codegen.md derives it), or,
//     with --bit-identical (both sides built with fixed_trig.c), every bit is equal.
// --counts reads the instruction counts of the QEMU plugin (bench/qemu_insn_count.c): one
// cumulative count per call of rf_mark(), the calibration pairs first; --budget then also
// requires a median of at most 1500 instructions per update() on the flight (the law with the
// prioritised allocation, the yaw governor, the ramp-in and the robustness terms; bench/
// target_profile.py says where they go), no case above
// twice that median, and at most 512 B of stack on every case. --summary writes the figures
// (JSON). Exit 0 when everything holds, 1 when something does not, 2 on unreadable input or a
// design the bound does not cover.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "target_ctrl.hpp"
#include "tests/target/command_bound.hpp"
#include "tests/target/replay_data.hpp"

namespace {

namespace rf = target_ctrl::detail::rotorforge;

struct TargetRun {
  double filter[2][2] = {};  // the command filters' coefficients the target computed
  bool has_filter = false;
};

struct TargetLine {
  std::uint32_t status = 0;
  std::uint32_t u[4] = {}, w[4] = {};
  unsigned stack = 0;
};

struct Options {
  std::string output, counts, summary;
  bool bit_identical = false, budget = false;
};

bool parse_args(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--bit-identical") o.bit_identical = true;
    else if (a == "--budget") o.budget = true;
    else if (a == "--counts" && i + 1 < argc) o.counts = argv[++i];
    else if (a == "--summary" && i + 1 < argc) o.summary = argv[++i];
    else if (o.output.empty() && a[0] != '-') o.output = a;
    else return false;
  }
  return !o.output.empty();
}

// The target's lines "c <i> <status> <8 floats> <stack>"; false (with a message) when a case
// is missing, out of order, malformed, or the program did not reach its end.
bool read_target(const std::string& path, TargetRun& run, std::vector<TargetLine>& lines) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "compare_target: cannot read %s\n", path.c_str());
    return false;
  }
  std::string line;
  bool ended = false;
  while (std::getline(in, line)) {
    if (line == "end") { ended = true; continue; }
    if (line.rfind("filter ", 0) == 0) {
      std::istringstream is(line.substr(7));
      for (int k = 0; k < 4; ++k) {
        std::uint32_t bits = 0;
        is >> std::hex >> bits;
        run.filter[k / 2][k % 2] = replay::from_bits(bits);
      }
      run.has_filter = static_cast<bool>(is);
      continue;
    }
    if (line.rfind("c ", 0) != 0) continue;
    std::istringstream is(line.substr(2));
    unsigned index = 0;
    TargetLine t;
    is >> std::dec >> index >> std::hex >> t.status;
    for (std::uint32_t& v : t.u) is >> v;
    for (std::uint32_t& v : t.w) is >> v;
    is >> std::dec >> t.stack;
    if (!is || index != lines.size()) {
      std::fprintf(stderr, "compare_target: %s: malformed or out-of-order line: %s\n", path.c_str(), line.c_str());
      return false;
    }
    lines.push_back(t);
  }
  if (!run.has_filter) {
    std::fprintf(stderr, "compare_target: %s: no filter line\n", path.c_str());
    return false;
  }
  if (!ended || lines.size() != replay::kCaseCount) {
    std::fprintf(stderr, "compare_target: %s: %zu of %u commands%s\n", path.c_str(), lines.size(),
                 replay::kCaseCount, ended ? "" : ", and no end line (the program did not finish)");
    return false;
  }
  return true;
}

// Instructions per update() from the plugin's counts: each case's pair minus the cheapest
// calibration pair (the brackets themselves).
bool read_counts(const std::string& path, std::vector<double>& per_case) {
  std::ifstream in(path);
  std::vector<unsigned long long> c;
  unsigned long long v;
  while (in >> v) c.push_back(v);
  const std::size_t calibration = 4;
  if (c.size() != 2 * (calibration + replay::kCaseCount)) {
    std::fprintf(stderr, "compare_target: %s: %zu counts, expected %u\n", path.c_str(), c.size(),
                 2 * (4 + replay::kCaseCount));
    return false;
  }
  unsigned long long overhead = ~0ull;
  for (std::size_t p = 0; p < calibration; ++p) overhead = std::min(overhead, c[2 * p + 1] - c[2 * p]);
  for (std::size_t i = 0; i < replay::kCaseCount; ++i) {
    const std::size_t at = 2 * (calibration + i);
    per_case.push_back(static_cast<double>(c[at + 1] - c[at] - overhead));
  }
  return true;
}

target_bound::LawConstants law_constants(const rf::Controller<float>& impl, const TargetRun& run) {
  const rf::ControllerConfig<float>& cfg = impl.config();
  target_bound::LawConstants law{};
  for (int i = 0; i < 3; ++i) {
    law.c[i] = cfg.gains.c[i];
    law.k[i] = cfg.gains.k[i];
  }
  law.switching = cfg.switching == rf::Switching::kSign         ? target_bound::SwitchingForm::kSign
                  : cfg.switching == rf::Switching::kSaturation ? target_bound::SwitchingForm::kSaturation
                                                                : target_bound::SwitchingForm::kTanh;
  law.boundary_layer = cfg.gains.boundary_layer;
  if (!(law.boundary_layer > 0)) law.switching = target_bound::SwitchingForm::kSign;
  law.filter_frequency = cfg.gains.filter_frequency;
  law.filter_damping = cfg.gains.filter_damping;
  const rf::CommandFilter<float> filter(cfg.gains.filter_frequency, cfg.gains.filter_damping, cfg.sample_period);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      law.ad[i][j] = filter.transition(i, j);
      law.ad_difference[i][j] = std::fabs(law.ad[i][j] - run.filter[i][j]);
    }
  }
  const rf::ModelCoefficients<float>& m = impl.model();
  law.a1 = m.a[1]; law.a2 = m.a[2]; law.a3 = m.a[3];
  law.a4 = m.a[4]; law.a5 = m.a[5]; law.a6 = m.a[6];
  law.min_vertical_acceleration = cfg.min_vertical_acceleration;
  // The mixer's linear map, column by column, from its unclipped request around hover.
  const float hover[4] = {0.0f, 0.0f, 0.0f, m.gravity};
  float base[4], clipped[4];
  impl.mixer().to_rotor_speeds_squared(hover, base, clipped);
  for (int j = 0; j < 4; ++j) {
    float u[4] = {hover[0], hover[1], hover[2], hover[3]};
    u[j] += 1.0f;
    float req[4];
    impl.mixer().to_rotor_speeds_squared(u, req, clipped);
    // Rounding of the float differences: 1e-3 relative to spare.
    for (int r = 0; r < 4; ++r) law.mixer[r][j] = (static_cast<double>(req[r]) - base[r]) * 1.001;
  }
  return law;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (!parse_args(argc, argv, opt)) {
    std::fprintf(stderr, "usage: compare_target OUTPUT [--bit-identical] [--counts FILE] [--budget] [--summary FILE]\n");
    return 2;
  }
  TargetRun run;
  std::vector<TargetLine> target;
  if (!read_target(opt.output, run, target)) return 1;
  std::vector<double> insns;
  if (!opt.counts.empty() && !read_counts(opt.counts, insns)) return 2;

  rf::Controller<float> impl(target_ctrl::detail::ControllerConstants<void>::kConfig);
  const rf::ControllerConfig<float>& cfg = impl.config();
  if (cfg.law != rf::AttitudeLaw::kSlidingMode || cfg.control_filter) {
    std::fprintf(stderr, "compare_target: the bound covers the sliding-mode law without the control filter only\n");
    return 2;
  }
  target_bound::CommandBound bound(law_constants(impl, run), static_cast<int>(replay::kCaseCount));

  const char* names[8] = {"U1", "U2", "U3", "U4", "Omega1^2", "Omega2^2", "Omega3^2", "Omega4^2"};
  double max_diff[8] = {}, max_bound[8] = {}, max_ratio[8] = {};
  std::vector<double> smooth_bound[8];  // flight steps on which no sign may flip
  long flip_steps = 0, flight_steps = 0;
  long equal_cases = 0, failures = 0;
  long first_difference = -1;
  for (unsigned i = 0; i < replay::kCaseCount; ++i) {
    float x[12];
    target_ctrl::Reference r;
    replay::load(replay::kCases[i], x, r);
    const target_ctrl::Command host = impl.update(x, r);
    const rf::ControllerDiagnostics<float>& d = impl.diagnostics();

    target_bound::StepValues s{};
    s.fail_safe = (host.status & (target_ctrl::kStatusNonFiniteInput | target_ctrl::kStatusCommandRejected)) != 0u;
    s.yaw = d.desired.yaw;
    for (int j = 0; j < 3; ++j) {
      s.v[j] = d.position.virtual_control[j];
      s.error[j] = d.attitude.error[j];
      s.error_rate[j] = d.attitude.error_rate[j];
      s.surface[j] = d.attitude.surface[j];
      s.rates[j] = x[2 * j + 1];
    }
    s.thrust = d.desired.thrust;
    s.desired[0] = d.desired.roll;
    s.desired[1] = d.desired.pitch;
    for (int j = 0; j < 2; ++j) {
      s.filtered[j] = d.target.angle[j];
      s.filtered_rate[j] = d.target.rate[j];
      s.filtered_acceleration[j] = d.target.acceleration[j];
    }
    s.varpi = d.gyro_speed;
    for (int j = 0; j < 4; ++j) {
      s.u[j] = host.u[j];
      s.rotor_speed_squared[j] = host.rotor_speed_squared[j];
    }
    const target_bound::FieldBounds b = bound.step(s);

    const TargetLine& t = target[i];
    const bool flight = replay::kCases[i].kind == replay::kFlight;
    if (flight) ++flight_steps;
    if (flight && b.sign_may_flip) ++flip_steps;
    bool equal = t.status == host.status;
    std::string problem;
    if (t.status != host.status) problem += " status differs";
    for (int f = 0; f < 8; ++f) {
      const float tv = replay::from_bits(f < 4 ? t.u[f] : t.w[f - 4]);
      const float hv = f < 4 ? host.u[f] : host.rotor_speed_squared[f - 4];
      const double limit = f < 4 ? b.u[f] : b.rotor_speed_squared[f - 4];
      equal = equal && replay::to_bits(tv) == replay::to_bits(hv);
      if (!std::isfinite(tv)) {
        problem += std::string(" ") + names[f] + " not finite";
        continue;
      }
      const double diff = std::fabs(static_cast<double>(tv) - static_cast<double>(hv));
      max_diff[f] = std::max(max_diff[f], diff);
      if (flight) max_bound[f] = std::max(max_bound[f], limit);
      if (flight && !b.sign_may_flip) smooth_bound[f].push_back(limit);
      if (limit > 0) max_ratio[f] = std::max(max_ratio[f], diff / limit);
      const bool ok = opt.bit_identical ? replay::to_bits(tv) == replay::to_bits(hv) : diff <= limit;
      if (!ok) {
        char buf[160];
        std::snprintf(buf, sizeof buf, " %s: target %.9g host %.9g (difference %.3g, %s %.3g)", names[f], tv, hv, diff,
                      opt.bit_identical ? "bit-identical required, bound" : "bound", limit);
        problem += buf;
      }
    }
    if (equal) ++equal_cases;
    else if (first_difference < 0) first_difference = i;
    if (!problem.empty()) {
      if (failures < 10) std::fprintf(stderr, "case %u (kind %d):%s\n", i, replay::kCases[i].kind, problem.c_str());
      ++failures;
    }
  }

  std::printf("%ld of %u commands bit-identical (first difference: case %ld)\n", equal_cases, replay::kCaseCount,
              first_difference);
  {
    const target_bound::LawConstants law = law_constants(impl, run);
    double worst = 0;
    for (const auto& row : law.ad_difference) worst = std::max({worst, row[0], row[1]});
    std::printf("command filter coefficients (expf): %s\n", worst == 0 ? "equal on both machines" : "differ");
  }
  std::printf("flight steps on which a switching sign may flip: %ld of %ld\n", flip_steps, flight_steps);
  std::printf("%-9s %12s %18s %24s %10s\n", "field", "max |diff|", "max bound (flight)",
              "bound, no flip: median/max", "diff/bound");
  for (int f = 0; f < 8; ++f) {
    const double mx = smooth_bound[f].empty() ? 0 : *std::max_element(smooth_bound[f].begin(), smooth_bound[f].end());
    std::printf("%-9s %12.3g %18.3g %12.3g %11.3g %10.3g\n", names[f], max_diff[f], max_bound[f],
                median(smooth_bound[f]), mx, max_ratio[f]);
  }

  // Cost figures per kind of case.
  const char* kind_names[3] = {"flight", "adversarial", "fail-safe"};
  std::vector<double> by_kind[3], stack_by_kind[3];
  for (unsigned i = 0; i < replay::kCaseCount; ++i) {
    const int k = replay::kCases[i].kind;
    if (!insns.empty()) by_kind[k].push_back(insns[i]);
    stack_by_kind[k].push_back(target[i].stack);
  }
  const double flight_median = median(by_kind[0]);
  double worst = 0, worst_stack = 0;
  long worst_case = -1;
  for (int k = 0; k < 3; ++k) {
    const double mx = by_kind[k].empty() ? 0 : *std::max_element(by_kind[k].begin(), by_kind[k].end());
    const double sx = *std::max_element(stack_by_kind[k].begin(), stack_by_kind[k].end());
    std::printf("%-12s %5zu cases: instructions median %6.0f max %6.0f; stack max %4.0f B\n", kind_names[k],
                stack_by_kind[k].size(), median(by_kind[k]), mx, sx);
    worst_stack = std::max(worst_stack, sx);
  }
  for (std::size_t i = 0; i < insns.size(); ++i) {
    if (insns[i] > worst) worst = insns[i], worst_case = static_cast<long>(i);
  }
  bool budget_ok = true;
  if (opt.budget) {
    if (insns.empty()) {
      std::fprintf(stderr, "compare_target: --budget needs --counts\n");
      return 2;
    }
    budget_ok = flight_median <= 1500 && worst <= 2 * flight_median && worst_stack <= 512;
    std::printf("budget (median <= 1500, worst <= 2 x median, stack <= 512 B): %s (worst: case %ld, %.0f)\n",
                budget_ok ? "met" : "NOT met", worst_case, worst);
  }
  if (!opt.summary.empty()) {
    std::ofstream js(opt.summary);
    js << "{\n  \"cases\": " << replay::kCaseCount << ",\n  \"bit_identical\": " << equal_cases
       << ",\n  \"first_difference\": " << first_difference << ",\n  \"flight_steps_sign_may_flip\": " << flip_steps
       << ",\n  \"fields\": {";
    for (int f = 0; f < 8; ++f) {
      js << (f ? "," : "") << "\n    \"" << names[f] << "\": {\"max_difference\": " << max_diff[f]
         << ", \"max_bound_flight\": " << max_bound[f]
         << ", \"median_bound_flight_no_flip\": " << median(smooth_bound[f]) << ", \"max_ratio\": " << max_ratio[f] << "}";
    }
    js << "\n  },\n  \"kinds\": {";
    for (int k = 0; k < 3; ++k) {
      const double mx = by_kind[k].empty() ? 0 : *std::max_element(by_kind[k].begin(), by_kind[k].end());
      const double mn = by_kind[k].empty() ? 0 : *std::min_element(by_kind[k].begin(), by_kind[k].end());
      js << (k ? "," : "") << "\n    \"" << kind_names[k] << "\": {\"cases\": " << stack_by_kind[k].size()
         << ", \"instructions_median\": " << median(by_kind[k]) << ", \"instructions_min\": " << mn
         << ", \"instructions_max\": " << mx << ", \"stack_max\": "
         << *std::max_element(stack_by_kind[k].begin(), stack_by_kind[k].end()) << "}";
    }
    js << "\n  },\n  \"worst_case\": " << worst_case << "\n}\n";
  }
  if (failures > 0) {
    std::fprintf(stderr, "compare_target: %ld of %u commands outside %s\n", failures, replay::kCaseCount,
                 opt.bit_identical ? "bit identity" : "their bound");
    return 1;
  }
  return budget_ok ? 0 : 1;
}
