// Two generated controllers in one program: each translation unit below includes one of
// the headers, two_namespaces_main.cpp includes both.
#pragma once

#include <array>

namespace rotorforge {
namespace testing {

// U1..U4 of the first update() from a fixed state and reference, and the address of the
// header's kSamplePeriod as seen from that translation unit.
struct FirstCommand {
  std::array<double, 4> u;
  const double* sample_period_address;
};

FirstCommand paper_first_command();  // two_namespaces_paper.cpp
FirstCommand alt_first_command();    // two_namespaces_alt.cpp

// The fixed test input.
constexpr double kTestState[12] = {0.05, 0.0, -0.03, 0.0, 0.1, 0.0, 0.2, 0.0, -0.1, 0.0, 0.3, 0.0};

}  // namespace testing
}  // namespace rotorforge
