#include "design/spec/vehicle_presets.hpp"

namespace rotorforge::spec {

namespace {

// Values with their sources (docs/vehicles.md lists them in full). Conversions: a
// coefficient per rpm^2 times (60 / 2 pi)^2 = 91.189 is per (rad/s)^2. "estimate" marks a
// value none of the sources gives; docs/vehicles.md says how it was estimated.
std::vector<VehiclePreset> make_presets() {
  return {
      {"paper", "Table 1, case 1 of Chen et al. (2016), with ERRATA.md's values for what it leaves out",
       R"(mass: 2.0                            # Table 1
arm_length: 0.2                      # Table 1
thrust_coefficient: 2.98e-6          # Table 1, kappa
drag_torque_coefficient: 1.14e-7     # Table 1, tau
inertia: [1.25, 1.25, 2.5]           # Table 1
rotor_inertia: 3.357e-5              # ERRATA.md default
rotational_drag: [0.012, 0.012, 0.012]   # Table 1
translational_drag: [0.01, 0.01, 0.01]   # ERRATA.md default
gravity: 9.81
max_rotor_speed: 1924                # ERRATA.md: thrust-to-weight 2.25
min_rotor_speed: 0
frame: plus                          # eq. (10)
motor_time_constant: 0               # the paper models no motor dynamics
thrust_curve: 0
)"},
      {"crazyflie-2.1", "Bitcraze Crazyflie 2.1 (27 g, X frame); Foerster (2015) system identification",
       R"(mass: 0.027                          # Bitcraze Crazyflie 2.1 datasheet: 27 g take-off weight
arm_length: 0.046                    # Bitcraze datasheet: 92 mm motor to motor (diagonal)
thrust_coefficient: 2.88e-8          # Foerster (2015): C_T = 3.1582e-10 N/rpm^2
drag_torque_coefficient: 7.24e-10    # Foerster (2015): C_D = 7.9379e-12 N m/rpm^2
inertia: [1.6572e-5, 1.6656e-5, 2.9262e-5]   # Foerster (2015), identified inertia tensor
rotor_inertia: 5.0e-8                # estimate: 0.3 g propeller of 46 mm as a rod
rotational_drag: [1.6e-7, 1.6e-7, 2.8e-7]    # estimate: d/J as the paper's vehicle (0.0096 1/s)
translational_drag: [6.2e-3, 6.2e-3, 4.5e-3] # Foerster (2015): K_aero times the hover rotor-speed sum
gravity: 9.81
max_rotor_speed: 2300                # Bitcraze thrust-stand data: about 60 g of thrust at full PWM
min_rotor_speed: 0
frame: x
motor_time_constant: 0.03            # estimate: no identified value in the sources
thrust_curve: 0
)"},
      {"asctec-hummingbird", "AscTec Hummingbird (0.5 kg, plus frame); GRASP testbed (Michael et al. 2010), RotorPy",
       R"(mass: 0.5                            # Michael et al. (2010); RotorPy hummingbird_params
arm_length: 0.17                     # RotorPy hummingbird_params
thrust_coefficient: 5.57e-6          # Michael et al. (2010): k_F = 6.11e-8 N/rpm^2
drag_torque_coefficient: 1.36e-7     # Michael et al. (2010): k_M = 1.5e-9 N m/rpm^2
inertia: [3.65e-3, 3.68e-3, 7.03e-3] # RotorPy hummingbird_params
rotor_inertia: 2.0e-5                # estimate: 6 g propeller of 0.2 m as a rod
rotational_drag: [3.5e-5, 3.5e-5, 6.7e-5]    # estimate: d/J as the paper's vehicle
translational_drag: [0.005, 0.005, 0.01]     # RotorPy c_D (quadratic) taken as linear at 1 m/s
gravity: 9.81
max_rotor_speed: 817                 # Michael et al. (2010): rotor speeds 1200-7800 rpm
min_rotor_speed: 125.7               # 1200 rpm
frame: plus                          # flown in plus configuration in the GRASP testbed
motor_time_constant: 0.05            # Michael et al. (2010): first-order motor gain k_m = 20 1/s
thrust_curve: 0
)"},
      {"generic-450", "A generic 450 mm X quadrotor (1 kg): PX4's SIH simulator defaults",
       R"(mass: 1.0                            # PX4 SIH_MASS default
arm_length: 0.2                      # PX4 SIH_L_ROLL default
thrust_coefficient: 5.0e-6           # PX4 SIH_T_MAX 5 N per rotor at max_rotor_speed
drag_torque_coefficient: 1.0e-7      # PX4 SIH_Q_MAX 0.1 N m per rotor at max_rotor_speed
inertia: [0.025, 0.025, 0.030]       # PX4 SIH_IXX, SIH_IYY, SIH_IZZ defaults
rotor_inertia: 6.0e-5                # estimate: 12 g, 10 inch propeller as a rod
rotational_drag: [0.025, 0.025, 0.025]   # PX4 SIH_KDW default
translational_drag: [1.0, 1.0, 1.0]      # PX4 SIH_KDV default
gravity: 9.81
max_rotor_speed: 1000                # about 9550 rpm: a 920 KV motor on 3S under load
min_rotor_speed: 0
frame: x
motor_time_constant: 0.05            # PX4 SIH_T_TAU default
thrust_curve: 0                      # PX4 THR_MDL_FAC default
)"}};
}

}  // namespace

const std::vector<VehiclePreset>& vehicle_presets() {
  static const std::vector<VehiclePreset> presets = make_presets();
  return presets;
}

const VehiclePreset* find_vehicle_preset(const std::string& name) {
  for (const VehiclePreset& p : vehicle_presets())
    if (p.name == name) return &p;
  return nullptr;
}

std::string vehicle_preset_names() {
  std::string s;
  for (const VehiclePreset& p : vehicle_presets()) s += (s.empty() ? "" : "|") + p.name;
  return s;
}

const std::vector<std::string>& required_vehicle_keys() {
  static const std::vector<std::string> keys = {
      "mass",          "arm_length",      "thrust_coefficient", "drag_torque_coefficient", "inertia",
      "rotor_inertia", "rotational_drag", "translational_drag", "max_rotor_speed",         "frame"};
  return keys;
}

}  // namespace rotorforge::spec
