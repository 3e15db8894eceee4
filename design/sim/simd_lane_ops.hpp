// LaneOps (runtime/lane_ops.hpp) for std::experimental::simd lanes: each choice made per lane
// with a mask, the same value in every lane as the scalar expression gives for that lane.
#pragma once

#include <experimental/simd>

#include "runtime/lane_ops.hpp"

namespace rotorforge {

template <class E, class Abi>
struct LaneOps<std::experimental::simd<E, Abi>> {
  using V = std::experimental::simd<E, Abi>;
  static V positive_part(V v) noexcept {
    V r = v;
    where(!(v >= V(0)), r) = V(0);
    return r;
  }
};

}  // namespace rotorforge
