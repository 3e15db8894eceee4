#include "design/sim/batch_plant.hpp"

#include <experimental/simd>
#include <stdexcept>

#include "design/sim/batch_group.hpp"

namespace rotorforge::sim {

namespace {
using V = std::experimental::native_simd<double>;
constexpr int kWidth = static_cast<int>(V::size());
static_assert(kBatchLanes % kWidth == 0, "a batch is whole groups of the native width");

bool cpu_has_avx2() noexcept {
#if defined(ROTORFORGE_HAVE_AVX2_GROUP)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}
}  // namespace

BatchPlant::BatchPlant(const std::array<const model::Plant*, kBatchLanes>& plants, Isa isa)
    : coeff_{}, avx2_(isa == Isa::kBest && cpu_has_avx2()) {
  const model::Plant* first = nullptr;
  for (const model::Plant* p : plants)
    if (p && !first) first = p;
  if (!first) throw std::logic_error("BatchPlant: a batch without a plant");
  model_ = first->model();
  for (int l = 0; l < kBatchLanes; ++l) {
    const model::Plant* p = plants[l] ? plants[l] : first;
    if (p->model() != model_) throw std::invalid_argument("BatchPlant: lanes of different plant models");
    const model::PlantCoefficients<double>& k = p->coefficients();
    for (int i = 0; i < 12; ++i) coeff_.a[i][l] = k.a[i];
    coeff_.gravity[l] = k.gravity;
    for (int i = 0; i < 3; ++i) {
      coeff_.inertia[i][l] = k.inertia[i];
      coeff_.rotational_drag[i][l] = k.rotational_drag[i];
      coeff_.translational_drag[i][l] = k.translational_drag[i];
    }
    coeff_.rotor_inertia[l] = k.rotor_inertia;
    coeff_.mass[l] = k.mass;
    const RotorEffectiveness<double>& e = p->mixer().effectiveness();
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) coeff_.rotor_b[i][j][l] = e.b[i][j];
      coeff_.rotor_spin[i][l] = e.spin[i];
    }
  }
}

void BatchPlant::step(const std::array<const model::PlantInput*, kBatchLanes>& in, double h,
                      const std::array<model::State*, kBatchLanes>& x) const noexcept {
  int first = -1;
  for (int l = 0; l < kBatchLanes && first < 0; ++l)
    if (x[l]) first = l;
  if (first < 0) return;
  // Lane-major to SIMD-major; the groups resolve each lane's input with its plant's rotors
  // and hold it over the step, as rk4_step does.
  BatchStep s;
  for (int l = 0; l < kBatchLanes; ++l) {
    const int src = x[l] ? l : first;
    const model::PlantInput& p = *in[src];
    for (int i = 0; i < kStateSize; ++i) s.x[i][l] = (*x[src])[i];
    for (int i = 0; i < 4; ++i) s.w[i][l] = p.rotor_speed_squared[i];
    s.thrust_fault[l] = p.thrust_fault;
    for (int i = 0; i < 6; ++i) s.d[i][l] = p.acceleration_disturbance[i];
  }
#if defined(ROTORFORGE_HAVE_AVX2_GROUP)
  if (avx2_) {
    detail::step_batch_avx2(model_, coeff_, s, h);
  } else
#endif
  {
    for (int g = 0; g < kBatchLanes; g += kWidth) {
      bool flying = false;
      for (int l = g; l < g + kWidth; ++l) flying = flying || x[l] != nullptr;
      if (flying) detail::step_group<V>(model_, coeff_, s, h, g);
    }
  }
  for (int l = 0; l < kBatchLanes; ++l)
    if (x[l])
      for (int i = 0; i < kStateSize; ++i) (*x[l])[i] = s.x[i][l];
}

}  // namespace rotorforge::sim
