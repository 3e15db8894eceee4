// The complete position/yaw tracking controller of Section III (Fig. 2), one sample at a
// time:
//   0. optional reference ramp-in from the start state (reference_ramp.hpp)
//   1. position loop, backstepping with sliding manifolds (20)-(40) -> v2, v4, v6, with
//      optional integral action and thrust scaling (position_backstepping.hpp)
//   2. desired roll, pitch and thrust U4 by the exact inverse of (41) (ERRATA item 11),
//      clamped for v6 <= min and for the tilt limit. (41) holds with the vehicle's own yaw
//      x5; the paper replaces it by psi_r (Remark 3.1, tilt_from_measured_yaw false). With
//      the measured yaw the inverse is exact whatever the yaw error, so a yaw that lags its
//      reference (Table 1's yaw authority is 0.3 rad/s^2) no longer turns the tilt away from
//      the direction the position loop asks for
//   3. command filters on phi_d and theta_d -> the angles and their first two derivatives;
//      the yaw target is psi_r with its reference derivatives (ERRATA item 8). The attitude
//      error uses the filtered angle, or the raw phi_d, theta_d (desired_angle_raw), the
//      paper's reading: only the derivatives are filtered ("obtained by stable first and
//      second order differential filters", after (13))
//      With acceleration limits, the command filters and the yaw governor (yaw_governor.hpp)
//      never ask for more angular acceleration than the rotors give.
//      Feedforward split (gains.feedforward_frequency > 0): the desired angle is the sum of
//      the angle the reference alone asks for (step 2 on the position loop's feedforward
//      v, every error zero) and the rest, each with its own filter, the derivatives summed.
//      The reference's part is smooth (no measured velocity in it), so its filter can be fast
//      and its derivatives nearly exact; the rest carries the measured velocities, whose
//      derivatives are the process noise of scenario III, and keeps the slow filter. With one
//      filter a fast filter differentiates that noise into torque (scenario III diverges) and
//      a slow one lags the helix (millimetres of tracking error).
//   4. attitude law: sliding mode (43) (with the optional proportional reaching term) or the
//      standard backstepping law
//   5. optional b/(s+b) filter on U1..U3 (Section V, Fig. 5(b))
//   6. U1..U4 minus the input-fault estimates (U4 only: the take-off's thrust fault), then the mixer: the prioritised allocation of
//      allocation.hpp within the rotor limits -> Omega_i^2. motor_outputs() turns them into
//      rotor speeds, thrusts and normalised motor commands (motor_outputs.hpp).
// The gyroscopic speed varpi in the drift terms comes from the previous command's applied
// rotor speeds (ERRATA item 1); it is 0 after reset().
//
// Command::u holds the inputs the law asks for; when kStatusRotorSaturated is set, the inputs
// the rotors deliver are Mixer::to_inputs(rotor_speed_squared) instead, and the bits
// kStatusYawReduced, kStatusThrustAdjusted, kStatusRollPitchReduced say what was given up.
//
// Everything constant (a_i, filter and mixer coefficients, the safe command) is computed in
// the constructor; update() does no allocation and makes no virtual call.
#ifndef ROTORFORGE_RUNTIME_CONTROLLER_HPP
#define ROTORFORGE_RUNTIME_CONTROLLER_HPP

#include <cmath>
#include <cstdint>

#include "runtime/attitude_backstepping.hpp"
#include "runtime/attitude_smc.hpp"
#include "runtime/command_filter.hpp"
#include "runtime/control_filter.hpp"
#include "runtime/desired_attitude.hpp"
#include "runtime/euler_kinematics.hpp"
#include "runtime/gains.hpp"
#include "runtime/mixer.hpp"
#include "runtime/motor_outputs.hpp"
#include "runtime/position_backstepping.hpp"
#include "runtime/reference_bounds.hpp"
#include "runtime/reference_ramp.hpp"
#include "runtime/switching.hpp"
#include "runtime/types.hpp"
#include "runtime/vehicle.hpp"
#include "runtime/yaw_governor.hpp"

namespace rotorforge {

enum class AttitudeLaw { kSlidingMode, kBackstepping };

template <class T>
struct ControllerConfig {
  VehicleParams<T> vehicle;
  ControllerGains<T> gains;
  Switching switching;
  AttitudeLaw law;
  bool control_filter;           // apply b/(s+b) to U1..U3
  T sample_period;               // h [s]
  T max_rotor_speed;             // [rad/s]; infinity = no upper limit
  T max_tilt;                    // limit on |phi_d|, |theta_d| [rad]
  T min_vertical_acceleration;   // lower limit on v6 [m/s^2], > 0
  T min_rotor_speed = T(0);      // [rad/s]
  bool desired_angle_raw = false;  // attitude error on the raw phi_d, theta_d (step 3)
  bool tilt_from_measured_yaw = false;  // step 2 with the measured psi instead of psi_r
  T reference_ramp = T(0);       // ramp-in time [s] (0: none)
  T integral_limit = T(1);       // bound on lambda zeta of the integral action [m/s]
  // Scale the lateral requests v2, v4 by the thrust effectiveness the z integral estimates
  // (position_backstepping.hpp); no effect without z integral action.
  bool thrust_scaling = false;
  // Limits on the desired roll, pitch and yaw accelerations [rad/s^2] (command filters and
  // yaw governor); 0: none (the paper). The design sets them to a share of the authority.
  T acceleration_limit[3] = {T(0), T(0), T(0)};
  T yaw_governor_frequency = T(2);  // wn of the yaw governor [rad/s]
};

// What the last update() computed, for the simulator's metrics and for tests.
template <class T>
struct ControllerDiagnostics {
  PositionLoop<T> position;            // z7, z9, z11; s_p1..s_p3; v2, v4, v6
  DesiredAttitude<T> desired;          // phi_d, theta_d, psi_r, U4 before the filters
  AttitudeTarget<T> target;            // filtered desired angles and derivatives
  AttitudeErrors<T> attitude;          // eps_i, d(eps_i)/dt, s_i
  T requested_rotor_speed_squared[4];  // before the rotor limits
  bool rotor_saturated;
  AllocationResult allocation;         // what the allocation gave up
  bool ramping;                         // the ramp-in ran at this sample
  Reference<T> reference;              // the ramp-in's reference when ramping (else not updated)
  T gyro_speed;                        // varpi used in the drift terms
};

template <class T>
class Controller {
 public:
  // |phi| or |theta| beyond pi/2 minus this margin [rad] sets kStatusSingularAttitude: the
  // Euler-angle kinematics behind (5) and (9) are singular at +-pi/2.
  static constexpr T kSingularAttitudeMargin = T(0.1);
  // A command with |U_i| above this [rad/s^2 for U1..U3, m/s^2 for U4] is no flight command
  // (10^5 g of thrust, or the angular acceleration of a rotor at full speed, are well below
  // it): it is rejected with kStatusCommandRejected, never sent with status 0.
  static constexpr T kMaxPlausibleInput = T(1e6);

  explicit Controller(const ControllerConfig<T>& config) noexcept
      : config_(config), model_(ModelCoefficients<T>::from(config.vehicle)),
        mixer_(config.vehicle, config.max_rotor_speed, config.min_rotor_speed) {
    const ControllerGains<T>& g = config.gains;
    position_.configure(model_, g.rho, g.integral, config.integral_limit, config.thrust_scaling);
    smc_.configure(model_, g.c, g.k, g.eta, config.switching, g.boundary_layer);
    ramp_.configure(config.reference_ramp, config.sample_period);
    backstepping_.configure(model_, g.c, g.k_bs);
    roll_filter_.configure(g.filter_frequency, g.filter_damping, config.sample_period);
    pitch_filter_.configure(g.filter_frequency, g.filter_damping, config.sample_period);
    roll_filter_.set_acceleration_limit(config.acceleration_limit[0]);
    pitch_filter_.set_acceleration_limit(config.acceleration_limit[1]);
    feedforward_ = g.feedforward_frequency > T(0) && std::isfinite(g.feedforward_frequency);
    roll_reference_filter_.configure(g.feedforward_frequency, g.filter_damping, config.sample_period);
    pitch_reference_filter_.configure(g.feedforward_frequency, g.filter_damping, config.sample_period);
    yaw_governor_.configure(config.acceleration_limit[2], config.yaw_governor_frequency, config.sample_period);
    control_filter_.configure(g.control_filter_bandwidth, config.sample_period);
    singular_limit_ = T(1.5707963267948966) - kSingularAttitudeMargin;
    motor_.configure(config.vehicle, config.max_rotor_speed);

    // The safe command: zero torque, hover thrust U4 = g.
    safe_ = Command<T>{{T(0), T(0), T(0), model_.gravity}, {T(0), T(0), T(0), T(0)}, kStatusOk};
    T requested[4];
    const AllocationResult safe_alloc = mixer_.allocate(safe_.u, requested, safe_.rotor_speed_squared);
    if (safe_alloc.outside) safe_.status |= kStatusRotorSaturated;
    for (int i = 0; i < 4; ++i) safe_requested_[i] = requested[i];
    reset();
  }

  // Back to the state after construction: filters empty, varpi = 0, no fault estimate.
  void reset() noexcept {
    reset_filters();
    for (int i = 0; i < 4; ++i) fault_estimate_[i] = T(0);
    fault_estimate_finite_ = true;
    for (int i = 0; i < 4; ++i) last_rotor_speed_squared_[i] = T(0);
    diagnostics_ = ControllerDiagnostics<T>{};
  }

  // f_hat [m/s^2], the estimated additive thrust fault of (59); subtracted from U4 before
  // mixing (fault-tolerant take-off). A non-finite value is treated as non-finite input.
  void set_thrust_fault_estimate(T f_hat) noexcept {
    for (int i = 0; i < 3; ++i) fault_estimate_[i] = T(0);
    fault_estimate_[3] = f_hat;
    fault_estimate_finite_ = std::isfinite(f_hat);
  }
  // f_hat[i], the estimated additive faults on U1..U4 [rad/s^2, m/s^2] (an all-rotor fault
  // observer, design/lmi/rotor_fault_model.hpp); each is subtracted from its input before
  // mixing (fault-tolerant flight). A non-finite entry is treated as non-finite input.
  void set_input_fault_estimates(const T (&f_hat)[4]) noexcept {
    fault_estimate_finite_ = true;
    for (int i = 0; i < 4; ++i) {
      fault_estimate_[i] = f_hat[i];
      fault_estimate_finite_ = fault_estimate_finite_ && std::isfinite(f_hat[i]);
    }
  }

  Command<T> update(const T (&x_in)[12], const Reference<T>& r_in) noexcept { return step<false>(x_in, r_in, nullptr); }

  // The same step for controllers that fly one reference side by side (a batch of Monte Carlo
  // draws): `shared` holds the heading the last of them inverted (41) with (desired_attitude.hpp),
  // and the trigonometry is skipped when this one's yaw is the same. The command is update()'s,
  // bit for bit.
  Command<T> update(const T (&x_in)[12], const Reference<T>& r_in, HeadingMemo<T>& shared) noexcept {
    return step<true>(x_in, r_in, &shared);
  }

  // The same step from an estimator's state: x_b is x of eq. (8) with the gyro's body rates
  // in place of the Euler-angle rates, [phi, p, theta, q, psi, r, x, dx, y, dy, z, dz]. The
  // rates are converted by the exact inverse of (2b) (euler_kinematics.hpp), then update()
  // runs. Within kSingularAttitudeMargin of theta = +-pi/2 the conversion is singular: the
  // command is the safe hover command (as for a non-finite input, the filters restart) with
  // kStatusSingularAttitude (not kStatusNonFiniteInput: the input is finite).
  Command<T> update_body_rates(const T (&x_b)[12], const Reference<T>& r) noexcept {
    if (std::fabs(x_b[kTheta]) > singular_limit_) return fail_safe(kStatusSingularAttitude);
    T x[12];
    for (int i = 0; i < 12; ++i) x[i] = x_b[i];
    const T pqr[3] = {x_b[kDPhi], x_b[kDTheta], x_b[kDPsi]};
    T rates[3];
    euler_rates_from_body_rates(x_b[kPhi], x_b[kTheta], pqr, rates);
    x[kDPhi] = rates[0];
    x[kDTheta] = rates[1];
    x[kDPsi] = rates[2];
    return update(x, r);
  }

  // Rotor speeds [rad/s], thrusts [N] and normalised motor commands in [0, 1] (through the
  // vehicle's thrust curve) of a command's rotor_speed_squared (motor_outputs.hpp).
  MotorOutputs<T> motor_outputs(const Command<T>& c) const noexcept { return motor_.outputs(c.rotor_speed_squared); }
  const MotorModel<T>& motor_model() const noexcept { return motor_; }

  const ControllerDiagnostics<T>& diagnostics() const noexcept { return diagnostics_; }
  // The yaw the attitude law tracked at the last update: the yaw governor's target, or the
  // (ramped) reference yaw without a governor.
  T yaw_target() const noexcept { return diagnostics_.target.angle[2]; }
  // s_i of the last update (12), (17); i = 0, 1, 2 for roll, pitch, yaw.
  T sliding_surface(int i) const noexcept { return diagnostics_.attitude.surface[i]; }
  // V_s of (18) at the last update.
  T attitude_lyapunov() const noexcept {
    const T* s = diagnostics_.attitude.surface;
    return T(0.5) * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  }
  const ControllerConfig<T>& config() const noexcept { return config_; }
  const ModelCoefficients<T>& model() const noexcept { return model_; }
  const Mixer<T>& mixer() const noexcept { return mixer_; }
  const PositionBackstepping<T>& position_loop() const noexcept { return position_; }

 private:
  // Both update()s, the one with a shared memo (kShared) and the plain one. A template
  // rather than a run-time choice: each has one call site of heading(), so that the compiler
  // fuses its cos and sin into one sincos call, and the plain one (the firmware's) carries no
  // memo at all.
  template <bool kShared>
  Command<T> step(const T (&x_in)[12], const Reference<T>& r_in, HeadingMemo<T>* shared) noexcept {
    if (!inputs_finite(x_in, r_in)) return fail_safe(kStatusNonFiniteInput | singular_bit(x_in));
    // Yaws bounded before the trigonometry (reference_bounds.hpp); no copy when in [-pi, pi].
    BoundedInputs<T> bounded;
    const bool copied = bound_inputs(x_in, r_in, bounded);
    const T (&x)[12] = copied ? bounded.x : x_in;

    ControllerDiagnostics<T>& d = diagnostics_;
    std::uint32_t status = copied ? bounded.status : kStatusOk;
    d.gyro_speed = mixer_.gyro_speed(last_rotor_speed_squared_);
    // The ramp-in's blended reference while it runs; afterwards (and without a ramp-in) the
    // given reference itself, not a copy of it (12 words a sample on a microcontroller).
    const Reference<T>& given = copied ? bounded.reference : r_in;
    d.ramping = ramp_.active();
    if (d.ramping) d.reference = ramp_.apply(x, given, model_.gravity);
    const Reference<T>& r = d.ramping ? d.reference : given;

    d.position = position_.compute(x, r);
    const T* v = d.position.virtual_control;
    const T tilt_yaw = config_.tilt_from_measured_yaw ? x[kPsi] : r.yaw;
    const Heading<T> h = kShared ? shared->of(tilt_yaw) : heading(tilt_yaw);
    d.desired = desired_attitude(v[0], v[1], v[2], h, config_.max_tilt, config_.min_vertical_acceleration);
    if (d.desired.clamped) status |= kStatusAttitudeClamped;

    FilteredCommand<T> roll, pitch;
    if (feedforward_) {
      T v_ref[3];
      position_.feedforward(r, v_ref);
      const DesiredAttitude<T> ref =
          desired_attitude(v_ref[0], v_ref[1], v_ref[2], h, config_.max_tilt, config_.min_vertical_acceleration);
      roll = sum(roll_reference_filter_.update(ref.roll), roll_filter_.update(d.desired.roll - ref.roll));
      pitch = sum(pitch_reference_filter_.update(ref.pitch), pitch_filter_.update(d.desired.pitch - ref.pitch));
    } else {
      roll = roll_filter_.update(d.desired.roll);
      pitch = pitch_filter_.update(d.desired.pitch);
    }
    const FilteredCommand<T> yaw = yaw_governor_.update(r.yaw, r.yaw_rate, r.yaw_acceleration, x[kPsi], x[kDPsi]);
    d.target = AttitudeTarget<T>{{config_.desired_angle_raw ? d.desired.roll : roll.value,
                                  config_.desired_angle_raw ? d.desired.pitch : pitch.value, yaw.value},
                                 {roll.rate, pitch.rate, yaw.rate},
                                 {roll.acceleration, pitch.acceleration, yaw.acceleration}};

    T torque[3];
    d.attitude = config_.law == AttitudeLaw::kSlidingMode
                     ? smc_.compute(x, d.gyro_speed, d.target, torque)
                     : backstepping_.compute(x, d.gyro_speed, d.target, torque);
    if (config_.control_filter) control_filter_.update(torque);

    Command<T> cmd{{torque[0] - fault_estimate_[0], torque[1] - fault_estimate_[1], torque[2] - fault_estimate_[2],
                    d.desired.thrust - fault_estimate_[3]},
                   {T(0), T(0), T(0), T(0)},
                   status};
    d.allocation = mixer_.allocate(cmd.u, d.requested_rotor_speed_squared, cmd.rotor_speed_squared);
    d.rotor_saturated = d.allocation.outside;
    if (d.allocation.outside) cmd.status |= kStatusRotorSaturated;
    if (d.allocation.yaw_reduced) cmd.status |= kStatusYawReduced;
    if (d.allocation.thrust_adjusted) cmd.status |= kStatusThrustAdjusted;
    if (d.allocation.roll_pitch_reduced) cmd.status |= kStatusRollPitchReduced;
    cmd.status |= singular_bit(x);
    // Large finite inputs can still overflow on the way, or give a finite but absurd command;
    // neither reaches the rotors, and neither is reported as a non-finite input.
    if (!command_plausible(cmd, d.requested_rotor_speed_squared))
      return fail_safe(kStatusCommandRejected | (status & kStatusYawBounded) | singular_bit(x));

    // Anti-windup: the integral moves only when the position loop's request was delivered.
    const bool delivered = !d.desired.clamped && !d.allocation.thrust_adjusted &&
                           !d.allocation.roll_pitch_reduced;
    position_.integrate(d.position, config_.sample_period, delivered);

    for (int i = 0; i < 4; ++i) last_rotor_speed_squared_[i] = cmd.rotor_speed_squared[i];
    return cmd;
  }

  static FilteredCommand<T> sum(const FilteredCommand<T>& a, const FilteredCommand<T>& b) noexcept {
    return FilteredCommand<T>{a.value + b.value, a.rate + b.rate, a.acceleration + b.acceleration};
  }

  void reset_filters() noexcept {
    roll_filter_.reset();
    pitch_filter_.reset();
    roll_reference_filter_.reset();
    pitch_reference_filter_.reset();
    control_filter_.reset();
    position_.reset();
    ramp_.reset();
    yaw_governor_.reset();
  }

  bool inputs_finite(const T (&x)[12], const Reference<T>& r) const noexcept {
    // The estimates were checked when they were set (once, not at every update).
    bool ok = fault_estimate_finite_;
    for (int i = 0; i < kStateSize; ++i) ok = ok && std::isfinite(x[i]);
    for (int j = 0; j < 3; ++j) {
      ok = ok && std::isfinite(r.position[j]) && std::isfinite(r.velocity[j]) &&
           std::isfinite(r.acceleration[j]);
    }
    return ok && std::isfinite(r.yaw) && std::isfinite(r.yaw_rate) &&
           std::isfinite(r.yaw_acceleration);
  }

  // kStatusSingularAttitude when |phi| or |theta| is beyond the margin (false for NaN).
  std::uint32_t singular_bit(const T (&x)[12]) const noexcept {
    return std::fabs(x[kPhi]) > singular_limit_ || std::fabs(x[kTheta]) > singular_limit_
               ? static_cast<std::uint32_t>(kStatusSingularAttitude)
               : static_cast<std::uint32_t>(kStatusOk);
  }

  // Finite, and |U_i| within kMaxPlausibleInput (false for NaN: the comparison fails).
  static bool command_plausible(const Command<T>& cmd, const T (&requested)[4]) noexcept {
    bool ok = true;
    for (int i = 0; i < 4; ++i) {
      ok = ok && std::fabs(cmd.u[i]) <= kMaxPlausibleInput && std::isfinite(cmd.rotor_speed_squared[i]) &&
           std::isfinite(requested[i]);
    }
    return ok;
  }

  // Safe hover command with the given status bits (plus kStatusRotorSaturated when the safe
  // command itself is outside the rotor limits); the filters restart from the next sample.
  Command<T> fail_safe(std::uint32_t why) noexcept {
    reset_filters();
    diagnostics_ = ControllerDiagnostics<T>{};
    for (int i = 0; i < 4; ++i) {
      diagnostics_.requested_rotor_speed_squared[i] = safe_requested_[i];
      last_rotor_speed_squared_[i] = safe_.rotor_speed_squared[i];
    }
    diagnostics_.rotor_saturated = (safe_.status & kStatusRotorSaturated) != 0u;
    Command<T> cmd = safe_;
    cmd.status |= why;
    return cmd;
  }

  ControllerConfig<T> config_;
  ModelCoefficients<T> model_;
  Mixer<T> mixer_;
  MotorModel<T> motor_;
  PositionBackstepping<T> position_;
  ReferenceRamp<T> ramp_;
  YawGovernor<T> yaw_governor_;
  AttitudeSmc<T> smc_;
  AttitudeBackstepping<T> backstepping_;
  CommandFilter<T> roll_filter_;
  CommandFilter<T> pitch_filter_;
  CommandFilter<T> roll_reference_filter_;   // the feedforward split's fast filters (step 3)
  CommandFilter<T> pitch_reference_filter_;
  bool feedforward_ = false;
  ControlFilter<T, 3> control_filter_;
  T singular_limit_ = T(0);
  Command<T> safe_{};
  T safe_requested_[4] = {};
  T fault_estimate_[4] = {T(0), T(0), T(0), T(0)};
  bool fault_estimate_finite_ = true;
  T last_rotor_speed_squared_[4] = {};
  ControllerDiagnostics<T> diagnostics_{};
};

// Out-of-class definition, needed in C++14 when the constant is odr-used.
template <class T>
constexpr T Controller<T>::kSingularAttitudeMargin;
template <class T>
constexpr T Controller<T>::kMaxPlausibleInput;

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_CONTROLLER_HPP
