// Shared runtime types: the reference the controller tracks, the command it returns, and
// the named status bits. State order is the paper's eq. (8):
//   x = [phi, dphi, theta, dtheta, psi, dpsi, x, dx, y, dy, z, dz]   (SI, radians)
// Inputs U = [U1, U2, U3, U4] of eq. (9)-(10), corrected per ERRATA items 6-7:
//   U1..U3 = body torques / (Jx, Jy, Jz) [rad/s^2], U4 = total thrust / m [m/s^2].
#ifndef ROTORFORGE_RUNTIME_TYPES_HPP
#define ROTORFORGE_RUNTIME_TYPES_HPP

#include <cstdint>

namespace rotorforge {

// Indices into the 12-state vector (eq. 8).
enum StateIndex : int {
  kPhi = 0, kDPhi = 1, kTheta = 2, kDTheta = 3, kPsi = 4, kDPsi = 5,
  kX = 6, kDX = 7, kY = 8, kDY = 9, kZ = 10, kDZ = 11
};
constexpr int kStateSize = 12;
constexpr int kInputSize = 4;
constexpr int kRotorCount = 4;

template <class T>
struct Reference {
  T position[3];      // x_r, y_r, z_r [m]
  T velocity[3];      // their first derivatives [m/s]
  T acceleration[3];  // their second derivatives [m/s^2]
  T yaw;              // psi_r [rad]
  T yaw_rate;         // [rad/s]
  T yaw_acceleration; // [rad/s^2]
};

// A reference in another scalar type, or in a generated header's own Reference (the same
// members in its own namespace): Out is any struct with the members of Reference.
template <class Out, class In>
Out reference_cast(const In& r) {
  using S = decltype(Out{}.yaw);
  Out out{};
  for (int j = 0; j < 3; ++j) {
    out.position[j] = static_cast<S>(r.position[j]);
    out.velocity[j] = static_cast<S>(r.velocity[j]);
    out.acceleration[j] = static_cast<S>(r.acceleration[j]);
  }
  out.yaw = static_cast<S>(r.yaw);
  out.yaw_rate = static_cast<S>(r.yaw_rate);
  out.yaw_acceleration = static_cast<S>(r.yaw_acceleration);
  return out;
}

template <class T>
struct Command {
  T u[4];                       // U1..U4 as defined above
  T rotor_speed_squared[4];     // Omega_i^2 [rad^2/s^2], after the rotor-speed limits
  std::uint32_t status;         // StatusBit flags; 0 in normal flight
};

// Named status bits of Command::status.
enum StatusBit : std::uint32_t {
  kStatusOk = 0u,
  // The requested Omega_i^2 fell outside [Omega_min^2, Omega_max^2]: the allocation gave up
  // part of the request (the bits below say which part) so that every rotor stays in range.
  kStatusRotorSaturated = 1u << 0,
  // v6 <= the minimum vertical thrust (the vehicle was asked to push downwards), or the
  // desired tilt reached its limit: the desired attitude of ERRATA item 11 was clamped.
  kStatusAttitudeClamped = 1u << 1,
  // A state or reference entry was NaN or infinite: the command is the safe hover-thrust,
  // zero-torque command and the controller's filters were reset.
  kStatusNonFiniteInput = 1u << 2,
  // The measured roll or pitch is within the singular-configuration margin of +-pi/2.
  kStatusSingularAttitude = 1u << 3,
  // The allocation delivered only part of the requested yaw torque U3 (given up first).
  kStatusYawReduced = 1u << 4,
  // The allocation moved the collective thrust U4 so that roll and pitch could be kept.
  kStatusThrustAdjusted = 1u << 5,
  // Roll and pitch (U1, U2) did not fit at any thrust: the nearest feasible pair was given.
  kStatusRollPitchReduced = 1u << 6,
  // A yaw beyond +-2^17 rad (reference or measurement) named no heading: the yaw error was
  // taken as zero (runtime/reference_bounds.hpp).
  kStatusYawBounded = 1u << 7,
  // Every input was finite, but the command the law computed was not (an overflow) or asked
  // for more than Controller::kMaxPlausibleInput in some U_i: the command is the safe
  // hover-thrust, zero-torque command and the filters were reset. kStatusNonFiniteInput is
  // not set; kStatusSingularAttitude and kStatusYawBounded keep their meaning.
  kStatusCommandRejected = 1u << 8
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_TYPES_HPP
