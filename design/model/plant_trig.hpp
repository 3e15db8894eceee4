// The plant's sine and cosine, one function template for the scalar engine (T = double) and
// the batched engine (T = a std::experimental::simd of doubles): glibc's std::sin and
// libstdc++'s simd sin differ in the last bit, so a plant that called the one in the scalar
// engine and the other in the batched engine would fly two slightly different vehicles.
// This one is made of +, - and * only, which a simd lane rounds exactly as a double does, so
// each lane gets the scalar engine's value whatever its neighbours; both values come from one
// argument reduction, inlined, which is faster than two library calls.
//
// Method (fdlibm's): n = nearest integer to x * 2/pi, r = x - n pi/2 with pi/2 split in three
// parts (exact products for |n| < 2^20), then fdlibm's minimax polynomials for sin and cos on
// [-pi/4, pi/4] (error below 1 ulp) and the quadrant n mod 4. Beyond |x| = 1e5 (and for NaN
// and infinities) a lane takes std::sin and std::cos instead, lane by lane: no flight gets
// there, but the answer stays a sine and stays lane-independent.
#pragma once

#include <cmath>
#include <experimental/simd>

namespace rotorforge::model {

namespace trig_detail {
namespace stdx = std::experimental;

inline double select(bool m, double a, double b) noexcept { return m ? a : b; }
template <class A>
stdx::simd<double, A> select(const stdx::simd_mask<double, A>& m, const stdx::simd<double, A>& a,
                             stdx::simd<double, A> b) noexcept {
  stdx::where(m, b) = a;
  return b;
}

constexpr double kLimit = 1e5;  // beyond: the library's functions (NaN and infinities too)
inline bool any_out_of_range(double x) noexcept { return !(std::fabs(x) < kLimit); }
template <class A>
bool any_out_of_range(const stdx::simd<double, A>& x) noexcept {
  return !stdx::all_of(stdx::abs(x) < kLimit);
}

// x + 1.5 * 2^52 - 1.5 * 2^52 rounds x to the nearest integer (ties to even) for |x| < 2^51:
// additions only, so the same in every lane (the library must not be built with -ffast-math).
template <class T>
T round_to_integer(const T& x) noexcept {
  constexpr double kMagic = 6755399441055744.0;  // 1.5 * 2^52
  return (x + kMagic) - kMagic;
}

inline void library_sin_cos(double x, double& s, double& c) noexcept {
  s = std::sin(x);
  c = std::cos(x);
}
template <class A>
void library_sin_cos(const stdx::simd<double, A>& x, stdx::simd<double, A>& s, stdx::simd<double, A>& c) noexcept {
  for (std::size_t l = 0; l < x.size(); ++l)
    if (!(std::fabs(x[l]) < kLimit)) {
      s[l] = std::sin(x[l]);
      c[l] = std::cos(x[l]);
    }
}
}  // namespace trig_detail

// Forced inline: as a call of its own for each of the three angles, the SIMD instantiation
// reloaded its two dozen constants every time (2.5 % of a batched step's instructions).
template <class T>
[[gnu::always_inline]] inline void sin_cos(const T& x, T& s, T& c) noexcept {
  using trig_detail::select;
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPio2_2 = 6.07710050630396597660e-11;  // next 33 bits
  constexpr double kPio2_3 = 2.02226624871116645580e-21;  // next 33 bits
  const T n = trig_detail::round_to_integer(T(x * kTwoOverPi));
  const T r = ((x - n * kPio2_1) - n * kPio2_2) - n * kPio2_3;
  const T z = r * r;
  // fdlibm __kernel_sin and __kernel_cos with the tail of r taken as 0.
  const T sr = r + (z * r) * (-1.66666666666666324348e-01 +
                              z * (8.33333333332248946124e-03 +
                                   z * (-1.98412698298579493134e-04 +
                                        z * (2.75573137070700676789e-06 +
                                             z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const T cpoly = z * (4.16666666666666019037e-02 +
                       z * (-1.38888888888741095749e-03 +
                            z * (2.48015872894767294178e-05 +
                                 z * (-2.75573143513906633035e-07 +
                                      z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const T hz = 0.5 * z;
  const T w = 1.0 - hz;
  const T cr = w + (((1.0 - w) - hz) + z * cpoly);
  // The quadrant n mod 4 = 4 (n/4 - floor(n/4)), exact in doubles.
  const T quarter = n * 0.25;
  T fl = trig_detail::round_to_integer(quarter);
  fl = select(fl > quarter, T(fl - 1.0), fl);
  const T q = (quarter - fl) * 4.0;
  const auto odd = (q == 1.0) || (q == 3.0);
  const auto sin_negative = q >= 2.0;
  const auto cos_negative = (q == 1.0) || (q == 2.0);
  const T s0 = select(odd, cr, sr), c0 = select(odd, sr, cr);
  s = select(sin_negative, T(-s0), s0);
  c = select(cos_negative, T(-c0), c0);
  if (trig_detail::any_out_of_range(x)) trig_detail::library_sin_cos(x, s, c);
}

}  // namespace rotorforge::model
