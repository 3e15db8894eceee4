// The paper_double header alone in this translation unit.
#include "paper_double.hpp"
#include "tests/codegen/two_namespaces.hpp"

namespace rotorforge {
namespace testing {

FirstCommand paper_first_command() {
  paper_double::Controller ctrl;
  paper_double::Reference r{};
  r.position[0] = 1.0;
  const paper_double::Command c = ctrl.update(kTestState, r);
  return FirstCommand{{c.u[0], c.u[1], c.u[2], c.u[3]}, &paper_double::Controller::kSamplePeriod};
}

}  // namespace testing
}  // namespace rotorforge
