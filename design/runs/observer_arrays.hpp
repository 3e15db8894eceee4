// A designed fault observer (x^ = A x^ + B u + L (y - C x^) + E f^, the law of Section IV on
// f^ with gamma_f and sigma) in the row-major arrays the runtime's FaultObserver takes, for
// an observer of N states, M inputs, P outputs and Q faults fixed at compile time.
#pragma once

#include <array>
#include <cstddef>

#include "runtime/fault_observer.hpp"

namespace rotorforge::runs {

template <std::size_t N, std::size_t M, std::size_t P, std::size_t Q, FaultLaw DefaultLaw>
struct ObserverArrays {
  std::array<double, N * N> A;
  std::array<double, P * N> C;
  std::array<double, N * P> L;
  std::array<double, N * M> B;
  std::array<double, N * Q> E;
  std::array<double, Q * P> gamma_f;
  double sigma = 1.0;
  FaultLaw law = DefaultLaw;
};

}  // namespace rotorforge::runs
