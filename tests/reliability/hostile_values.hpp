// Random states, references and thrust-fault estimates for the property tests of the
// controller's output guards (runtime/controller.hpp): ordinary flight values mixed with the
// values that break naive arithmetic: huge (products overflow), tiny and subnormal
// (quotients overflow, flush-to-zero paths), signed zeros, the type's max, infinities, NaNs,
// roll and pitch at exactly +-pi/2 (the singularity of (2b) and (42)), and references asking
// the vehicle to accelerate downwards faster than gravity (v6 <= 0 in (41), ERRATA 10-11).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "runtime/types.hpp"

namespace rotorforge::testing {

// How a sample was drawn, so that the test can show every kind was exercised.
enum class SampleKind { kFlight, kDownward, kHostile, kOneNonFinite, kCount };

template <class T>
struct HostileSample {
  T x[12];
  Reference<T> r;
  T fault_estimate;
  SampleKind kind;
};

template <class T>
class HostileValues {
 public:
  explicit HostileValues(std::uint64_t seed) : rng_(seed) {}

  HostileSample<T> next() {
    HostileSample<T> s{};
    const double p = unit_(rng_);
    s.kind = p < 0.40 ? SampleKind::kFlight
           : p < 0.60 ? SampleKind::kDownward
           : p < 0.85 ? SampleKind::kHostile
                      : SampleKind::kOneNonFinite;
    if (s.kind == SampleKind::kHostile) {
      for (T& v : s.x) v = any();
      for (T* v : entries(s.r)) *v = any();
      s.fault_estimate = chance(0.5) ? T(0) : any();
      return s;
    }
    flight(s);
    if (s.kind == SampleKind::kDownward) {
      // v6 = z_r'' + rho5 (z_r' - z') + z_err + g + a11 z' + rho6 s_p3 of (39): a reference
      // accelerating downwards faster than g, or far below, drives it to <= 0.
      if (chance(0.5)) {
        s.r.acceleration[2] = -T(9.81) - T(uniform(1.0, 200.0));
      } else {
        s.r.position[2] = s.x[kZ] - T(uniform(20.0, 1000.0));
      }
    }
    if (s.kind == SampleKind::kOneNonFinite) {
      const T bad = non_finite();
      const int where = static_cast<int>(index_(rng_) % 25);
      if (where < 12) s.x[where] = bad;
      else if (where < 24) *entries(s.r)[where - 12] = bad;
      else s.fault_estimate = bad;
    }
    return s;
  }

  static constexpr T kHalfPi = T(1.5707963267948966);

 private:
  // The 12 scalar entries of a reference, in a fixed order.
  struct Entries {
    T* p[12];
    T** begin() { return p; }
    T** end() { return p + 12; }
    T*& operator[](int i) { return p[i]; }
  };
  static Entries entries(Reference<T>& r) {
    Entries e{};
    int n = 0;
    for (int j = 0; j < 3; ++j) {
      e.p[n++] = &r.position[j];
      e.p[n++] = &r.velocity[j];
      e.p[n++] = &r.acceleration[j];
    }
    e.p[n++] = &r.yaw;
    e.p[n++] = &r.yaw_rate;
    e.p[n++] = &r.yaw_acceleration;
    return e;
  }

  bool chance(double p) { return unit_(rng_) < p; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit_(rng_); }
  T sign() { return chance(0.5) ? T(1) : T(-1); }

  // A flight-like state and reference; roll and pitch sometimes at or near +-pi/2.
  void flight(HostileSample<T>& s) {
    for (T& v : s.x) v = T(uniform(-3.0, 3.0));
    for (int a : {kPhi, kTheta}) {
      const double q = unit_(rng_);
      if (q < 0.10) s.x[a] = sign() * kHalfPi;                                   // exactly
      else if (q < 0.20) s.x[a] = sign() * (kHalfPi - T(uniform(0.0, 0.2)));     // the margin
      else s.x[a] = T(uniform(-1.0, 1.0));
    }
    for (T* v : entries(s.r)) *v = T(uniform(-3.0, 3.0));
    s.fault_estimate = chance(0.8) ? T(0) : T(uniform(-3.0, 3.0));
  }

  T non_finite() {
    switch (index_(rng_) % 4) {
      case 0: return std::numeric_limits<T>::quiet_NaN();
      case 1: return -std::numeric_limits<T>::quiet_NaN();
      case 2: return std::numeric_limits<T>::infinity();
      default: return -std::numeric_limits<T>::infinity();
    }
  }

  // Any value of T, weighted towards the troublesome ones.
  T any() {
    using L = std::numeric_limits<T>;
    const int max10 = L::max_exponent10, min10 = L::min_exponent10;
    switch (index_(rng_) % 10) {
      case 0:
      case 1: return T(uniform(-3.0, 3.0));
      case 2: return sign() * T(std::pow(10.0, uniform(1.0, max10)));   // huge
      case 3: return sign() * T(std::pow(10.0, uniform(min10, -1.0)));  // tiny
      case 4: return sign() * L::denorm_min() * T(index_(rng_) % 1000000 + 1);  // subnormal
      case 5: return chance(0.5) ? T(0) : -T(0);
      case 6: return sign() * L::max();
      case 7: return sign() * kHalfPi;
      case 8: return chance(0.2) ? non_finite() : T(uniform(-1e3, 1e3));
      default: return sign() * L::min();  // smallest normal
    }
  }

  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::uniform_int_distribution<std::uint32_t> index_{0, 0xFFFFFFFFu};
};

template <class T>
constexpr T HostileValues<T>::kHalfPi;

}  // namespace rotorforge::testing
