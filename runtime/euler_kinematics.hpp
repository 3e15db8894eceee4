// What an estimator gives, in the controller's terms. The laws of Section III work on ZYX
// Euler angles xi = [phi, theta, psi] and their time derivatives (eq. 8); an attitude
// estimator gives a unit quaternion and the gyro gives body rates omega = [p, q, r].
//
// Frames: world z up; body x forward, y left, z up. The attitude is R = Rz(psi) Ry(theta)
// Rx(phi) (body to world, the rotation R_t of (1a)). The quaternion q = [w, x, y, z] is the
// Hamilton quaternion of the same rotation (body to world).
//
// Body rates and Euler-angle rates are related by (2b), omega = W(xi) dxi:
//   p = dphi - sin(theta) dpsi
//   q = cos(phi) dtheta + cos(theta) sin(phi) dpsi
//   r = -sin(phi) dtheta + cos(theta) cos(phi) dpsi
// and its exact inverse, dxi = W(xi)^-1 omega:
//   dphi   = p + (q sin(phi) + r cos(phi)) tan(theta)
//   dtheta = q cos(phi) - r sin(phi)
//   dpsi   = (q sin(phi) + r cos(phi)) / cos(theta)
// W is singular at theta = +-pi/2, where yaw and roll rates are not defined.
#ifndef ROTORFORGE_RUNTIME_EULER_KINEMATICS_HPP
#define ROTORFORGE_RUNTIME_EULER_KINEMATICS_HPP

#include <cmath>

namespace rotorforge {

// ZYX Euler angles [phi, theta, psi] [rad] of a quaternion q = [w, x, y, z] (need not be
// normalised: every term below scales with |q|^2). theta comes from atan2 of the rotation
// matrix's entries rather than asin(R31), so it keeps full precision near +-pi/2.
template <class T>
inline void euler_from_quaternion(const T (&q)[4], T (&euler)[3]) noexcept {
  using std::atan2;
  using std::sqrt;
  const T w = q[0], x = q[1], y = q[2], z = q[3];
  const T r11 = w * w + x * x - y * y - z * z;  // |q|^2 cos(theta) cos(psi)
  const T r21 = T(2) * (x * y + w * z);         // |q|^2 cos(theta) sin(psi)
  const T r31 = T(2) * (x * z - w * y);         // -|q|^2 sin(theta)
  const T r32 = T(2) * (y * z + w * x);         // |q|^2 cos(theta) sin(phi)
  const T r33 = w * w - x * x - y * y + z * z;  // |q|^2 cos(theta) cos(phi)
  euler[0] = atan2(r32, r33);
  euler[1] = atan2(-r31, sqrt(r11 * r11 + r21 * r21));
  euler[2] = atan2(r21, r11);
}

// Euler-angle rates [dphi, dtheta, dpsi] [rad/s] from body rates [p, q, r] [rad/s] at the
// attitude (phi, theta), by the inverse of (2b) in the header comment. The caller checks
// that cos(theta) is away from 0.
template <class T>
inline void euler_rates_from_body_rates(T phi, T theta, const T (&pqr)[3], T (&rates)[3]) noexcept {
  using std::cos;
  using std::sin;
  const T sphi = sin(phi), cphi = cos(phi);
  const T inv_cth = T(1) / cos(theta);
  const T a = pqr[1] * sphi + pqr[2] * cphi;  // q sin(phi) + r cos(phi)
  rates[0] = pqr[0] + a * sin(theta) * inv_cth;
  rates[1] = pqr[1] * cphi - pqr[2] * sphi;
  rates[2] = a * inv_cth;
}

// Body rates [p, q, r] from Euler-angle rates, (2b) itself (tests and simulators).
template <class T>
inline void body_rates_from_euler_rates(T phi, T theta, const T (&rates)[3], T (&pqr)[3]) noexcept {
  using std::cos;
  using std::sin;
  const T sphi = sin(phi), cphi = cos(phi), sth = sin(theta), cth = cos(theta);
  pqr[0] = rates[0] - sth * rates[2];
  pqr[1] = cphi * rates[1] + cth * sphi * rates[2];
  pqr[2] = -sphi * rates[1] + cth * cphi * rates[2];
}

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_EULER_KINEMATICS_HPP
