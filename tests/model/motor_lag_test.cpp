// The rotors' first-order lag (design/model/motor_lag.hpp): exact over a held step, for the
// speed and for the mean Omega^2 the plant receives; and the simulator flies it.
#include <gtest/gtest.h>

#include <cmath>

#include "design/model/motor_lag.hpp"
#include "design/sim/simulator.hpp"

namespace rotorforge::model {
namespace {

TEST(MotorLag, SpeedFollowsTheExponentialWhateverTheStep) {
  for (double h : {1e-4, 1e-3, 0.02}) {
    // GIVEN rotors at 500 rad/s commanded to 800 rad/s with T_m = 20 ms
    MotorLag lag(0.02, h);
    const double w0[4] = {500.0 * 500.0, 500.0 * 500.0, 0.0, 800.0 * 800.0};
    lag.reset(w0);
    const double cmd[4] = {800.0 * 800.0, 800.0 * 800.0, 800.0 * 800.0, 800.0 * 800.0};
    double mean[4];
    const int n = static_cast<int>(std::lround(0.05 / h));
    for (int k = 0; k < n; ++k) lag.step(cmd, mean);
    // THEN after 50 ms the speed is the first-order response, exactly
    const double t = n * h;
    EXPECT_NEAR(lag.speed()[0], 800.0 - 300.0 * std::exp(-t / 0.02), 1e-9) << "h = " << h;
    EXPECT_NEAR(lag.speed()[2], 800.0 - 800.0 * std::exp(-t / 0.02), 1e-9);
    EXPECT_DOUBLE_EQ(lag.speed()[3], 800.0);  // already there: stays
  }
}

TEST(MotorLag, MeanSquaredSpeedIsTheIntegralOverTheStep) {
  // GIVEN a step of h = T_m (a coarse step, where a sample of Omega^2 would be far off)
  const double T = 0.01, h = 0.01;
  MotorLag lag(T, h);
  const double w0[4] = {1e5, 4e5, 9e5, 0};
  lag.reset(w0);
  const double cmd[4] = {9e5, 1e5, 9e5, 2.5e5};
  double mean[4];
  lag.step(cmd, mean);
  for (int i = 0; i < 4; ++i) {
    // THEN the mean equals a fine quadrature of (Omega_c + d e^(-t/T))^2
    const double c = std::sqrt(cmd[i]), d = std::sqrt(w0[i]) - c;
    const int m = 20000;
    double sum = 0;
    for (int j = 0; j < m; ++j) {
      const double t = (j + 0.5) * h / m;
      const double o = c + d * std::exp(-t / T);
      sum += o * o;
    }
    EXPECT_NEAR(mean[i], sum / m, 1e-6 * cmd[i] + 1e-6) << "rotor " << i + 1;
  }
}

TEST(MotorLag, NoTimeConstantPassesTheCommandThrough) {
  MotorLag lag(0.0, 1e-3);
  EXPECT_FALSE(lag.active());
  const double cmd[4] = {1.0, 4.0, 9.0, -1.0};
  double mean[4];
  lag.step(cmd, mean);
  EXPECT_EQ(mean[0], 1.0);
  EXPECT_EQ(mean[2], 9.0);
  EXPECT_EQ(mean[3], 0.0);
  EXPECT_EQ(lag.speed()[1], 2.0);
}

// A constant hover command, then 10 % more on every rotor from t = 1 s: with the lag the
// rotors' Omega^2 in the trace reach the new command only after a few time constants.
class StepCommand {
 public:
  Command<double> update(const double (&)[12], const Reference<double>&) {
    ++calls_;
    const double w = (calls_ > 1000 ? 1.1 : 1.0) * hover_;
    return Command<double>{{0, 0, 0, 9.81}, {w, w, w, w}, 0u};
  }

 private:
  double hover_ = 2.0 * 9.81 / (4 * 2.98e-6);
  long calls_ = 0;
};

TEST(MotorLag, SimulatorFliesTheLaggedRotors) {
  sim::Scenario sc;
  sc.name = "step";
  sc.duration = 1.2;
  sc.reference.kind = sim::ReferenceSpec::Kind::kHover;
  sim::SimulationOptions o;
  o.ideal_actuators = false;
  o.trace_period = 1e-3;
  o.motor_time_constant = 0.03;
  StepCommand ctrl;
  const sim::SimulationResult r = sim::simulate(sc, paper_vehicle<double>(), ctrl, o);
  const int c = r.trace.column("rotor_speed_squared_1");
  ASSERT_GE(c, 0);
  const std::size_t col = static_cast<std::size_t>(c);
  const double hover = 2.0 * 9.81 / (4 * 2.98e-6);
  // 30 ms after the step the rotor has covered 1 - 1/e of the way in speed.
  const double w = r.trace.at(1030, col);
  const double o0 = std::sqrt(hover), o1 = std::sqrt(1.1 * hover);
  EXPECT_NEAR(std::sqrt(w), o1 - (o1 - o0) * std::exp(-1.0), 1e-6 * o1);
  // Before the step the vehicle hovers: the rotors started at the first command.
  EXPECT_NEAR(r.trace.at(999, col), hover, 1e-6 * hover);
}

}  // namespace
}  // namespace rotorforge::model
