// The batch's width and its lane-contiguous arrays (one row per quantity, one column per
// lane), shared by the batched plant and its SIMD groups.
#pragma once

#include "runtime/types.hpp"

namespace rotorforge::sim {

// Lanes per batch: one AVX2 register, or two SSE2 registers of the default x86-64 target.
// With GCC 12, two groups of native_simd<double> stepped the plant 1.8x faster per lane than
// one fixed_size_simd<double, 4> (108 against 195 ns per lane-step), so a batch is flown as
// groups of the native width.
inline constexpr int kBatchLanes = 4;

struct BatchCoefficients {
  double a[12][kBatchLanes];
  double gravity[kBatchLanes];
  double inertia[3][kBatchLanes];
  double rotor_inertia[kBatchLanes];
  double rotational_drag[3][kBatchLanes];
  double translational_drag[3][kBatchLanes];
  double mass[kBatchLanes];
  double rotor_b[4][4][kBatchLanes];  // U = B W of each lane's rotors (Mixer::effectiveness)
  double rotor_spin[4][kBatchLanes];
};

// What one step of a batch holds: the states and the plants' inputs (model::PlantInput per
// lane; the group resolves them into U and varpi as Plant::resolve does).
struct BatchStep {
  double x[kStateSize][kBatchLanes];
  double w[4][kBatchLanes];
  double thrust_fault[kBatchLanes];
  double d[6][kBatchLanes];
};

}  // namespace rotorforge::sim
