// Built with -mavx2 (design/sim/CMakeLists.txt), and called only on CPUs that have it
// (BatchPlant checks): native_simd<double> is then 4 lanes, the whole batch in one group.
// Everything this file instantiates is templated on that AVX2 simd type, so none of its code
// can stand in for a baseline function of the same name elsewhere in the program.
#include "design/sim/batch_group.hpp"

namespace rotorforge::sim::detail {

using Avx2 = std::experimental::native_simd<double>;
static_assert(Avx2::size() == kBatchLanes, "built without -mavx2");

void step_batch_avx2(model::PlantModel m, const BatchCoefficients& c, BatchStep& s, double h) noexcept {
  step_group<Avx2>(m, c, s, h, 0);
}

}  // namespace rotorforge::sim::detail
