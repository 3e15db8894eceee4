// The paper_double header alone in this translation unit.
#include "paper_double.hpp"
#include "tests/codegen/two_namespaces.hpp"

rotorforge::testing::FirstCommand rotorforge::testing::paper_first_command() {
  return FirstCommand{first_command<paper_double::Controller, paper_double::Reference>(),
                      &paper_double::Controller::kSamplePeriod};
}
