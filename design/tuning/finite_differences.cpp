#include "design/tuning/finite_differences.hpp"

namespace rotorforge::tuning {

Probes make_probes(const std::vector<double>& x, const std::vector<double>& lb, const std::vector<double>& ub,
                   double h) {
  Probes p;
  const std::size_t n = x.size();
  p.plus.assign(n, -1);
  p.minus.assign(n, -1);
  p.spacing.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const bool up = x[i] + h <= ub[i], down = x[i] - h >= lb[i];
    auto add = [&](double v) {
      std::vector<double> q = x;
      q[i] = v;
      p.points.push_back(q);
      return static_cast<int>(p.points.size() - 1);
    };
    if (up) p.plus[i] = add(x[i] + h);
    if (down) p.minus[i] = add(x[i] - h);
    if (!up && !down) {
      // A box narrower than 2h: difference across the whole of it.
      p.plus[i] = add(ub[i]);
      p.minus[i] = add(lb[i]);
      p.spacing[i] = ub[i] - lb[i];
    } else {
      p.spacing[i] = (up && down) ? 2 * h : h;
    }
  }
  return p;
}

std::vector<double> difference_quotients(const Probes& p, const std::vector<double>& v, double center) {
  std::vector<double> d(p.plus.size(), 0.0);
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (!(p.spacing[i] > 0)) continue;
    const double hi = p.plus[i] >= 0 ? v[static_cast<std::size_t>(p.plus[i])] : center;
    const double lo = p.minus[i] >= 0 ? v[static_cast<std::size_t>(p.minus[i])] : center;
    d[i] = (hi - lo) / p.spacing[i];
  }
  return d;
}

}  // namespace rotorforge::tuning
