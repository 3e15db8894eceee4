#include "design/model/motor_lag.hpp"

#include <cmath>

namespace rotorforge::model {

MotorLag::MotorLag(double time_constant, double step) noexcept
    : active_(time_constant > 0 && step > 0), decay_(0), cross_(0), square_(0) {
  if (!active_) return;
  const double r = step / time_constant;
  decay_ = std::exp(-r);
  // expm1 keeps the digits when h << T_m.
  cross_ = -2.0 * std::expm1(-r) / r;
  square_ = -std::expm1(-2.0 * r) / (2.0 * r);
}

void MotorLag::reset(const double (&w)[4]) noexcept {
  for (int i = 0; i < 4; ++i) speed_[i] = w[i] > 0 ? std::sqrt(w[i]) : 0.0;
}

void MotorLag::step(const double (&command_w)[4], double (&mean_w)[4]) noexcept {
  for (int i = 0; i < 4; ++i) {
    const double c = command_w[i] > 0 ? std::sqrt(command_w[i]) : 0.0;
    if (!active_) {
      speed_[i] = c;
      mean_w[i] = command_w[i] > 0 ? command_w[i] : 0.0;
      continue;
    }
    const double d = speed_[i] - c;
    mean_w[i] = c * c + c * d * cross_ + d * d * square_;
    speed_[i] = c + d * decay_;
  }
}

}  // namespace rotorforge::model
