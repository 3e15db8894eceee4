// Compiled for every generated header of the compile matrix (tests/codegen/CMakeLists.txt):
// the header alone, with only its own folder on the include path, uses the whole API.
#include GENERATED_HEADER

#include <cstdint>

namespace {

// Every member of the contract, so that the compiler sees all of it.
std::uint32_t exercise() {
  using namespace GENERATED_NAMESPACE;
  Controller ctrl;
  ctrl.reset();
  const Scalar x[12] = {};
  Reference r{};
  r.position[2] = Scalar(1);
  r.yaw = Scalar(0.5);
  const Command c = ctrl.update(x, r);
  ctrl.set_thrust_fault_estimate(c.u[3] * Scalar(0.01));
  const Scalar dt = Controller::kSamplePeriod;
  const Scalar* dt_address = &Controller::kSamplePeriod;  // odr-use links in C++14 too
  std::uint32_t bits = c.status & (kStatusRotorSaturated | kStatusAttitudeClamped | kStatusNonFiniteInput);
#if GENERATED_HAS_OBSERVER
  FaultObserver obs;
  const Scalar y[FaultObserver::kOutputs] = {};
  const Scalar u[FaultObserver::kInputs] = {};
  obs.update(y, u);
  obs.reset();
  bits |= obs.fault_estimate()[0] > dt ? 1u : 0u;
#endif
#if GENERATED_HAS_ROTOR_OBSERVER
  FaultTolerantController ftc;
  ftc.set_compensation(false);
  ftc.set_compensation(true);
  const Command f = ftc.update(x, r);
  bits |= ftc.input_fault_estimates()[3] > dt ? 2u : 0u;
  bits |= ftc.compensation() ? 4u : 0u;
  bits |= ftc.motor_outputs(f).command[0] > dt ? 8u : 0u;
  bits |= FaultTolerantController::kSamplePeriod > dt ? 16u : 0u;
  ftc.reset();
#endif
  return bits + (c.rotor_speed_squared[0] > *dt_address + dt ? 1u : 0u);
}

}  // namespace

std::uint32_t (*volatile compile_check_entry)() = exercise;
