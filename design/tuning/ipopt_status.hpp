// Ipopt's return status by name, as gains.json reports it.
#pragma once

#include <string>

namespace rotorforge::tuning {

// The name of an Ipopt ApplicationReturnStatus value ("Solve_Succeeded",
// "Maximum_Iterations_Exceeded", ...); "Unknown_Status_<n>" for a value Ipopt 3.11 lacks.
std::string ipopt_status_name(int status);

}  // namespace rotorforge::tuning
