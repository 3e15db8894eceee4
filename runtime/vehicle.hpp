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
};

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

// Table 1, case 1, with the values the paper leaves out at ERRATA.md's defaults.
template <class T>
constexpr VehicleParams<T> paper_vehicle() noexcept {
  return VehicleParams<T>{T(2.0),     T(0.2),
                          T(2.98e-6), T(1.14e-7),
                          {T(1.25), T(1.25), T(2.5)},
                          T(3.357e-5),
                          {T(0.012), T(0.012), T(0.012)},
                          {T(0.01), T(0.01), T(0.01)},
                          T(9.81)};
}

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_VEHICLE_HPP
