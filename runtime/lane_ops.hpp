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
  // v where v > 0, else 0 (also for NaN).
  static T positive_part(T v) noexcept { return v > T(0) ? v : T(0); }
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_LANE_OPS_HPP
