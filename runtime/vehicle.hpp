// Vehicle parameters (Table 1 of the paper) and the normalised coefficients a1..a11 of
// eq. (9). The coefficients are computed once, when the parameters are set, never per step.
#ifndef ROTORFORGE_RUNTIME_VEHICLE_HPP
#define ROTORFORGE_RUNTIME_VEHICLE_HPP

namespace rotorforge {

template <class T>
struct VehicleParams {
  T mass;                      // m [kg]
  T arm_length;                // l [m]
  T thrust_coefficient;        // kappa [N s^2/rad^2]
  T drag_torque_coefficient;   // tau [N m s^2/rad^2]
  T inertia[3];                // Jx, Jy, Jz [kg m^2]
  T rotor_inertia;             // J_r [kg m^2]
  T rotational_drag[3];        // d_phi, d_theta, d_psi [N m s/rad]
  T translational_drag[3];     // d_x, d_y, d_z [N s/m]
  T gravity;                   // g [m/s^2]
  // Rotor layout (rotor_geometry.hpp): position (x_i, y_i) in the body frame [m], spin s_i
  // (+1 counter-clockwise seen from above, -1 clockwise), and each rotor's own kappa_i and
  // tau_i. with_frame() fills them from arm_length, thrust_coefficient and
  // drag_torque_coefficient for the plus and X frames.
  T rotor_position[4][2];
  T rotor_spin[4];
  T rotor_thrust_coefficient[4];       // kappa_i [N s^2/rad^2]
  T rotor_drag_torque_coefficient[4];  // tau_i [N m s^2/rad^2]
  // Motors (motor_outputs.hpp): the first-order lag of a rotor's speed behind its command
  // [s] (0: none; the simulated plant's, the controller does not use it), and the thrust
  // curve factor a of thrust = max_thrust ((1 - a) c + a c^2) for the normalised command
  // c in [0, 1] (PX4's THR_MDL_FAC; 0: thrust linear in the command).
  T motor_time_constant;
  T thrust_curve;
};

// The two standard layouts. kPlus is the paper's (10): rotor 1 at +x, 2 at -y, 3 at -x, 4 at
// +y. kX turns it by 45 degrees clockwise seen from above: rotor 1 front-right, 2
// rear-right, 3 rear-left, 4 front-left. In both, rotors 1 and 3 spin counter-clockwise.
enum class Frame { kPlus, kX };

template <class T>
constexpr VehicleParams<T> with_frame(VehicleParams<T> p, Frame frame) noexcept {
  const T l = p.arm_length;
  const T d = l * T(0.70710678118654752);  // l / sqrt(2)
  const T plus[4][2] = {{l, T(0)}, {T(0), -l}, {-l, T(0)}, {T(0), l}};
  const T x[4][2] = {{d, -d}, {-d, -d}, {-d, d}, {d, d}};
  for (int i = 0; i < 4; ++i) {
    p.rotor_position[i][0] = frame == Frame::kPlus ? plus[i][0] : x[i][0];
    p.rotor_position[i][1] = frame == Frame::kPlus ? plus[i][1] : x[i][1];
    p.rotor_spin[i] = i % 2 == 0 ? T(1) : T(-1);
    p.rotor_thrust_coefficient[i] = p.thrust_coefficient;
    p.rotor_drag_torque_coefficient[i] = p.drag_torque_coefficient;
  }
  return p;
}

// The a_i of eq. (9), a[1]..a[11] (a[0] unused, so the indices read as in the paper).
template <class T>
struct ModelCoefficients {
  T a[12];
  T gravity;

  static ModelCoefficients from(const VehicleParams<T>& p) noexcept {
    ModelCoefficients c{};
    const T jx = p.inertia[0], jy = p.inertia[1], jz = p.inertia[2];
    c.a[0] = T(0);
    c.a[1] = (jy - jz) / jx;
    c.a[2] = p.rotor_inertia / jx;
    c.a[3] = p.rotational_drag[0] / jx;
    c.a[4] = (jz - jx) / jy;
    c.a[5] = p.rotor_inertia / jy;
    c.a[6] = p.rotational_drag[1] / jy;
    c.a[7] = (jx - jy) / jz;
    c.a[8] = p.rotational_drag[2] / jz;
    c.a[9] = p.translational_drag[0] / p.mass;
    c.a[10] = p.translational_drag[1] / p.mass;
    c.a[11] = p.translational_drag[2] / p.mass;
    c.gravity = p.gravity;
    return c;
  }
};

// Table 1, case 1, with the values the paper leaves out at ERRATA.md's defaults, plus frame.
template <class T>
constexpr VehicleParams<T> paper_vehicle() noexcept {
  return with_frame(VehicleParams<T>{T(2.0),     T(0.2),
                                     T(2.98e-6), T(1.14e-7),
                                     {T(1.25), T(1.25), T(2.5)},
                                     T(3.357e-5),
                                     {T(0.012), T(0.012), T(0.012)},
                                     {T(0.01), T(0.01), T(0.01)},
                                     T(9.81),
                                     {},
                                     {},
                                     {},
                                     {},
                                     T(0),
                                     T(0)},
                    Frame::kPlus);
}

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_VEHICLE_HPP
