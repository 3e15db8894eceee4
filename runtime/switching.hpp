// The switching function sw(s) of the sliding-mode laws (14), (17) and (43).
// The paper prints sign(s). A discontinuous sign chatters at the sample rate in a sampled
// implementation, so two continuous boundary-layer forms are offered as well:
//   kSign:       sw(s) = sign(s)                    (as printed; sign(0) = 0)
//   kSaturation: sw(s) = sat(s / Phi), clipped to [-1, 1]
//   kTanh:       sw(s) = tanh(s / Phi)
// With a boundary layer Phi, the reaching argument of (16) and (19) holds outside |s| > Phi
// (kSaturation) and the surface converges to a band of width O(Phi) instead of to s = 0.
#ifndef ROTORFORGE_RUNTIME_SWITCHING_HPP
#define ROTORFORGE_RUNTIME_SWITCHING_HPP

#include <cmath>

namespace rotorforge {

enum class Switching { kSign, kSaturation, kTanh };

namespace detail {
// sign(s) as the difference of two comparisons, without a branch: a sliding-mode law
// chatters, so s changes sign from one sample to the next, and on a host CPU a branch on it
// is mispredicted about as often as not. 1 - 0, 0 - 1 and 0 - 0 are exactly 1, -1 and +0
// (also for NaN), the values of the nested comparisons in the float form below.
template <class T>
inline T sign_switch(T s) noexcept {
  return T(s > T(0)) - T(s < T(0));
}
// float is the firmware's scalar: a Cortex-M4F has no floating-point select, and the
// difference above costs it two conversions and about ten instructions more per axis than
// the comparisons (the target's instruction budget, tests/target).
inline float sign_switch(float s) noexcept { return s > 0.0f ? 1.0f : (s < 0.0f ? -1.0f : 0.0f); }
}  // namespace detail

// sw(s) for the given form. boundary_layer is Phi > 0; a Phi that is not positive (or NaN)
// is the limit Phi -> 0 of both boundary-layer forms, i.e. sign(s).
template <class T>
inline T switching_function(Switching form, T s, T boundary_layer) noexcept {
  const bool has_layer = boundary_layer > T(0);
  if (form == Switching::kSaturation && has_layer) {
    const T r = s / boundary_layer;
    return r > T(1) ? T(1) : (r < T(-1) ? T(-1) : r);
  }
  if (form == Switching::kTanh && has_layer) {
    return std::tanh(s / boundary_layer);
  }
  return detail::sign_switch(s);
}

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_SWITCHING_HPP
