// The rotors' first-order lag: each rotor's speed Omega_i follows its command Omega_c,i with
//   dOmega_i/dt = (Omega_c,i - Omega_i) / T_m,
// T_m = vehicle.motor_time_constant, the usual model of an ESC and motor (5-30 ms on small
// vehicles). The command is held over an integration step (the simulator's zero-order
// hold), so the lag is solved exactly over the step rather than integrated:
//   Omega(t) = Omega_c + d e^(-t/T_m),  d = Omega(0) - Omega_c,
// and the plant, whose input is held over the RK4 step too, receives the mean of Omega^2 over
// the step, exact as well:
//   (1/h) int_0^h Omega^2 dt = Omega_c^2 + 2 Omega_c d (T_m/h)(1 - e^(-h/T_m))
//                              + d^2 (T_m/(2h))(1 - e^(-2h/T_m)),
// so the thrust impulse over each step is the lagged rotor's, whatever h / T_m.
#pragma once

namespace rotorforge::model {

class MotorLag {
 public:
  // time_constant T_m [s] (0: no lag, the command passes through); step h [s].
  MotorLag(double time_constant, double step) noexcept;

  // The rotors turn at these Omega_i^2 [rad^2/s^2] (negative entries count as 0).
  void reset(const double (&w)[4]) noexcept;
  // One step of h with the commanded Omega_c,i^2 held: the rotor speeds move on, and mean_w
  // receives the mean of Omega_i^2 over the step (the plant's input for it).
  void step(const double (&command_w)[4], double (&mean_w)[4]) noexcept;

  // Omega_i [rad/s] now.
  const double* speed() const noexcept { return speed_; }
  bool active() const noexcept { return active_; }

 private:
  bool active_;
  double decay_;       // e^(-h/T_m)
  double cross_;       // 2 (T_m/h)(1 - e^(-h/T_m))
  double square_;      // (T_m/(2h))(1 - e^(-2h/T_m))
  double speed_[4] = {0, 0, 0, 0};
};

}  // namespace rotorforge::model
