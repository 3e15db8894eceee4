// The mixer between the inputs U1..U4 and the squared rotor speeds W_i = Omega_i^2: the
// forward map U = B W of the rotor layout (rotor_geometry.hpp; for the paper's plus frame,
// eq. (10) corrected per ERRATA items 6-7) and its inverse under the rotor limits, the
// prioritised allocation of allocation.hpp.
// The forward map (to_inputs) is also what the simulated plant uses, with the plant's own
// parameters, so parameter perturbations act physically.
#ifndef ROTORFORGE_RUNTIME_MIXER_HPP
#define ROTORFORGE_RUNTIME_MIXER_HPP

#include <cmath>
#include <limits>

#include "runtime/allocation.hpp"
#include "runtime/lane_ops.hpp"
#include "runtime/rotor_geometry.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge {

// U = B W, the rotors' effect. Templated on the element type alone (B of one vehicle per
// element) so that the batched plant applies the same map to SIMD lanes of vehicles.
template <class T>
inline void rotor_inputs(const T (&b)[4][4], const T (&w)[4], T (&u)[4]) noexcept {
  for (int r = 0; r < 4; ++r) u[r] = b[r][0] * w[0] + b[r][1] * w[1] + b[r][2] * w[2] + b[r][3] * w[3];
}

// The gyroscopic rotor speed varpi = sum s_i Omega_i of W = Omega^2 (ERRATA item 1 for the
// plus frame: Omega1 - Omega2 + Omega3 - Omega4); a W below 0 (or NaN) counts as 0.
template <class T>
inline T rotor_gyro_speed(const T (&spin)[4], const T (&w)[4]) noexcept {
  using std::sqrt;
  T varpi = T(0);
  for (int i = 0; i < 4; ++i) varpi += spin[i] * sqrt(LaneOps<T>::positive_part(w[i]));
  return varpi;
}

template <class T>
class Mixer {
 public:
  Mixer() noexcept { configure(paper_vehicle<T>(), std::numeric_limits<T>::infinity(), T(0)); }
  Mixer(const VehicleParams<T>& p, T max_rotor_speed, T min_rotor_speed = T(0)) noexcept {
    configure(p, max_rotor_speed, min_rotor_speed);
  }

  // Rotor speed limits [rad/s]; max infinity means no upper limit (the paper models none).
  void configure(const VehicleParams<T>& p, T max_rotor_speed, T min_rotor_speed = T(0)) noexcept {
    eff_ = rotor_effectiveness(p);
    max_sq_ = std::isinf(max_rotor_speed) ? std::numeric_limits<T>::infinity()
                                          : max_rotor_speed * max_rotor_speed;
    min_sq_ = min_rotor_speed > T(0) ? min_rotor_speed * min_rotor_speed : T(0);
    allocation_.configure(eff_, min_sq_, max_sq_);
  }

  // U -> W. Writes the requested W = B^-1 U (unbounded) and the applied W of the prioritised
  // allocation, and says what was given up.
  AllocationResult allocate(const T (&u)[4], T (&requested)[4], T (&applied)[4]) const noexcept {
    return allocation_.allocate(u, requested, applied);
  }

  // The requested W = B^-1 U alone: what rotors without limits would be given.
  void request(const T (&u)[4], T (&requested)[4]) const noexcept { allocation_.request(u, requested); }

  // As allocate(); returns true when the requested W left [Omega_min^2, Omega_max^2].
  bool to_rotor_speeds_squared(const T (&u)[4], T (&requested)[4], T (&applied)[4]) const noexcept {
    return allocation_.allocate(u, requested, applied).outside;
  }

  // W -> U, the rotors' effect U = B W.
  void to_inputs(const T (&w)[4], T (&u)[4]) const noexcept { rotor_inputs(eff_.b, w, u); }

  // The gyroscopic rotor speed varpi = sum s_i Omega_i (rotor_gyro_speed above).
  T gyro_speed(const T (&w)[4]) const noexcept { return rotor_gyro_speed(eff_.spin, w); }

  T max_rotor_speed_squared() const noexcept { return max_sq_; }
  T min_rotor_speed_squared() const noexcept { return min_sq_; }
  bool valid() const noexcept { return eff_.valid; }
  const RotorEffectiveness<T>& effectiveness() const noexcept { return eff_; }
  const PrioritisedAllocation<T>& allocation() const noexcept { return allocation_; }

 private:
  RotorEffectiveness<T> eff_{};
  PrioritisedAllocation<T> allocation_{};
  T max_sq_{};
  T min_sq_{};
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_MIXER_HPP
