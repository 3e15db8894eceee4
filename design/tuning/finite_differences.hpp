// Derivatives of simulated quantities by finite differences in the (log-space) decision
// vector: central differences (f(x + h e_i) - f(x - h e_i)) / 2h, with h = 0.01 (a 1 %
// change of the gain); at a bound, where one probe would leave the box, the one-sided
// difference from x towards the inside. All probes of one gradient are one parallel batch of
// the evaluator (every probe times every scenario), combined in a fixed order.
#pragma once

#include <vector>

#include "design/tuning/evaluator.hpp"

namespace rotorforge::tuning {

struct Probes {
  std::vector<std::vector<double>> points;  // the probe points, in the order of entries
  std::vector<int> plus, minus;             // per entry: index into points, or -1 (x itself)
  std::vector<double> spacing;              // per entry: the distance between the two points used
};

// The probes around x inside [lb, ub] with step h.
Probes make_probes(const std::vector<double>& x, const std::vector<double>& lb, const std::vector<double>& ub,
                   double h);

// d value / dx_i from the probes' values and the value at x.
std::vector<double> difference_quotients(const Probes& p, const std::vector<double>& probe_values, double center);

constexpr double kDifferenceStep = 0.01;

}  // namespace rotorforge::tuning
