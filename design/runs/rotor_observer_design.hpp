// The all-rotor fault observer of a vehicle (design/lmi/rotor_fault_model.hpp), designed with
// the LMI machinery of Theorem 4.1 (the fast law's condition, the default objective and pole
// region), sampled exactly at the controller's period and accepted only with a passing
// certificate of the continuous and the discrete conditions.
#pragma once

#include "design/runs/rotor_fault_controller.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::runs {

// Learning rate and integral weight of the fast law for the all-rotor observer: the take-off
// observer's defaults settle a step in 0.8 s (docs/observer.md); the same here settles the
// rotor-loss faults within 1.5 s.
constexpr double kRotorObserverGamma = 1000.0;
constexpr double kRotorObserverSigma = 5.0;

struct RotorObserverDesign {
  RotorObserverGains gains;
  double decay_rate = 0.0;     // certified [1/s]
  double spectral_radius = 0.0;  // of the sampled error map
  double solve_seconds = 0.0;
};

// Designed once per vehicle and sample period in a process (the result is a pure function of
// them; later calls return the stored design). Throws NoSolution when the LMIs are infeasible
// or the certificate fails.
const RotorObserverDesign& rotor_observer_for(const VehicleParams<double>& vehicle, double sample_period);

}  // namespace rotorforge::runs
