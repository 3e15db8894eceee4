// Wind on the vehicle: a constant mean wind plus gusts, acting through the plant's own
// translational drag. The drag of (6) is -d .* dP for still air; in a wind w it acts on the
// airspeed, -d .* (dP - w), so the wind adds (d / m) .* w to the translational accelerations
// (channels x, y, z of PlantInput::acceleration_disturbance). The gusts are a first-order
// Gauss-Markov (Ornstein-Uhlenbeck) process per axis with standard deviation `gust_intensity`
// and correlation time `gust_time_constant`, discretised exactly at `gust_sample_time` and
// held in between, started from its stationary distribution. Its numbers come from a
// counter stream (counter_rng.hpp), so a draw's gusts do not depend on where it runs.
#pragma once

#include <array>
#include <cstdint>

#include "design/sim/counter_rng.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::sim {

struct WindSpec {
  std::array<double, 3> mean = {0, 0, 0};  // [m/s], world frame
  double gust_intensity = 0.0;             // [m/s], standard deviation per axis
  double gust_time_constant = 2.0;         // [s]
  double gust_sample_time = 0.01;          // [s]
  std::uint64_t seed = 1, draw = 0, stream = 0;
  bool enabled() const noexcept {
    return mean[0] != 0 || mean[1] != 0 || mean[2] != 0 || gust_intensity > 0;
  }
};

class WindField {
 public:
  // plant: the plant's own parameters (its drag and mass turn airspeed into acceleration).
  WindField(const WindSpec& spec, const VehicleParams<double>& plant) noexcept;
  // Adds the wind's drag acceleration at time t (t must not decrease between calls).
  void add_acceleration(double t, double (&disturbance)[6]) noexcept;
  // The wind velocity held at the last call [m/s].
  const std::array<double, 3>& velocity() const noexcept { return velocity_; }

 private:
  WindSpec spec_;
  CounterStream rng_;
  double drag_per_mass_[3];
  double decay_ = 0.0, innovation_ = 0.0;
  std::array<double, 3> gust_ = {0, 0, 0};
  std::array<double, 3> velocity_ = {0, 0, 0};
  long next_index_ = 0;
};

}  // namespace rotorforge::sim
