// The plant's equations (the design model (9), the rigid body (2b)+(4), the take-off model
// (58)) and their RK4 step, written once for any scalar type T: double for the scalar engine
// (model::Plant, sim::rk4_step), a std::experimental::simd of doubles for the batched engine
// (design/sim/batch_plant.hpp), one draw per lane. Both evaluate the same expressions in the
// same order, and a simd lane rounds each +, -, *, / as a double does, so a lane's trajectory
// is the scalar one to the last bit (the library is built with -ffp-contract=off, so that no
// compiler fuses a product and a sum in the one and not in the other); the sines and cosines
// come from one function for both (plant_trig.hpp).
#pragma once

#include <array>
#include <experimental/simd>

#include "design/model/plant_trig.hpp"
#include "runtime/types.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::model {

// kDesign: eq. (9) corrected; kRigidBody: (2b) and (4) exactly; kVerticalTakeoff: the
// take-off model (58) of Section V.B, z'' = U4 - g - (d_z/m) z' with every other state frozen
// (roll and pitch held at zero, C_x1 = C_x3 = 1, ERRATA item 12's corrected A).
enum class PlantModel { kDesign, kRigidBody, kVerticalTakeoff };

template <class T>
using StateOf = std::array<T, kStateSize>;

// What the equations read of a vehicle (per lane in the batched engine).
template <class T>
struct PlantCoefficients {
  T a[12];  // ModelCoefficients::a of (9)
  T gravity;
  T inertia[3];
  T rotor_inertia;
  T rotational_drag[3];
  T translational_drag[3];
  T mass;

  static PlantCoefficients from(const VehicleParams<double>& p) noexcept {
    const ModelCoefficients<double> m = ModelCoefficients<double>::from(p);
    PlantCoefficients c{};
    for (int i = 0; i < 12; ++i) c.a[i] = m.a[i];
    c.gravity = m.gravity;
    for (int i = 0; i < 3; ++i) {
      c.inertia[i] = p.inertia[i];
      c.rotational_drag[i] = p.rotational_drag[i];
      c.translational_drag[i] = p.translational_drag[i];
    }
    c.rotor_inertia = p.rotor_inertia;
    c.mass = p.mass;
    return c;
  }
};

// What acts over one step: U1..U4 on this plant (fault included), the gyroscopic rotor
// speed varpi and the additive accelerations of the six second-order channels.
template <class T>
struct PlantForcing {
  T u[4];
  T varpi;
  T acceleration_disturbance[6];
};

namespace detail {
// sin and cos of roll, pitch and yaw.
template <class T>
void attitude_sin_cos(const StateOf<T>& x, T (&s)[3], T (&c)[3]) noexcept {
  sin_cos(x[kPhi], s[0], c[0]);
  sin_cos(x[kTheta], s[1], c[1]);
  sin_cos(x[kPsi], s[2], c[2]);
}

// Eq. (9) with ERRATA items 3 (signs of the gyroscopic terms), 4 and 5 (third column of
// R_t in (1a)).
template <class T>
void design_derivative(const PlantCoefficients<T>& k, const StateOf<T>& x, const T (&u)[4], const T& varpi,
                       StateOf<T>& dx) noexcept {
  const T* a = k.a;
  T s[3], c[3];
  attitude_sin_cos(x, s, c);
  const T &cphi = c[0], &sphi = s[0], &cth = c[1], &sth = s[1], &cpsi = c[2], &spsi = s[2];
  dx[kPhi] = x[kDPhi];
  dx[kDPhi] = a[1] * x[kDTheta] * x[kDPsi] - a[2] * varpi * x[kDTheta] - a[3] * x[kDPhi] + u[0];
  dx[kTheta] = x[kDTheta];
  dx[kDTheta] = a[4] * x[kDPhi] * x[kDPsi] + a[5] * varpi * x[kDPhi] - a[6] * x[kDTheta] + u[1];
  dx[kPsi] = x[kDPsi];
  dx[kDPsi] = a[7] * x[kDPhi] * x[kDTheta] - a[8] * x[kDPsi] + u[2];
  dx[kX] = x[kDX];
  dx[kDX] = (cphi * sth * cpsi + sphi * spsi) * u[3] - a[9] * x[kDX];
  dx[kY] = x[kDY];
  dx[kDY] = (cphi * sth * spsi - sphi * cpsi) * u[3] - a[10] * x[kDY];
  dx[kZ] = x[kDZ];
  dx[kDZ] = -k.gravity + cphi * cth * u[3] - a[11] * x[kDZ];
}

// The exact rigid body: body rates omega = W(xi) dxi from (2b), Euler's equation (4) with
// the gyroscopic torque M_g = omega x [0, 0, J_r varpi] and the drag torque
// M_d = diag(d) dxi of (3c), then back to Euler-angle accelerations by differentiating (2b):
//   ddxi = W^-1 (domega - dW dxi).
// W is singular at theta = +-pi/2; the simulator detects that as a divergence.
template <class T>
void rigid_body_derivative(const PlantCoefficients<T>& k, const StateOf<T>& x, const T (&u)[4], const T& varpi,
                           StateOf<T>& dx) noexcept {
  const T &jx = k.inertia[0], &jy = k.inertia[1], &jz = k.inertia[2];
  const T& jr = k.rotor_inertia;
  const T* dr = k.rotational_drag;
  const T &dphi = x[kDPhi], &dth = x[kDTheta], &dpsi = x[kDPsi];
  T s[3], c[3];
  attitude_sin_cos(x, s, c);
  const T &cphi = c[0], &sphi = s[0], &cth = c[1], &sth = s[1], &cpsi = c[2], &spsi = s[2];

  // (2b)
  const T p = dphi - sth * dpsi;
  const T q = cphi * dth + cth * sphi * dpsi;
  const T r = -sphi * dth + cth * cphi * dpsi;

  // (4): J domega = M_b - M_g - M_d - omega x J omega, with M_b = J .* U (eq. 10).
  const T mgx = jr * q * varpi, mgy = -jr * p * varpi;
  const T dp = (jx * u[0] - mgx - dr[0] * dphi - q * r * (jz - jy)) / jx;
  const T dq = (jy * u[1] - mgy - dr[1] * dth - r * p * (jx - jz)) / jy;
  const T dr_ = (jz * u[2] - dr[2] * dpsi - p * q * (jy - jx)) / jz;

  // dW dxi, the time derivative of (2b) at fixed angular accelerations.
  const T wp = -cth * dth * dpsi;
  const T wq = -sphi * dphi * dth + (cth * cphi * dphi - sth * sphi * dth) * dpsi;
  const T wr = -cphi * dphi * dth + (-cth * sphi * dphi - sth * cphi * dth) * dpsi;
  const T bp = dp - wp, bq = dq - wq, br = dr_ - wr;

  // W^-1 = [[1, S_phi T_theta, C_phi T_theta], [0, C_phi, -S_phi], [0, S_phi/C_theta, C_phi/C_theta]]
  const T inv_cth = 1.0 / cth;
  dx[kPhi] = dphi;
  dx[kDPhi] = bp + (sphi * bq + cphi * br) * sth * inv_cth;
  dx[kTheta] = dth;
  dx[kDTheta] = cphi * bq - sphi * br;
  dx[kPsi] = dpsi;
  dx[kDPsi] = (sphi * bq + cphi * br) * inv_cth;

  // (6)-(7): m ddP = R_t [0, 0, T] - m g e3 - d .* dP, T / m = U4.
  const T* dt = k.translational_drag;
  const T& m = k.mass;
  dx[kX] = x[kDX];
  dx[kDX] = (cpsi * sth * cphi + spsi * sphi) * u[3] - dt[0] / m * x[kDX];
  dx[kY] = x[kDY];
  dx[kDY] = (spsi * sth * cphi - cpsi * sphi) * u[3] - dt[1] / m * x[kDY];
  dx[kZ] = x[kDZ];
  dx[kDZ] = cth * cphi * u[3] - k.gravity - dt[2] / m * x[kDZ];
}
}  // namespace detail

// dx/dt at state x under the forcing f.
template <class T>
void plant_derivative(PlantModel model, const PlantCoefficients<T>& k, const StateOf<T>& x, const PlantForcing<T>& f,
                      StateOf<T>& dx) noexcept {
  if (model == PlantModel::kDesign) {
    detail::design_derivative(k, x, f.u, f.varpi, dx);
  } else if (model == PlantModel::kRigidBody) {
    detail::rigid_body_derivative(k, x, f.u, f.varpi, dx);
  } else {
    // (58): only the vertical channel moves.
    for (T& v : dx) v = T(0.0);
    dx[kZ] = x[kDZ];
    dx[kDZ] = f.u[3] - k.gravity - k.a[11] * x[kDZ];
    dx[kDZ] += f.acceleration_disturbance[5];
    return;
  }
  const T* d = f.acceleration_disturbance;
  dx[kDPhi] += d[0];
  dx[kDTheta] += d[1];
  dx[kDPsi] += d[2];
  dx[kDX] += d[3];
  dx[kDY] += d[4];
  dx[kDZ] += d[5];
}

// One RK4 step of h with the forcing held over it (the simulator's zero-order hold).
template <class T>
void plant_rk4_step(PlantModel model, const PlantCoefficients<T>& k, const PlantForcing<T>& f, double h,
                    StateOf<T>& x) noexcept {
  StateOf<T> k1, k2, k3, k4, tmp;
  plant_derivative(model, k, x, f, k1);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
  plant_derivative(model, k, tmp, f, k2);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
  plant_derivative(model, k, tmp, f, k3);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + h * k3[i];
  plant_derivative(model, k, tmp, f, k4);
  const double h6 = h / 6.0;
  for (int i = 0; i < kStateSize; ++i) x[i] += h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

}  // namespace rotorforge::model
