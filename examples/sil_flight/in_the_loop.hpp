// Flying a generated controller in rotorforge's simulator (design/sim/simulator.hpp), which
// calls `Command<double> update(const double (&x)[12], const Reference<double>& r)`. A
// generated header has its own types in its own namespace (NS::Reference, NS::Command,
// NS::Scalar), distinct from the simulator's even where the members are the same, so the
// adapter converts the state and reference in and the command out.
#pragma once

#include "runtime/types.hpp"

namespace in_the_loop {

template <class GeneratedCommand>
rotorforge::Command<double> to_simulator(const GeneratedCommand& c) {
  rotorforge::Command<double> out{};
  for (int i = 0; i < 4; ++i) {
    out.u[i] = static_cast<double>(c.u[i]);
    out.rotor_speed_squared[i] = static_cast<double>(c.rotor_speed_squared[i]);
  }
  out.status = c.status;
  return out;
}

// A generated controller of namespace NS (Ctrl = NS::Controller, Ref = NS::Reference,
// S = NS::Scalar) as the simulator's controller.
template <class Ctrl, class Ref, class S>
struct Flown {
  Ctrl ctrl;
  rotorforge::Command<double> update(const double (&x)[12], const rotorforge::Reference<double>& r) {
    S xs[12];
    for (int i = 0; i < 12; ++i) xs[i] = static_cast<S>(x[i]);
    return to_simulator(ctrl.update(xs, rotorforge::reference_cast<Ref>(r)));
  }
};

}  // namespace in_the_loop
