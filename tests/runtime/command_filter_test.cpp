// The second-order command filter: exact ZOH discretisation, DC gain 1, consistent
// derivative outputs, stability over the configurable range, no start-up transient.
#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <complex>

#include "runtime/command_filter.hpp"

namespace rotorforge {
namespace {

// The configurable range the tests sweep: wn [rad/s], zeta, h [s].
const double kFrequencies[] = {0.5, 2.0, 20.0, 100.0, 300.0};
const double kDampings[] = {0.1, 0.5, 0.999999, 1.0, 1.000001, 1.5, 5.0};
const double kPeriods[] = {1e-4, 1e-3, 1e-2, 2e-2};

// Calls check(wn, zeta, h, filter) for every configuration of the swept range.
template <class Check>
void for_each_configuration(Check check) {
  for (double wn : kFrequencies) {
    for (double zeta : kDampings) {
      for (double h : kPeriods) check(wn, zeta, h, CommandFilter<double>(wn, zeta, h));
    }
  }
}

TEST(CommandFilter, TransitionMatrixIsTheExactMatrixExponential) {
  // GIVEN the closed-form exp(A h) for under-, critically and over-damped filters
  // WHEN compared with Eigen's general matrix exponential of A h
  // THEN every entry agrees to round-off
  for_each_configuration([](double wn, double zeta, double h, const CommandFilter<double>& f) {
    Eigen::Matrix2d a;
    a << 0.0, 1.0, -wn * wn, -2.0 * zeta * wn;
    const Eigen::Matrix2d ad = (a * h).exp();
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        const double scale = std::fmax(1.0, std::fabs(ad(i, j)));
        EXPECT_NEAR(f.transition(i, j), ad(i, j), 1e-10 * scale)
            << "wn=" << wn << " zeta=" << zeta << " h=" << h << " (" << i << "," << j << ")";
      }
    }
  });
}

TEST(CommandFilter, StableOverTheConfigurableRange) {
  // GIVEN any wn, zeta > 0 and h in the swept range
  // WHEN the eigenvalues of the discrete transition matrix are computed
  // THEN they lie strictly inside the unit circle
  for_each_configuration([](double wn, double zeta, double h, const CommandFilter<double>& f) {
    Eigen::Matrix2d ad;
    ad << f.transition(0, 0), f.transition(0, 1), f.transition(1, 0), f.transition(1, 1);
    const Eigen::Vector2cd ev = ad.eigenvalues();
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT(std::abs(ev(i)), 1.0) << "wn=" << wn << " zeta=" << zeta << " h=" << h;
    }
  });
}

TEST(CommandFilter, DcGainIsOne) {
  // GIVEN a filter started at 0 WHEN a constant 0.7 is held for 20 s
  // THEN the output settles at 0.7 with zero rate and acceleration
  for (double zeta : {0.3, 1.0, 2.0}) {
    CommandFilter<double> f(10.0, zeta, 1e-3);
    f.update(0.0);
    FilteredCommand<double> y{};
    for (int k = 0; k < 20000; ++k) y = f.update(0.7);
    EXPECT_NEAR(y.value, 0.7, 1e-9) << zeta;
    EXPECT_NEAR(y.rate, 0.0, 1e-8) << zeta;
    EXPECT_NEAR(y.acceleration, 0.0, 1e-6) << zeta;
  }
}

TEST(CommandFilter, DerivativeOutputsMatchFiniteDifferencesOfTheOutput) {
  // GIVEN a filter driven by a step followed by a sine
  // WHEN the change of its value (and rate) over each sample is compared with the trapezoid
  // of its rate (and acceleration) outputs at both ends of the sample
  // THEN they agree to the trapezoid's O(h^2) error: the outputs are derivatives of each
  // other. The input is held over the sample, so the acceleration at the end of sample k
  // is the next output minus wn^2 (u_{k+1} - u_k).
  const double h = 1e-3, wn = 15.0;
  for (double zeta : {0.4, 1.0, 1.8}) {
    CommandFilter<double> f(wn, zeta, h);
    const int n = 4000;
    static double u[4000];
    static FilteredCommand<double> y[4000];
    for (int k = 0; k < n; ++k) {
      u[k] = k < 10 ? 0.0 : 0.3 + 0.2 * std::sin(2.0 * k * h);
      y[k] = f.update(u[k]);
    }
    double worst_rate = 0.0, worst_acc = 0.0, max_rate = 0.0, max_acc = 0.0;
    for (int k = 0; k + 1 < n; ++k) {
      const double acc_end = y[k + 1].acceleration - wn * wn * (u[k + 1] - u[k]);
      const double dvalue = (y[k + 1].value - y[k].value) / h;
      const double drate = (y[k + 1].rate - y[k].rate) / h;
      worst_rate = std::fmax(worst_rate, std::fabs(dvalue - 0.5 * (y[k].rate + y[k + 1].rate)));
      worst_acc = std::fmax(worst_acc, std::fabs(drate - 0.5 * (y[k].acceleration + acc_end)));
      max_rate = std::fmax(max_rate, std::fabs(y[k].rate));
      max_acc = std::fmax(std::fmax(max_acc, std::fabs(y[k].acceleration)), std::fabs(acc_end));
    }
    // The trapezoid rule over one sample errs by at most h^2/12 max|f''|. Within a sample
    // the input is constant, so y''' = -wn^2 y' - 2 zeta wn y'' and
    // y'''' = -wn^2 y'' - 2 zeta wn y'''; bound them by the observed peaks. An output one
    // sample out of step would err by h |y''| ~ 0.07 instead (bounds here: 2e-4 and 2e-2).
    const double jerk = wn * wn * max_rate + 2.0 * zeta * wn * max_acc;
    const double snap = wn * wn * max_acc + 2.0 * zeta * wn * jerk;
    EXPECT_LE(worst_rate, h * h / 12.0 * jerk) << zeta;
    EXPECT_LE(worst_acc, h * h / 12.0 * snap) << zeta;
    EXPECT_GT(max_acc, 50.0);  // the step did excite the filter
  }
}

TEST(CommandFilter, FirstUpdateAfterResetStartsAtTheInput) {
  // GIVEN a filter that has been tracking something else
  CommandFilter<double> f(20.0, 1.0, 1e-3);
  for (int k = 0; k < 100; ++k) f.update(1.0);
  // WHEN it is reset and fed 0.4
  f.reset();
  const FilteredCommand<double> y = f.update(0.4);
  // THEN it starts at 0.4 at rest: no transient from zero or from the old state
  EXPECT_EQ(y.value, 0.4);
  EXPECT_EQ(y.rate, 0.0);
  EXPECT_EQ(y.acceleration, 0.0);
  const FilteredCommand<double> y2 = f.update(0.4);
  EXPECT_NEAR(y2.value, 0.4, 1e-15);
}

TEST(CommandFilter, AccelerationRespondsToTheInputAtOnce) {
  // GIVEN a filter at rest at 0 WHEN the input steps to 1 THEN the returned acceleration is
  // wn^2 in that very step (the outputs are the continuous filter at t_k)
  CommandFilter<double> f(10.0, 0.7, 1e-3);
  f.update(0.0);
  const FilteredCommand<double> y = f.update(1.0);
  EXPECT_EQ(y.value, 0.0);
  EXPECT_DOUBLE_EQ(y.acceleration, 100.0);
}

TEST(CommandFilter, InvalidConfigurationPassesThrough) {
  // GIVEN a non-positive natural frequency WHEN updated THEN value = input, derivatives 0
  CommandFilter<double> f(0.0, 1.0, 1e-3);
  f.update(0.1);
  const FilteredCommand<double> y = f.update(0.5);
  EXPECT_EQ(y.value, 0.5);
  EXPECT_EQ(y.rate, 0.0);
  EXPECT_EQ(y.acceleration, 0.0);
}

TEST(CommandFilter, FloatTracksDouble) {
  CommandFilter<double> fd(20.0, 1.0, 1e-3);
  CommandFilter<float> ff(20.0f, 1.0f, 1e-3f);
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double u = k < 5 ? 0.0 : 0.5 * std::sin(1e-3 * k);
    const FilteredCommand<double> a = fd.update(u);
    const FilteredCommand<float> b = ff.update(static_cast<float>(u));
    worst = std::fmax(worst, std::fabs(a.value - static_cast<double>(b.value)));
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace rotorforge
