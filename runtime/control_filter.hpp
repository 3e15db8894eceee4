// Optional first-order low-pass filter on the attitude inputs U1..U3: the paper's b/(s + b)
// with b = 8 rad/s (Section V, Fig. 5(b)-(d)), which trades a small delay for a smoother,
// less chattering torque command.
//
// Discretisation: exact zero-order hold of y' = b (u - y):
//   y_{k+1} = e^{-b h} y_k + (1 - e^{-b h}) u_k,
// with e^{-b h} computed once in configure(). update(u_k) returns y_{k+1}, the filter output
// at the end of the period over which u_k is held (no added one-sample delay).
#ifndef ROTORFORGE_RUNTIME_CONTROL_FILTER_HPP
#define ROTORFORGE_RUNTIME_CONTROL_FILTER_HPP

#include <cmath>

namespace rotorforge {

template <class T, int N>
class ControlFilter {
 public:
  ControlFilter() noexcept = default;
  ControlFilter(T bandwidth, T sample_period) noexcept { configure(bandwidth, sample_period); }

  // bandwidth b [rad/s] and sample_period h [s] positive and finite (validated by the design
  // layer); anything else gives a pass-through filter.
  void configure(T bandwidth, T sample_period) noexcept {
    const bool valid = bandwidth > T(0) && sample_period > T(0) && std::isfinite(bandwidth) &&
                       std::isfinite(sample_period);
    pole_ = valid ? std::exp(-bandwidth * sample_period) : T(0);
    reset();
  }

  // Forget the state; the next update starts at its input (no start-up transient).
  void reset() noexcept {
    for (int i = 0; i < N; ++i) y_[i] = T(0);
    started_ = false;
  }

  // Filters u in place.
  void update(T (&u)[N]) noexcept {
    if (!started_) {
      for (int i = 0; i < N; ++i) y_[i] = u[i];
      started_ = true;
    }
    for (int i = 0; i < N; ++i) {
      y_[i] = pole_ * y_[i] + (T(1) - pole_) * u[i];
      u[i] = y_[i];
    }
  }

  // e^{-b h}; 0 for the pass-through filter.
  T pole() const noexcept { return pole_; }

 private:
  T pole_ = T(0);
  T y_[N] = {};
  bool started_ = false;
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_CONTROL_FILTER_HPP
