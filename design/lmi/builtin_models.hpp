// The observer problems built into the tool: the vertical take-off model of Section V-B,
// eq. (58)-(60), with d_z/m of the spec's vehicle (takeoff_drag_over_mass); 0.005 1/s for the
// paper's vehicle (ERRATA "values the paper leaves out").
//   takeoff          A = [[0, 1], [0, -d_z/m]]   (ERRATA item 12: drag acts on dz/dt, (58))
//   takeoff-printed  A = [[0, 1], [-d_z/m, 0]]   (as printed in (59); the gains (61) were
//                                                computed for it)
// Both: B = [0; 1], E = [0; 1] (ERRATA item 13, r = 1), C = I2 (60).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>

#include "design/lmi/observer_problem.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::observer {

constexpr double kTakeoffDragOverMass = 0.005;  // d_z / m [1/s] of the paper's vehicle

// d_z / m [1/s] of a vehicle: the coefficient of (58).
inline double takeoff_drag_over_mass(const VehicleParams<double>& v) {
  return v.translational_drag[2] / v.mass;
}

// Defaults for the built-in models and for the spec's observer block (docs/observer.md
// explains the choice).
constexpr double kDefaultGamma = 10.0;               // learning rate, with ||E^T P E|| = 1
constexpr double kDefaultSigma = 5.0;                // fast law integral weight [1/s]
constexpr double kDefaultDecayRate = 1.0;            // least decay rate [1/s]
constexpr double kDefaultDiskCenter = -5.0;          // [rad/s]
constexpr double kDefaultDiskRadius = 5.0;           // [rad/s]: poles within 10 rad/s of 0
constexpr double kDefaultSectorHalfAngleDeg = 45.0;  // damping ratio >= 0.707
// Measurement noise of the take-off model's outputs y = [z, dz] (60): 1 mm and 1 mm/s standard
// deviation, motion-capture grade (an indoor take-off test), held for 10 ms like scenario
// III's band-limited noise. Onboard sensors are noisier (docs/observer.md measures the
// observer selection at 1 cm and 2 cm/s too). Custom models default to no noise.
constexpr double kDefaultAltitudeNoise = 0.001;      // [m]
constexpr double kDefaultClimbRateNoise = 0.001;     // [m/s]
constexpr double kDefaultNoiseSampleTime = 0.01;     // [s]

Objective default_objective();
ObserverProblem takeoff_problem(double drag_over_mass = kTakeoffDragOverMass);
ObserverProblem takeoff_printed_problem(double drag_over_mass = kTakeoffDragOverMass);
// "takeoff" or "takeoff-printed"; nullopt for any other name.
std::optional<ObserverProblem> builtin_problem(const std::string& model,
                                               double drag_over_mass = kTakeoffDragOverMass);

// The paper's gains (61), computed for the printed A: L and F = [0 1] (with P = I they satisfy
// (51) exactly: P A + A^T P - L - L^T = -I).
Eigen::MatrixXd paper_gain_L();
Eigen::MatrixXd paper_gain_F();

}  // namespace rotorforge::observer
