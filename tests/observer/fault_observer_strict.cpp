// Compile-only check: the runtime observer builds for float and double under the flags the
// generated header must survive (-Wall -Wextra -Wpedantic -Wdouble-promotion -Werror
// -fno-exceptions -fno-rtti, C++14). Explicit instantiation compiles every member.
#include "runtime/fault_observer.hpp"

template class rotorforge::FaultObserver<float, 2, 1, 2, 1>;
template class rotorforge::FaultObserver<double, 2, 1, 2, 1>;
template class rotorforge::FaultObserver<float, 12, 4, 6, 3>;
template class rotorforge::FaultObserver<double, 12, 4, 6, 3>;
