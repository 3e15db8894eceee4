#include "design/tuning/decision_space.hpp"

#include <algorithm>
#include <cmath>

#include "design/common/errors.hpp"
#include "design/spec/key_table.hpp"

namespace rotorforge::tuning {

int DecisionSpace::entries_of(const std::string& gain) noexcept {
  if (gain == "c" || gain == "k" || gain == "k_bs" || gain == "eta" || gain == "integral") return 3;
  if (gain == "rho") return 6;
  if (gain == "boundary_layer" || gain == "command_filter.frequency" ||
      gain == "command_filter.feedforward_frequency")
    return 1;
  return 0;
}

namespace {
template <class Gains>
auto& entry_of(Gains& g, const std::string& gain, int index) {
  if (gain == "c") return g.c[index];
  if (gain == "k") return g.k[index];
  if (gain == "rho") return g.rho[index];
  if (gain == "k_bs") return g.k_bs[index];
  if (gain == "eta") return g.eta[index];
  if (gain == "integral") return g.integral[index];
  if (gain == "boundary_layer") return g.boundary_layer;
  if (gain == "command_filter.feedforward_frequency") return g.feedforward_frequency;
  return g.filter_frequency;  // "command_filter.frequency", the only other tunable gain
}
}  // namespace

double& gain_entry(ControllerGains<double>& g, const std::string& gain, int index) {
  return entry_of(g, gain, index);
}

double gain_entry(const ControllerGains<double>& g, const std::string& gain, int index) {
  return entry_of(g, gain, index);
}

namespace {
// The y-channel entry that repeats an x-channel entry on a symmetric vehicle: roll and pitch
// of the attitude gains (index 0 and 1), x and y of the position loop (rho1, rho2 and rho3,
// rho4; integral 0 and 1). -1: not tied.
int tied_to(const std::string& gain, int index) {
  if (gain == "rho") return index == 2 ? 0 : index == 3 ? 1 : -1;
  if (entries_per_axis_gain(gain)) return index == 1 ? 0 : -1;
  return -1;
}
}  // namespace

bool entries_per_axis_gain(const std::string& gain) noexcept {
  return gain == "c" || gain == "k" || gain == "k_bs" || gain == "eta" || gain == "integral";
}

DecisionSpace::DecisionSpace(const spec::TuningSettings& t, const std::string& file, bool tie_xy) {
  if (t.parameters.empty())
    throw InputError(file, t.line, "tuning.parameters", "name at least one gain to tune");
  for (std::size_t i = 0; i < t.parameters.size(); ++i) {
    const std::string& name = t.parameters[i];
    const spec::KeyInfo* key = spec::find_key("controller." + name);
    const int n = entries_of(name);
    if (!key || !key->tunable || n == 0)
      throw InputError(file, t.line, "tuning.parameters", "`" + name + "` is not a tunable gain");
    if (std::find(t.parameters.begin(), t.parameters.begin() + static_cast<long>(i), name) !=
        t.parameters.begin() + static_cast<long>(i))
      throw InputError(file, t.line, "tuning.parameters", "`" + name + "` is listed twice");
    std::array<double, 2> b = {key->tune_min, key->tune_max};
    for (const auto& nb : t.bounds)
      if (nb.first == name) b = nb.second;
    const std::string field = "tuning.bounds." + name;
    if (!(b[0] > 0) || !std::isfinite(b[1]))
      throw InputError(file, t.line, field, "bounds must be positive and finite (the search is in log space)");
    if (!(b[0] < b[1])) throw InputError(file, t.line, field, "inverted bounds: min must be below max");
    for (int j = 0; j < n; ++j) {
      if (tie_xy && tied_to(name, j) >= 0) continue;  // set with its x-channel twin
      DecisionEntry e;
      e.gain = name;
      e.index = j;
      e.label = n == 1 ? name : name + "[" + std::to_string(j) + "]";
      e.min = b[0];
      e.max = b[1];
      if (tie_xy)
        for (int k = 0; k < n; ++k)
          if (tied_to(name, k) == j) {
            e.tied.push_back(k);
            e.label += "=" + name + "[" + std::to_string(k) + "]";
          }
      entries_.push_back(e);
    }
  }
}

bool DecisionSpace::has(const std::string& gain) const noexcept {
  for (const DecisionEntry& e : entries_)
    if (e.gain == gain) return true;
  return false;
}

std::vector<double> DecisionSpace::lower() const {
  std::vector<double> v;
  for (const DecisionEntry& e : entries_) v.push_back(std::log(e.min));
  return v;
}

std::vector<double> DecisionSpace::upper() const {
  std::vector<double> v;
  for (const DecisionEntry& e : entries_) v.push_back(std::log(e.max));
  return v;
}

std::vector<double> DecisionSpace::encode(const ControllerGains<double>& g) const {
  std::vector<double> x;
  for (const DecisionEntry& e : entries_)
    x.push_back(std::log(std::clamp(gain_entry(g, e.gain, e.index), e.min, e.max)));
  return x;
}

ControllerGains<double> DecisionSpace::decode(const std::vector<double>& x,
                                              const ControllerGains<double>& base) const {
  ControllerGains<double> g = base;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const DecisionEntry& e = entries_[i];
    // exp(log(max)) can land an ulp outside the bound; the gain must stay inside it.
    const double v = std::clamp(std::exp(x[i]), e.min, e.max);
    gain_entry(g, e.gain, e.index) = v;
    for (int k : e.tied) gain_entry(g, e.gain, k) = v;
  }
  return g;
}

}  // namespace rotorforge::tuning
