// The simulated quadrotor: the design model of eq. (9) (ERRATA items 1-5) or the exact
// rigid-body model that keeps (2b) and (4), selectable. The plant is driven by squared
// rotor speeds, as a real vehicle is: it turns them into thrust and torques with its OWN
// parameters and divides by its own mass and inertia, so a perturbed plant sees
// (J_nominal / J_plant) * U of a controller designed on the nominal vehicle.
#pragma once

#include <array>

#include "runtime/mixer.hpp"
#include "runtime/types.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::model {

using State = std::array<double, kStateSize>;

// kDesign: eq. (9) corrected; kRigidBody: (2b) and (4) exactly; kVerticalTakeoff: the
// take-off model (58) of Section V.B, z'' = U4 - g - (d_z/m) z' with every other state frozen
// (roll and pitch held at zero, C_x1 = C_x3 = 1, ERRATA item 12's corrected A).
enum class PlantModel { kDesign, kRigidBody, kVerticalTakeoff };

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
struct ResolvedInput {
  double u[4];
  double varpi;
  double acceleration_disturbance[6];
};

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
  PlantModel model() const noexcept { return model_; }

 private:
  void design_derivative(const State& x, const double (&u)[4], double varpi, State& dx) const noexcept;
  void rigid_body_derivative(const State& x, const double (&u)[4], double varpi, State& dx) const noexcept;

  VehicleParams<double> params_;
  ModelCoefficients<double> coeff_;
  Mixer<double> mixer_;
  PlantModel model_;
};

}  // namespace rotorforge::model
