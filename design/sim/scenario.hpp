// A scenario: what the vehicle is asked to fly and what the world does to it. The
// controller always believes the nominal vehicle; the plant is the nominal vehicle scaled
// by the perturbations here (Section V.A scenarios I-III).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "design/model/plant.hpp"
#include "design/sim/fault.hpp"
#include "design/sim/noise.hpp"
#include "design/sim/reference.hpp"
#include "design/sim/sensor_noise.hpp"
#include "design/sim/wind.hpp"

namespace rotorforge::sim {

// A rotor that loses part of its effectiveness (thrust and drag-torque coefficients) at a
// given time, for good: a damaged propeller or a weak motor.
struct RotorLoss {
  int rotor = 0;          // 1..4 (the vehicle's rotor numbering); 0: none
  double fraction = 0.0;  // share of kappa_i and tau_i lost, in (0, 1)
  double time = 0.0;      // [s]
  bool active() const noexcept { return rotor >= 1 && rotor <= 4 && fraction > 0.0; }
};

struct Scenario {
  std::string name;
  std::string description;
  double duration = 20.0;                  // [s]
  model::State initial_state{};            // eq. (8) order
  ReferenceSpec reference;
  std::array<double, 3> inertia_scale = {1, 1, 1};  // plant J / nominal J
  double mass_scale = 1.0;
  double drag_scale = 1.0;                 // rotational and translational drag
  // Per rotor: the plant rotor's thrust and drag-torque coefficients over the nominal ones
  // (a worn or mismatched propeller; the controller keeps the nominal rotors).
  std::array<double, 4> rotor_effectiveness = {1, 1, 1, 1};
  WindSpec wind;                           // mean wind and gusts through the drag
  SensorNoiseSpec sensor_noise;            // noise on what the controller measures
  NoiseSpec noise;
  FaultSpec fault;                         // on the thrust channel
  bool control_filter = false;             // the paper's 8/(s+8) on U1..U3 (Fig. 5(b))
  bool fault_compensation = false;         // subtract the observer's estimate(s)
  // With a rotor loss the controller flies with the all-rotor fault observer
  // (design/runs/rotor_fault_controller.hpp), compensating when fault_compensation is set.
  RotorLoss rotor_loss;
  // The observer reads its measurements with the spec's observer.measurement_noise (the
  // "-noisy" variants; design/runs/observed_controller.hpp).
  bool observer_noise = false;
  // A scenario that needs a particular plant model (the linear take-off of Section V.B)
  // names it here; otherwise the spec's or the command line's plant is flown.
  std::optional<model::PlantModel> plant;

  // The plant's own parameters (before a rotor loss).
  VehicleParams<double> plant_params(const VehicleParams<double>& nominal) const noexcept;
  // After the rotor loss (the same as plant_params without one).
  VehicleParams<double> plant_params_after_loss(const VehicleParams<double>& nominal) const noexcept;
};

// The built-in scenarios, by name: paper-I, paper-I-offset, paper-II, paper-II-filtered,
// paper-III; takeoff-step-fault, takeoff-sine-fault (the linear take-off model (58)-(60));
// climb-step-fault, climb-sine-fault (the same faults on the full plant); and the "-ftc"
// variants of the four fault scenarios, which subtract the observer's estimate in U4; the
// "-noisy" variants of the four plain fault scenarios and of the two take-off "-ftc" ones,
// whose observer reads its measurements with the spec's observer.measurement_noise;
// helix-rotor1-loss-20 and -40 and their -ftc variants (rotor 1 loses 20 % / 40 % at 5 s);
// then the missions takeoff-hover-land, waypoint-square and figure8 (builtin_missions.hpp).
const std::vector<Scenario>& builtin_scenarios();
// nullptr when no scenario has that name.
const Scenario* find_scenario(const std::vector<Scenario>& list, const std::string& name) noexcept;

}  // namespace rotorforge::sim
