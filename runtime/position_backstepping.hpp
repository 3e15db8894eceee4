// Position loop: backstepping with sliding manifolds, eq. (20)-(40), ERRATA items 9 and 14,
// with optional integral action. For x (the y and z channels are the same with z9, v3, v4,
// rho3, rho4 and z11, v5, v6, rho5, rho6):
//   z7   = x_r - x                                   (20)
//   zeta = int z7 dt                                 integral of the error (0 in the paper)
//   v1   = dx_r + rho1 z7 + lambda zeta              (21)-(22), plus the integral term
//   s_p1 = v1 - x8                                   sliding manifold
//   dv1  = ddx_r + rho1 (dx_r - x8) + lambda z7      time derivative of v1, analytically
//   v2   = dv1 + z7 + a9 x8 + rho2 s_p1              (25)-(26)
// and for z the gravity term of (9) enters: v6 = dv5 + z11 + g + a11 x12 + rho6 s_p3 (39),
// ERRATA item 9. With lambda = 0 this is the paper's loop: when (41) holds, V6 of (38) has
// dV6/dt = -sum rho_odd z^2 - sum rho_even s_p^2 (40).
//
// Integral action (lambda > 0). Per channel, dz/dt = s_p - rho1 z - lambda zeta and, with
// (41), ds_p/dt = -z - rho2 s_p. The Lyapunov function
//   V_I = z^2/2 + lambda zeta^2/2 + s_p^2/2
// then has dV_I/dt = z (s_p - rho1 z - lambda zeta) + lambda zeta z + s_p (-z - rho2 s_p)
//                  = -rho1 z^2 - rho2 s_p^2 <= 0,
// the same decrease as (40); LaSalle's principle gives z, s_p -> 0, and zeta settles where it
// cancels a constant disturbance (a mass or thrust error), which (40) alone leaves as a
// steady error. Anti-windup: zeta is integrated only when the caller says the command was
// delivered (no allocation limit, no attitude clamp), and |lambda zeta| is held within
// integral_limit [m/s], so a saturated phase cannot wind it up.
//
// Thrust scaling (thrust_scaling, with lambda_z > 0). A thrust error is not an additive
// disturbance of z alone: with the plant's mass theta times the model's (or its rotors
// 1/theta as effective), (41) delivers v / theta on every axis, so the z integral restores
// the vertical acceleration while the lateral ones stay theta times short (on the paper's
// helix, 1 m/s^2 of centripetal acceleration 9 % short is 9 mm of error at rho = 3). At a
// steady climb the z integral's share of v6, rho6 lambda_z zeta_z, settles at
// (theta - 1)(g + a11 z12), so
//   theta^ = 1 + rho6 lambda_z zeta_z / g
// estimates theta (to the drag term a11 z12 / g, 1e-4 on the helix), and v2, v4 are scaled by
// it. The delivered lateral virtual controls are then (theta^ / theta) v2, v4: once zeta_z has
// settled they are those of (41), and each lateral channel has the decrease (40) (or that of
// V_I above) with the vertical one's V_I unchanged (certainty equivalence; zeta_z is slow
// beside the loop's poles, and |theta^ - 1| <= rho6 integral_limit / g is bounded by the
// anti-windup). theta^ does not change the desired angles' direction for a pure mass error,
// only their size: both components of the tilt ratio scale by theta.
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
    const T none[3] = {T(0), T(0), T(0)};
    configure(model, rho, none, T(0));
  }

  // The paper's loop, no integral action.
  void configure(const ModelCoefficients<T>& model, const T (&rho)[6]) noexcept {
    const T none[3] = {T(0), T(0), T(0)};
    configure(model, rho, none, T(0));
  }
  // lambda [1/s^2] per channel (0: no integral action), integral_limit [m/s] on lambda zeta.
  // thrust_scaling: scale v2, v4 by the z integral's estimate of the thrust effectiveness.
  void configure(const ModelCoefficients<T>& model, const T (&rho)[6], const T (&lambda)[3],
                 T integral_limit, bool thrust_scaling = false) noexcept {
    for (int i = 0; i < 6; ++i) rho_[i] = rho[i];
    for (int j = 0; j < 3; ++j) lambda_[j] = lambda[j] > T(0) ? lambda[j] : T(0);
    // Without z integral action theta^ = 1: skip the two products (a firmware's budget).
    thrust_scaling_ = thrust_scaling && lambda_[2] > T(0) && model.gravity > T(0);
    integral_limit_ = integral_limit > T(0) ? integral_limit : T(0);
    reset();
    // Per channel: drag a9, a10, a11 and the constant term (g for z only).
    drag_[0] = model.a[9];
    drag_[1] = model.a[10];
    drag_[2] = model.a[11];
    bias_[0] = T(0);
    bias_[1] = T(0);
    bias_[2] = model.gravity;
  }

  void reset() noexcept {
    for (int j = 0; j < 3; ++j) zeta_[j] = T(0);
  }

  PositionLoop<T> compute(const T (&x)[12], const Reference<T>& r) const noexcept {
    PositionLoop<T> out;  // every entry set below (no zero fill: a memset call on the target)
    for (int j = 0; j < 3; ++j) {
      const T pos = x[kX + 2 * j], vel = x[kDX + 2 * j];
      const T rho_a = rho_[2 * j], rho_b = rho_[2 * j + 1];
      const T z = r.position[j] - pos;
      const T v_odd = r.velocity[j] + rho_a * z + lambda_[j] * zeta_[j];
      const T sp = v_odd - vel;
      const T dv_odd = r.acceleration[j] + rho_a * (r.velocity[j] - vel) + lambda_[j] * z;
      out.error[j] = z;
      out.surface[j] = sp;
      out.virtual_control[j] = dv_odd + z + bias_[j] + drag_[j] * vel + rho_b * sp;
    }
    if (thrust_scaling_) {
      const T theta = thrust_scale();
      out.virtual_control[0] *= theta;
      out.virtual_control[1] *= theta;
    }
    return out;
  }

  // theta^ = 1 + rho6 lambda_z zeta_z / g (see the header comment); 1 without thrust scaling.
  T thrust_scale() const noexcept {
    return thrust_scaling_ ? T(1) + rho_[5] * lambda_[2] * zeta_[2] / bias_[2] : T(1);
  }

  // v2, v4, v6 with every error zero: what the reference alone asks of (41), the
  // acceleration, drag and gravity terms of (26), (33), (39) at the reference's velocity.
  void feedforward(const Reference<T>& r, T (&v)[3]) const noexcept {
    for (int j = 0; j < 3; ++j) v[j] = r.acceleration[j] + bias_[j] + drag_[j] * r.velocity[j];
  }

  // zeta += z h after a sample whose command was delivered (anti-windup), then
  // |lambda zeta| <= integral_limit. Rectangle rule: the error is held over the sample as the
  // command is.
  void integrate(const PositionLoop<T>& loop, T h, bool delivered) noexcept {
    if (!delivered) return;
    for (int j = 0; j < 3; ++j) {
      if (!(lambda_[j] > T(0))) continue;
      T zeta = zeta_[j] + loop.error[j] * h;
      const T bound = integral_limit_ / lambda_[j];
      if (zeta > bound) zeta = bound;
      if (zeta < -bound) zeta = -bound;
      zeta_[j] = zeta;
    }
  }

  T integral(int j) const noexcept { return zeta_[j]; }

 private:
  T rho_[6] = {};
  T lambda_[3] = {};
  T zeta_[3] = {};
  T integral_limit_ = T(0);
  bool thrust_scaling_ = false;
  T drag_[3] = {};
  T bias_[3] = {};
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_POSITION_BACKSTEPPING_HPP
