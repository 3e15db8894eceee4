#include "design/spec/vehicle_plausibility.hpp"

#include <cmath>
#include <cstdio>

namespace rotorforge::spec {

namespace {

std::string plausibility_text(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char buf[400];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

}  // namespace

std::optional<VehicleProblem> vehicle_implausibility(const VehicleParams<double>& v, double max_rotor_speed) {
  const double weight = v.mass * v.gravity;
  if (max_rotor_speed > 0) {
    double lift = 0;  // [N] at the speed limit
    for (int i = 0; i < 4; ++i) lift += v.rotor_thrust_coefficient[i] * max_rotor_speed * max_rotor_speed;
    const double tw = lift / weight;
    if (tw < 1.0) {
      std::string hint = " (check vehicle.mass, vehicle.thrust_coefficient and vehicle.max_rotor_speed)";
      if (tw * 1000 >= 1.0 && tw * 1000 < 20.0) hint = " (is vehicle.mass in grams? it is read in kg)";
      return VehicleProblem{"vehicle.mass",
                            plausibility_text("%.4g kg is a weight of %.4g N, but the rotors at vehicle.max_rotor_speed = "
                                              "%.5g rad/s lift %.4g N: thrust-to-weight ",
                                              v.mass, weight, max_rotor_speed, lift) +
                                plausibility_text("%.3g, the vehicle cannot take off", tw) + hint};
    }
    if (tw > 20.0) {
      const double rad = max_rotor_speed * 2.0 * M_PI / 60.0;
      return VehicleProblem{"vehicle.max_rotor_speed",
                            plausibility_text("%.5g rad/s gives a thrust-to-weight of %.3g (no multirotor exceeds about "
                                              "20); if it is in rpm, write %.5g rad/s",
                                              max_rotor_speed, tw, rad)};
    }
  }
  double l2 = 0;  // mean squared rotor distance from the centre of mass
  for (int i = 0; i < 4; ++i)
    l2 += 0.25 * (v.rotor_position[i][0] * v.rotor_position[i][0] + v.rotor_position[i][1] * v.rotor_position[i][1]);
  const double ml2 = v.mass * l2;
  const double ratio = v.inertia[2] / ml2;
  if (ratio < 0.01)
    return VehicleProblem{"vehicle.arm_length",
                          plausibility_text("rotors %.4g m from the centre with vehicle.mass %.4g kg and Jz %.4g kg m^2: Jz / (m l^2) = %.3g, "
                                            "but the motors alone at the rotors' distance would give more than 0.01 "
                                            "(is vehicle.arm_length in mm, or vehicle.inertia in g cm^2?)",
                                            std::sqrt(l2), v.mass, v.inertia[2], ratio)};
  return std::nullopt;
}

}  // namespace rotorforge::spec
