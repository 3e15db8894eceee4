// The runtime never emits a non-finite command: Controller<double> and Controller<float>
// driven with millions of hostile states, references and fault estimates in total
// (hostile_values.hpp), under every switching function, both attitude laws, with and
// without the control filter and rotor limits, checked by command_properties.hpp.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "runtime/controller.hpp"
#include "tests/reliability/command_properties.hpp"
#include "tests/reliability/hostile_values.hpp"

#ifndef ROTORFORGE_PROPERTY_SAMPLES
#define ROTORFORGE_PROPERTY_SAMPLES 1000000
#endif

namespace rotorforge::testing {
namespace {

struct Variant {
  const char* name;
  Switching switching;
  AttitudeLaw law;
  bool control_filter;
  double max_rotor_speed;  // 0: none
  double max_tilt;
  double min_vertical_acceleration;
};

// Hover needs about 1283 rad/s on Table 1 case 1, so 1000 rad/s saturates even the safe command.
const Variant kVariants[] = {
    {"sign_smc_unlimited", Switching::kSign, AttitudeLaw::kSlidingMode, false, 0.0, 1.2, 0.981},
    {"saturation_smc_filtered_1900", Switching::kSaturation, AttitudeLaw::kSlidingMode, true, 1900.0, 1.2, 0.981},
    {"tanh_backstepping_1000", Switching::kTanh, AttitudeLaw::kBackstepping, false, 1000.0, 0.3, 5.0},
    {"saturation_smc_tight", Switching::kSaturation, AttitudeLaw::kSlidingMode, true, 1500.0, 0.1, 0.01},
};

template <class T>
ControllerConfig<T> config_for(const Variant& v) {
  ControllerConfig<T> c{};
  c.vehicle = paper_vehicle<T>();
  c.gains = default_gains<T>();
  c.switching = v.switching;
  c.law = v.law;
  c.control_filter = v.control_filter;
  c.sample_period = T(0.001);
  c.max_rotor_speed = v.max_rotor_speed > 0 ? T(v.max_rotor_speed) : std::numeric_limits<T>::infinity();
  c.max_tilt = T(v.max_tilt);
  c.min_vertical_acceleration = T(v.min_vertical_acceleration);
  return c;
}

// The safe command as ARCHITECTURE.md defines it, built from the configuration alone.
template <class T>
Command<T> expected_safe_command(const ControllerConfig<T>& c) {
  Command<T> safe{{T(0), T(0), T(0), c.vehicle.gravity}, {}, kStatusNonFiniteInput};
  T requested[4];
  const Mixer<T> mixer(c.vehicle, c.max_rotor_speed);
  if (mixer.to_rotor_speeds_squared(safe.u, requested, safe.rotor_speed_squared)) safe.status |= kStatusRotorSaturated;
  return safe;
}

template <class T>
PropertyCounts fly_hostile(const Variant& v, long samples, std::uint64_t seed) {
  const ControllerConfig<T> config = config_for<T>(v);
  Controller<T> ctrl(config);
  const Command<T> safe = expected_safe_command(config);
  const T max_sq = config.max_rotor_speed * config.max_rotor_speed;
  HostileValues<T> gen(seed);
  PropertyCounts n;
  for (long i = 0; i < samples; ++i) {
    if (i % 4096 == 0) ctrl.reset();  // filters restart now and then; otherwise their state carries over
    const HostileSample<T> s = gen.next();
    ctrl.set_thrust_fault_estimate(s.fault_estimate);
    const Command<T> c = ctrl.update(s.x, s.r);
    const std::string why = check_command(s, c, safe, max_sq, config.min_vertical_acceleration, ctrl.diagnostics(), n);
    if (!why.empty()) {
      ADD_FAILURE() << v.name << ", sample " << i << ": " << why << "\n  " << describe(s, c);
      break;
    }
  }
  return n;
}

template <class T>
void expect_every_case_reached(const PropertyCounts& n, long samples) {
  EXPECT_EQ(n.samples, samples);
  EXPECT_GT(n.non_finite_input, samples / 10);
  EXPECT_GT(n.singular, samples / 100);
  EXPECT_GT(n.exactly_half_pi, samples / 100);
  EXPECT_GT(n.v6_not_positive, samples / 100);
  EXPECT_GT(n.saturated, samples / 100);
  EXPECT_GT(n.overflow_fallback, 0);
  EXPECT_GT(n.subnormal_input, 0);
}

template <class T>
class CommandFiniteness : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(CommandFiniteness, Scalars);

TYPED_TEST(CommandFiniteness, HostileInputsNeverGiveANonFiniteOrOutOfRangeCommand) {
  // GIVEN each controller variant and a stream of hostile samples
  const long per_variant = ROTORFORGE_PROPERTY_SAMPLES / static_cast<long>(std::size(kVariants));
  std::uint64_t seed = 20160801;
  for (const Variant& v : kVariants) {
    // WHEN every sample is flown THEN every command has the properties of command_properties.hpp
    const PropertyCounts n = fly_hostile<TypeParam>(v, per_variant, seed++);
    SCOPED_TRACE(v.name);
    std::printf("%s: %ld samples, %ld non-finite inputs, %ld overflow fallbacks, %ld singular (%ld at exactly pi/2), "
                "%ld with v6 <= 0, %ld saturated, %ld with a subnormal entry\n",
                v.name, n.samples, n.non_finite_input, n.overflow_fallback, n.singular, n.exactly_half_pi,
                n.v6_not_positive, n.saturated, n.subnormal_input);
    expect_every_case_reached<TypeParam>(n, per_variant);
    if (::testing::Test::HasFailure()) return;
  }
}

TYPED_TEST(CommandFiniteness, ASingleNonFiniteSampleLeavesNoTraceInLaterCommands) {
  // GIVEN a controller that has been flying (filters and varpi carry state)
  using T = TypeParam;
  const ControllerConfig<T> config = config_for<T>(kVariants[1]);
  Controller<T> flown(config), fresh(config);
  T x[12] = {};
  x[kPhi] = T(0.2);
  x[kDTheta] = T(-0.1);
  Reference<T> r{};
  r.position[0] = T(1);
  for (int k = 0; k < 100; ++k) flown.update(x, r);
  // WHEN one sample has a NaN state THEN it gets the safe command
  T bad[12] = {};
  bad[kDPhi] = std::numeric_limits<T>::quiet_NaN();
  EXPECT_TRUE(flown.update(bad, r).status & kStatusNonFiniteInput);
  // AND the next finite sample gets exactly the command of a fresh controller: the safe
  // command's equal rotor speeds give varpi = 0 and the filters restarted
  const Command<T> after = flown.update(x, r);
  const Command<T> first = fresh.update(x, r);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(after.u[i], first.u[i]) << i;
  EXPECT_EQ(after.status, first.status);
}

}  // namespace
}  // namespace rotorforge::testing
