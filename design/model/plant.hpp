// The simulated quadrotor: the design model of eq. (9) (ERRATA items 1-5) or the exact
// rigid-body model that keeps (2b) and (4), selectable. The plant is driven by squared
// rotor speeds, as a real vehicle is: it turns them into thrust and torques with its OWN
// parameters and divides by its own mass and inertia, so a perturbed plant sees
// (J_nominal / J_plant) * U of a controller designed on the nominal vehicle.
#pragma once

#include <array>

#include "design/model/plant_equations.hpp"
#include "runtime/mixer.hpp"
#include "runtime/types.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::model {

using State = std::array<double, kStateSize>;

const char* to_string(PlantModel m) noexcept;

// What acts on the plant during one integration step (held constant over the step).
struct PlantInput {
  double rotor_speed_squared[4] = {0, 0, 0, 0};  // Omega_i^2 [rad^2/s^2]
  // Additive accelerations on the six second-order channels, in the state's order:
  // phi, theta, psi [rad/s^2], x, y, z [m/s^2] (scenario III noise, ERRATA defaults).
  double acceleration_disturbance[6] = {0, 0, 0, 0, 0, 0};
  double thrust_fault = 0.0;  // actuator fault added to U4 [m/s^2] (Section IV, eq. 59)
};

// A PlantInput turned into what (9) reads: U1..U4 on this plant (fault included), the
// gyroscopic rotor speed varpi and the disturbances. It is constant over an integration step,
// so RK4 resolves it once rather than at each of its four stages.
// The equations (plant_equations.hpp) take it as it is.
using ResolvedInput = PlantForcing<double>;

class Plant {
 public:
  Plant(const VehicleParams<double>& params, PlantModel model) noexcept;

  ResolvedInput resolve(const PlantInput& in) const noexcept;
  // dx/dt at state x under input in.
  void derivative(const State& x, const ResolvedInput& in, State& dx) const noexcept;
  void derivative(const State& x, const PlantInput& in, State& dx) const noexcept { derivative(x, resolve(in), dx); }

  // The inputs U1..U4 (eq. 10 corrected) that rotor speeds produce on THIS plant.
  void inputs_from_rotors(const double (&w)[4], double (&u)[4]) const noexcept { mixer_.to_inputs(w, u); }

  const VehicleParams<double>& params() const noexcept { return params_; }
  const PlantCoefficients<double>& coefficients() const noexcept { return coeff_; }
  PlantModel model() const noexcept { return model_; }
  // The forward map of this plant's rotors (resolve() applies it).
  const Mixer<double>& mixer() const noexcept { return mixer_; }

 private:
  VehicleParams<double> params_;
  PlantCoefficients<double> coeff_;
  Mixer<double> mixer_;
  PlantModel model_;
};

}  // namespace rotorforge::model
