// The plants of a batch of draws integrated together, one draw per SIMD lane: the RK4 step of
// plant_equations.hpp instantiated on std::experimental::native_simd<double> (batch_group.hpp):
// one AVX2 group of 4 lanes where the CPU has AVX2, two SSE2 groups of 2 otherwise; the same
// numbers either way. Each lane has its own vehicle (coefficients) and input; a lane that is
// not flying (diverged, or a batch with fewer draws than lanes) keeps its state, and its slot
// computes a copy of a flying lane so that it adds no NaN or denormal to the arithmetic.
#pragma once

#include <array>

#include "design/model/plant.hpp"
#include "design/sim/batch_lanes.hpp"

namespace rotorforge::sim {

class BatchPlant {
 public:
  enum class Isa { kBest, kBaseline };  // kBaseline: the default target's groups even with AVX2

  // plants[l]: lane l's plant (null: an empty lane); all of the same model (else
  // std::invalid_argument).
  explicit BatchPlant(const std::array<const model::Plant*, kBatchLanes>& plants, Isa isa = Isa::kBest);

  // One RK4 step of h: x[l] moves under in[l] for every lane l with x[l] non-null.
  void step(const std::array<const model::PlantInput*, kBatchLanes>& in, double h,
            const std::array<model::State*, kBatchLanes>& x) const noexcept;

  bool uses_avx2() const noexcept { return avx2_; }

 private:
  BatchCoefficients coeff_;
  model::PlantModel model_ = model::PlantModel::kDesign;
  bool avx2_ = false;
};

}  // namespace rotorforge::sim
