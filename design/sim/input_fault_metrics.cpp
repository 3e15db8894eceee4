#include "design/sim/input_fault_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace rotorforge::sim {

void InputFaultAccumulator::on_sample(double t, const double (&f)[4], const std::array<double, 4>& f_hat) {
  if (t < onset_) return;
  samples_.push_back(Sample{t, {f[0], f[1], f[2], f[3]}, f_hat});
}

InputFaultMetrics InputFaultAccumulator::finish() const {
  InputFaultMetrics m;
  m.present = true;
  m.onset = onset_;
  for (const Sample& s : samples_)
    for (int i = 0; i < 4; ++i) m.max_fault[i] = std::max(m.max_fault[i], std::fabs(s.f[i]));
  const double largest = *std::max_element(m.max_fault.begin(), m.max_fault.end());
  for (int i = 0; i < 4; ++i) {
    // The settling clock: the last sample outside the band (settled from the next one on).
    const double band = 0.05 * m.max_fault[i];
    double last_outside = onset_;
    bool ever_outside = false;
    double sum_sq = 0.0;
    long n = 0;
    for (const Sample& s : samples_) {
      const double e = std::fabs(s.f_hat[i] - s.f[i]);
      if (!(e <= band)) {
        last_outside = s.t;
        ever_outside = true;
      }
      if (s.t >= onset_ + 2.0) {
        sum_sq += e * e;
        ++n;
      }
    }
    const bool reached = m.max_fault[i] > 1e-6 * largest && largest > 0.0;
    const bool settled = !samples_.empty() && last_outside < samples_.back().t;
    m.settling_time[i] = reached && settled ? (ever_outside ? last_outside - onset_ : 0.0) : NAN;
    m.rms_error[i] = n > 0 ? std::sqrt(sum_sq / n) : NAN;
  }
  return m;
}

}  // namespace rotorforge::sim
