// Position loop: backstepping with sliding manifolds, eq. (20)-(40), ERRATA items 9 and 14.
// For x (the y and z channels are the same with z9, v3, v4, rho3, rho4 and z11, v5, v6,
// rho5, rho6):
//   z7   = x_r - x                                   (20)
//   v1   = dx_r + rho1 z7                            (21)-(22)
//   s_p1 = v1 - x8                                   sliding manifold
//   dv1  = ddx_r + rho1 (dx_r - x8)                  time derivative of v1, analytically
//   v2   = dv1 + z7 + a9 x8 + rho2 s_p1              (25)-(26)
// and for z the gravity term of (9) enters: v6 = dv5 + z11 + g + a11 x12 + rho6 s_p3 (39),
// ERRATA item 9. When (C_phi S_theta C_psi + S_phi S_psi) U4 = v2 etc. (41) hold, the
// Lyapunov function V6 of (38) has dV6/dt = -sum rho_odd z^2 - sum rho_even s_p^2 (40).
#ifndef ROTORFORGE_RUNTIME_POSITION_BACKSTEPPING_HPP
#define ROTORFORGE_RUNTIME_POSITION_BACKSTEPPING_HPP

#include "runtime/types.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge {

template <class T>
struct PositionLoop {
  T error[3];            // z7, z9, z11 [m]
  T surface[3];          // s_p1, s_p2, s_p3 [m/s]
  T virtual_control[3];  // v2, v4, v6 [m/s^2]
};

template <class T>
class PositionBackstepping {
 public:
  PositionBackstepping() noexcept = default;
  PositionBackstepping(const ModelCoefficients<T>& model, const T (&rho)[6]) noexcept {
    configure(model, rho);
  }

  void configure(const ModelCoefficients<T>& model, const T (&rho)[6]) noexcept {
    for (int i = 0; i < 6; ++i) rho_[i] = rho[i];
    // Per channel: drag a9, a10, a11 and the constant term (g for z only).
    drag_[0] = model.a[9];
    drag_[1] = model.a[10];
    drag_[2] = model.a[11];
    bias_[0] = T(0);
    bias_[1] = T(0);
    bias_[2] = model.gravity;
  }

  PositionLoop<T> compute(const T (&x)[12], const Reference<T>& r) const noexcept {
    PositionLoop<T> out{};
    for (int j = 0; j < 3; ++j) {
      const T pos = x[kX + 2 * j], vel = x[kDX + 2 * j];
      const T rho_a = rho_[2 * j], rho_b = rho_[2 * j + 1];
      const T z = r.position[j] - pos;
      const T v_odd = r.velocity[j] + rho_a * z;
      const T sp = v_odd - vel;
      const T dv_odd = r.acceleration[j] + rho_a * (r.velocity[j] - vel);
      out.error[j] = z;
      out.surface[j] = sp;
      out.virtual_control[j] = dv_odd + z + bias_[j] + drag_[j] * vel + rho_b * sp;
    }
    return out;
  }

 private:
  T rho_[6] = {};
  T drag_[3] = {};
  T bias_[3] = {};
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_POSITION_BACKSTEPPING_HPP
