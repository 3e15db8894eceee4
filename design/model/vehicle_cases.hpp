// Table 1 of the paper, cases 1-3, with ERRATA item 17 (cases 2-3 are exactly 0.75 J and
// 1.45 J_z of case 1; the table rounds them).
#pragma once

#include "runtime/vehicle.hpp"

namespace rotorforge::model {

// case_number in {1, 2, 3}; anything else returns case 1.
VehicleParams<double> table1_case(int case_number) noexcept;

}  // namespace rotorforge::model
