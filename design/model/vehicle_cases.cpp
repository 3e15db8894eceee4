#include "design/model/vehicle_cases.hpp"

namespace rotorforge::model {

VehicleParams<double> table1_case(int case_number) noexcept {
  VehicleParams<double> p = paper_vehicle<double>();
  if (case_number == 2) {  // Scenario II: 25 % subtracted on all three axes.
    for (double& j : p.inertia) j *= 0.75;
  } else if (case_number == 3) {  // Scenario III: 45 % added on the yaw axis.
    p.inertia[2] *= 1.45;
  }
  return p;
}

}  // namespace rotorforge::model
