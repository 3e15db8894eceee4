// The alt_ctrl header alone in this translation unit.
#include "alt_ctrl.hpp"
#include "tests/codegen/two_namespaces.hpp"

rotorforge::testing::FirstCommand rotorforge::testing::alt_first_command() {
  return FirstCommand{first_command<alt_ctrl::Controller, alt_ctrl::Reference>(),
                      &alt_ctrl::Controller::kSamplePeriod};
}
