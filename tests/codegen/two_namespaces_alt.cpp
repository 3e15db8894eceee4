// The alt_ctrl header alone in this translation unit.
#include "alt_ctrl.hpp"
#include "tests/codegen/two_namespaces.hpp"

namespace rotorforge {
namespace testing {

FirstCommand alt_first_command() {
  alt_ctrl::Controller ctrl;
  alt_ctrl::Reference r{};
  r.position[0] = 1.0;
  const alt_ctrl::Command c = ctrl.update(kTestState, r);
  return FirstCommand{{c.u[0], c.u[1], c.u[2], c.u[3]}, &alt_ctrl::Controller::kSamplePeriod};
}

}  // namespace testing
}  // namespace rotorforge
