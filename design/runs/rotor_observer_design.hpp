// The all-rotor fault observer of a vehicle (design/lmi/rotor_fault_model.hpp), designed with
// the LMI machinery of Theorem 4.1 (the fast law's condition, the default objective and pole
// region), sampled exactly at the controller's period and accepted only with a passing
// certificate of the continuous and the discrete conditions. Its learning rate is one Gamma
// per fault channel, each chosen by simulated estimation cost under the measurement noise
// of the controller's sensors (design/observer/observer_selection.hpp, select_channel_gammas).
#pragma once

#include <array>
#include <vector>

#include "design/observer/observer_selection.hpp"
#include "design/runs/rotor_fault_controller.hpp"
#include "design/sim/sensor_noise.hpp"
#include "design/spec/spec.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::runs {

// Where the per-channel search starts (every channel) and the fast law's integral weight:
// the take-off observer's sigma; Gamma = 1000 settles the rotor-loss faults of the built-in
// spec within 10 ms noise-free (docs/observer.md), the sensors' noise decides how far down to go.
constexpr double kRotorObserverGamma = 1000.0;
constexpr double kRotorObserverSigma = 5.0;
// What each channel's Gamma must do without noise (observer.requirements' figures): every step
// of Fig. 9's schedule settles within the rotor-loss flights' 1.5 s, and 1.5 sin t is tracked
// to 1 % of its amplitude RMS over t >= 10 s. The second is what the flights ask: a lost rotor's
// faults follow its speed around the helix (1 rad/s), and the flights' settling band is 5 % of
// the largest fault, so a lag of a few per cent leaves it (docs/observer.md: Gamma 100, sine
// error 0.020, leaves the band for 5.5 s; Gamma 178, 0.011, settles in 26 ms).
constexpr double kRotorObserverSettlingTime = 1.5;  // [s]
constexpr double kRotorObserverSineError = 0.015;   // RMS on 1.5 sin(t), t >= 10 s
// The per-channel grid: Gamma = 10^(k/4), k = 4..12 (10 to 1000, the former fixed Gamma). It
// stops there: with compensation a faster estimate fights the attitude law (Gamma 3000
// destabilised the helix, docs/observer.md), which the open-loop estimation cost cannot see.
std::vector<double> rotor_observer_gammas();

struct RotorObserverDesign {
  RotorObserverGains gains;
  std::array<double, 4> gamma{};  // the chosen learning rate per fault channel, Gamma = diag
  double decay_rate = 0.0;        // certified [1/s]
  double spectral_radius = 0.0;   // of the sampled error map
  double solve_seconds = 0.0;
  observer::ObserverSelection selection;  // how the Gammas were chosen
};

// The selection's problem: the model of rotor_fault_problem at the sample period, Gamma =
// kRotorObserverGamma I4, the noise of the controller's measurements as the observer's
// measurement noise (the outputs [phi, dphi, theta, dtheta, psi, dpsi, z, dz] carry
// noise.angle, .rate, .position, .velocity; white, one sample per control step: the
// band-limited generator held for one sample period), and the requirements above.
observer::ObserverProblem rotor_observer_problem(const VehicleParams<double>& vehicle, double sample_period,
                                                 const sim::SensorNoiseSpec& noise);

// The measurement noise the spec gives the controller's sensors (verification.sensor_noise).
sim::SensorNoiseSpec rotor_measurement_noise(const spec::Spec& s);

// Designed once per vehicle, sample period and noise in a process (the result is a pure
// function of them; later calls return the stored design). Throws NoSolution when the LMIs
// are infeasible or no certified Gamma is found.
const RotorObserverDesign& rotor_observer_for(const VehicleParams<double>& vehicle, double sample_period,
                                              const sim::SensorNoiseSpec& noise);
// The same for the spec's vehicle, its sensors' noise and the sample period given.
const RotorObserverDesign& rotor_observer_for(const spec::Spec& s, double sample_period);

}  // namespace rotorforge::runs
