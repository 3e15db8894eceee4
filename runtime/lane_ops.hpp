// Element-wise choices of the runtime code, written once for a scalar and for a group of SIMD
// lanes. The runtime is templated on the scalar type T; the batched simulator evaluates some
// of it on std::experimental::simd lanes (one draw per lane) and specialises LaneOps for that
// type on the design side (design/sim/simd_lane_ops.hpp), so no runtime header needs
// <experimental/simd>. For float and double each operation is the plain scalar expression it
// stands for, and compiles to the same code.
#ifndef ROTORFORGE_RUNTIME_LANE_OPS_HPP
#define ROTORFORGE_RUNTIME_LANE_OPS_HPP

namespace rotorforge {

template <class T>
struct LaneOps {
  // v where v >= 0, else +0 (also for NaN): the part of v a square root takes. A -0 stays
  // -0, whose square root -0 adds nothing to a sum (x + -0 = x, +0 + -0 = +0), so a sum of
  // square roots is that of v > 0 ? v : 0. With >=, a v of exactly 0 (a rotor the
  // allocation holds at a lower limit of 0, every other sample under chattering) takes the
  // same branch as a positive one.
  static T positive_part(T v) noexcept { return v >= T(0) ? v : T(0); }
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_LANE_OPS_HPP
