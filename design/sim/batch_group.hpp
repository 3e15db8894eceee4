// One RK4 step of a group of lanes of a batch (batch_plant.cpp): the lanes [first, first +
// V::size()) of the batch's lane-contiguous arrays loaded into V, plant_rk4_step, stored back.
// Instantiated for the default target's native_simd (batch_plant.cpp) and, where the CPU has
// it, for AVX2's (batch_group_avx2.cpp, a translation unit of its own built with -mavx2).
#pragma once

#include <experimental/simd>

#include "design/model/plant_equations.hpp"
#include "design/sim/batch_lanes.hpp"
#include "design/sim/simd_lane_ops.hpp"
#include "runtime/mixer.hpp"

namespace rotorforge::sim::detail {

template <class V>
void step_group(model::PlantModel m, const BatchCoefficients& c, BatchStep& s, double h, int first) noexcept {
  namespace stdx = std::experimental;
  const auto at = [first](const double(&row)[kBatchLanes]) { return V(row + first, stdx::element_aligned); };
  model::PlantCoefficients<V> k;
  for (int i = 0; i < 12; ++i) k.a[i] = at(c.a[i]);
  k.gravity = at(c.gravity);
  for (int i = 0; i < 3; ++i) {
    k.inertia[i] = at(c.inertia[i]);
    k.rotational_drag[i] = at(c.rotational_drag[i]);
    k.translational_drag[i] = at(c.translational_drag[i]);
  }
  k.rotor_inertia = at(c.rotor_inertia);
  k.mass = at(c.mass);
  // Plant::resolve on the lanes: U = B W plus the thrust fault, and varpi (runtime/mixer.hpp).
  V b[4][4], spin[4], w[4];
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) b[i][j] = at(c.rotor_b[i][j]);
    spin[i] = at(c.rotor_spin[i]);
    w[i] = at(s.w[i]);
  }
  model::PlantForcing<V> f;
  rotor_inputs(b, w, f.u);
  f.u[3] += at(s.thrust_fault);
  f.varpi = rotor_gyro_speed(spin, w);
  for (int i = 0; i < 6; ++i) f.acceleration_disturbance[i] = at(s.d[i]);
  model::StateOf<V> x;
  for (int i = 0; i < kStateSize; ++i) x[i] = at(s.x[i]);
  model::plant_rk4_step(m, k, f, h, x);
  for (int i = 0; i < kStateSize; ++i) x[i].copy_to(s.x[i] + first, stdx::element_aligned);
}

// The AVX2 instantiation for the whole batch (batch_group_avx2.cpp); only to be called when
// the CPU has AVX2.
void step_batch_avx2(model::PlantModel m, const BatchCoefficients& c, BatchStep& s, double h) noexcept;

}  // namespace rotorforge::sim::detail
