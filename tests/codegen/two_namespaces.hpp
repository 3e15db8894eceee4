// Two generated controllers in one program: each translation unit below includes one of
// the headers, two_namespaces_main.cpp includes both.
#pragma once

#include <array>

namespace rotorforge {
namespace testing {

// U1..U4 of the first update() from a fixed state and reference, and the address of the
// header's kSamplePeriod as taken in the (non-template) function of one translation unit.
struct FirstCommand {
  std::array<double, 4> u;
  const double* sample_period_address;
};

template <class Ctrl, class Ref>
std::array<double, 4> first_command() {
  static const double state[12] = {0.05, 0.0, -0.03, 0.0, 0.1, 0.0, 0.2, 0.0, -0.1, 0.0, 0.3, 0.0};
  Ctrl ctrl;
  Ref r{};
  r.position[0] = 1.0;
  const auto c = ctrl.update(state, r);
  return {{c.u[0], c.u[1], c.u[2], c.u[3]}};
}

FirstCommand paper_first_command();  // two_namespaces_paper.cpp: paper_double.hpp alone
FirstCommand alt_first_command();    // two_namespaces_alt.cpp: alt_ctrl.hpp alone

}  // namespace testing
}  // namespace rotorforge
