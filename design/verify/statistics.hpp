// The statistics of a campaign: the Wilson score interval of a pass rate and nearest-rank
// percentiles (docs/verification.md says why these).
#pragma once

#include <array>
#include <vector>

namespace rotorforge::verify {

// The 95 % Wilson score interval of `passed` successes in `n` trials (Wilson, JASA 1927):
//   (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n),  z = 1.959964.
// Unlike p +- z sqrt(p(1-p)/n) it stays inside [0, 1] and does not collapse to a point at
// p = 0 or 1, which is where a good controller's campaign lands.
std::array<double, 2> wilson_interval(long passed, long n, double z = 1.959963984540054) noexcept;

// Nearest-rank percentile (q in [0, 100]) of values: the smallest value with at least q % of
// the values at or below it. values need not be sorted; NaN when empty.
double percentile(std::vector<double> values, double q);

}  // namespace rotorforge::verify
