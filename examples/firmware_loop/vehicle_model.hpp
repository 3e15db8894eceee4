// The vehicle the example's firmware flies: a rigid body with a quaternion attitude, driven
// by four motors that turn a normalised command c in [0, 1] into thrust through the ESC's
// thrust curve T(c) = T_max ((1 - a) c + a c^2), with a first-order lag of the rotor speed.
// It stands in for the hardware (IMU, estimator, ESCs); it is not rotorforge's simulator.
// Numbers: quad.yaml's vehicle (generic-450 with thrust_curve 0.3, docs/vehicles.md).
#ifndef FIRMWARE_LOOP_VEHICLE_MODEL_HPP
#define FIRMWARE_LOOP_VEHICLE_MODEL_HPP

#include <cmath>

namespace firmware_loop {

struct VehicleState {
  float position[3];    // world [m], z up
  float velocity[3];    // world [m/s]
  float quaternion[4];  // [w, x, y, z], body to world
  float gyro[3];        // body rates p, q, r [rad/s]
};

class VehicleModel {
 public:
  VehicleModel() noexcept {
    const float d = kArm * 0.70710678f;
    // X frame: 1 front-right, 2 rear-right, 3 rear-left, 4 front-left; 1 and 3 counter-clockwise.
    const float pos[4][2] = {{d, -d}, {-d, -d}, {-d, d}, {d, d}};
    for (int i = 0; i < 4; ++i) {
      rotor_[i][0] = pos[i][0];
      rotor_[i][1] = pos[i][1];
      spin_[i] = i % 2 == 0 ? 1.0f : -1.0f;
      speed_[i] = std::sqrt(kMass * kGravity / (4.0f * kKappa));  // hovering at the start
    }
  }

  // One step of h seconds with the motor commands c_i in [0, 1] held.
  void step(const float (&command)[4], float h) noexcept {
    VehicleState& s = state_;
    float thrust = 0, torque[3] = {0, 0, 0};
    const float lag = 1.0f - std::exp(-h / kMotorTimeConstant);
    for (int i = 0; i < 4; ++i) {
      const float c = command[i] < 0 ? 0 : (command[i] > 1 ? 1 : command[i]);
      const float target = std::sqrt(kMaxThrust * ((1 - kCurve) * c + kCurve * c * c) / kKappa);
      speed_[i] += (target - speed_[i]) * lag;
      const float f = kKappa * speed_[i] * speed_[i];
      thrust += f;
      torque[0] += rotor_[i][1] * f;
      torque[1] -= rotor_[i][0] * f;
      torque[2] -= spin_[i] * kTau * speed_[i] * speed_[i];
    }
    // Euler's equation J dw/dt = M - w x J w - d w (diagonal J).
    const float* w = s.gyro;
    const float jw[3] = {kJ[0] * w[0], kJ[1] * w[1], kJ[2] * w[2]};
    const float cross[3] = {w[1] * jw[2] - w[2] * jw[1], w[2] * jw[0] - w[0] * jw[2], w[0] * jw[1] - w[1] * jw[0]};
    float dw[3];
    for (int i = 0; i < 3; ++i) dw[i] = (torque[i] - cross[i] - kRotDrag * w[i]) / kJ[i];
    // dq/dt = q (x) [0, w] / 2, then normalised.
    float* q = s.quaternion;
    const float dq[4] = {0.5f * (-q[1] * w[0] - q[2] * w[1] - q[3] * w[2]),
                         0.5f * (q[0] * w[0] + q[2] * w[2] - q[3] * w[1]),
                         0.5f * (q[0] * w[1] - q[1] * w[2] + q[3] * w[0]),
                         0.5f * (q[0] * w[2] + q[1] * w[1] - q[2] * w[0])};
    // Thrust along the body z axis in the world: the third column of R(q).
    const float zx = 2 * (q[1] * q[3] + q[0] * q[2]), zy = 2 * (q[2] * q[3] - q[0] * q[1]),
                zz = q[0] * q[0] - q[1] * q[1] - q[2] * q[2] + q[3] * q[3];
    const float a[3] = {thrust * zx / kMass - kDrag * s.velocity[0] / kMass,
                        thrust * zy / kMass - kDrag * s.velocity[1] / kMass,
                        thrust * zz / kMass - kGravity - kDrag * s.velocity[2] / kMass};
    for (int i = 0; i < 3; ++i) {
      s.position[i] += h * s.velocity[i];
      s.velocity[i] += h * a[i];
      s.gyro[i] += h * dw[i];
    }
    float n = 0;
    for (int i = 0; i < 4; ++i) {
      q[i] += h * dq[i];
      n += q[i] * q[i];
    }
    n = 1.0f / std::sqrt(n);
    for (int i = 0; i < 4; ++i) q[i] *= n;
  }

  const VehicleState& state() const noexcept { return state_; }

 private:
  static constexpr float kMass = 1.0f, kGravity = 9.81f, kArm = 0.2f;
  static constexpr float kKappa = 5.0e-6f, kTau = 1.0e-7f, kMaxThrust = 5.0f, kCurve = 0.3f;
  static constexpr float kRotDrag = 0.025f, kDrag = 1.0f, kMotorTimeConstant = 0.05f;

  VehicleState state_{{0, 0, 0}, {0, 0, 0}, {1, 0, 0, 0}, {0, 0, 0}};
  const float kJ[3] = {0.025f, 0.025f, 0.030f};  // Jx, Jy, Jz [kg m^2]
  float rotor_[4][2];
  float spin_[4];
  float speed_[4];
};

}  // namespace firmware_loop

#endif  // FIRMWARE_LOOP_VEHICLE_MODEL_HPP
