// The complete controller flies the paper's Section V reference {cos t, sin t, 0.5 t,
// sin 0.5t} on the test plant (eq. (9) corrected, U applied as computed, as in the paper).
//
// The bound. Once the surfaces are reached the attitude follows the *filtered* desired
// angles exactly, so what remains is the command filter's lag. For a slowly varying input
// the filter wn^2/(s^2 + 2 zeta wn s + wn^2) errs by about (2 zeta / wn) d/dt of it. The
// desired tilt is the horizontal demand, |v_h| ~ 1 m/s^2 (the circle's centripetal
// acceleration), seen in the yawing frame where it turns at 1 - psi_r' = 1 - 0.5 cos(0.5 t)
// rad/s, RMS sqrt(1 + 1/8). The resulting acceleration error delta drives the position
// error through z'' + (rho1 + rho2) z' + (1 + rho1 rho2) z = delta (from (23)-(26)) at
// about 1 rad/s. So
//   RMS error ~ (2 zeta / wn) sqrt(9/8) |G(i)|,  G(s) = 1 / (s^2 + (rho1 + rho2) s + 1 + rho1 rho2).
// With the default gains (wn = 20, zeta = 1, rho = 2) that is 1.9 cm. The tests allow 1.5
// times the estimate for what the estimate leaves out (the feedback part of v_h, the tilt
// nonlinearity, the sampling).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "tests/runtime/closed_loop.hpp"

namespace rotorforge {
namespace {

using testing::Actuation;
using testing::TrackingResult;
using testing::fly_paper_reference;
using testing::paper_config;

double lag_error_estimate(const ControllerGains<double>& g) {
  return testing::lag_error_estimate(g, g.filter_frequency);
}

void report(const char* what, const TrackingResult& r, double bound) {
  std::cout << "[ measured ] " << what << ": rms_position_error=" << r.rms_position_error
            << " m (bound " << bound << "), max=" << r.max_position_error
            << " m, rms_yaw_error=" << r.rms_yaw_error
            << " rad, saturated_fraction=" << r.saturated_fraction << "\n";
}

TEST(ControllerTracking, SlidingModeWithSignSwitchTracksThePaperReference) {
  // GIVEN Table 1 case 1, the default gains and the printed sign switch, from hover at the
  // origin (1 m from the reference's start)
  const ControllerConfig<double> config = paper_config<double>();
  const double bound = 1.5 * lag_error_estimate(config.gains);
  // WHEN flown for 20 s at 1 kHz
  const TrackingResult r = fly_paper_reference(config, Actuation::kInputs);
  report("bsmc sign, h=1ms", r, bound);
  // THEN the RMS position error over [5, 20] s is below the lag bound, yaw is tracked
  ASSERT_TRUE(r.finite);
  EXPECT_LT(r.rms_position_error, bound);
  EXPECT_LT(r.max_position_error, 2.0 * bound);
  EXPECT_LT(r.rms_yaw_error, 0.01);
}

TEST(ControllerTracking, BoundaryLayerSwitchingTracksAndAsksLessOfTheRotors) {
  // GIVEN the same flight with sign, saturation and tanh switching
  ControllerConfig<double> config = paper_config<double>();
  const double bound = 1.5 * lag_error_estimate(config.gains);
  const TrackingResult sign = fly_paper_reference(config, Actuation::kInputs);
  config.switching = Switching::kSaturation;
  const TrackingResult sat = fly_paper_reference(config, Actuation::kInputs);
  config.switching = Switching::kTanh;
  const TrackingResult tanh = fly_paper_reference(config, Actuation::kInputs);
  report("bsmc saturation", sat, bound);
  report("bsmc tanh", tanh, bound);
  // THEN both track within the bound, and without the sign chatter far fewer samples ask
  // for a negative squared rotor speed (ERRATA "Physical consistency")
  EXPECT_LT(sat.rms_position_error, bound);
  EXPECT_LT(tanh.rms_position_error, bound);
  EXPECT_LT(sat.saturated_fraction, 0.5 * sign.saturated_fraction);
  EXPECT_LT(tanh.saturated_fraction, 0.5 * sign.saturated_fraction);
}

TEST(ControllerTracking, StandardBacksteppingTracksTheNominalPlant) {
  // GIVEN the comparison law (no switching term) on the nominal plant
  ControllerConfig<double> config = paper_config<double>();
  config.law = AttitudeLaw::kBackstepping;
  const double bound = 1.5 * lag_error_estimate(config.gains);
  const TrackingResult r = fly_paper_reference(config, Actuation::kInputs);
  report("backstepping", r, bound);
  // THEN it tracks as well (the paper's Fig. 3: both work in the normal case)
  ASSERT_TRUE(r.finite);
  EXPECT_LT(r.rms_position_error, bound);
}

TEST(ControllerTracking, FloatControllerTracksLikeDouble) {
  // GIVEN the controller in single precision (the plant stays double)
  const ControllerConfig<float> config = paper_config<float>();
  const double bound = 1.5 * lag_error_estimate(paper_config<double>().gains);
  const TrackingResult r = fly_paper_reference(config, Actuation::kInputs);
  report("bsmc sign, float", r, bound);
  ASSERT_TRUE(r.finite);
  EXPECT_LT(r.rms_position_error, bound);
}

TEST(ControllerTracking, TenMillisecondSampling) {
  // GIVEN a 100 Hz controller (the scenario III noise sample time)
  const ControllerConfig<double> config = paper_config<double>(0.01);
  const double bound = 1.5 * lag_error_estimate(config.gains);
  const TrackingResult r = fly_paper_reference(config, Actuation::kInputs);
  report("bsmc sign, h=10ms", r, bound);
  EXPECT_LT(r.rms_position_error, bound);
}

TEST(ControllerTracking, ControlFilterSmoothsTheSignChatter) {
  // GIVEN the paper's 8/(s+8) on U1..U3 (Fig. 5(b)-(d))
  ControllerConfig<double> config = paper_config<double>();
  const double bound = 1.5 * lag_error_estimate(config.gains);
  const TrackingResult plain = fly_paper_reference(config, Actuation::kInputs);
  config.control_filter = true;
  const TrackingResult filtered = fly_paper_reference(config, Actuation::kInputs);
  report("bsmc sign, control filter", filtered, bound);
  // THEN it still tracks within the bound, and averaging the sign switch's chatter asks
  // for a negative squared rotor speed in far fewer samples
  ASSERT_TRUE(filtered.finite);
  EXPECT_LT(filtered.rms_position_error, bound);
  EXPECT_LT(filtered.saturated_fraction, 0.5 * plain.saturated_fraction);
}

}  // namespace
}  // namespace rotorforge
