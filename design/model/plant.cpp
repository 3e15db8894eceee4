#include "design/model/plant.hpp"

#include <cmath>
#include <limits>

namespace rotorforge::model {

const char* to_string(PlantModel m) noexcept {
  switch (m) {
    case PlantModel::kDesign: return "design";
    case PlantModel::kRigidBody: return "rigid_body";
    case PlantModel::kVerticalTakeoff: return "vertical_takeoff";
  }
  return "?";
}

Plant::Plant(const VehicleParams<double>& params, PlantModel model) noexcept
    : params_(params),
      coeff_(PlantCoefficients<double>::from(params)),
      mixer_(params, std::numeric_limits<double>::infinity()),
      model_(model) {}

ResolvedInput Plant::resolve(const PlantInput& in) const noexcept {
  ResolvedInput r;
  mixer_.to_inputs(in.rotor_speed_squared, r.u);
  r.u[3] += in.thrust_fault;
  r.varpi = mixer_.gyro_speed(in.rotor_speed_squared);
  for (int i = 0; i < 6; ++i) r.acceleration_disturbance[i] = in.acceleration_disturbance[i];
  return r;
}

void Plant::derivative(const State& x, const ResolvedInput& in, State& dx) const noexcept {
  plant_derivative(model_, coeff_, x, in, dx);
}

}  // namespace rotorforge::model
