// The generated headers never emit a non-finite command either: the float and the double
// header of hostile_generated.yaml, generated at build time by `rotorforge generate`, driven
// with the hostile samples of hostile_values.hpp and checked by command_properties.hpp. A
// runtime Controller<T> configured from the same spec flies alongside: it supplies v6 for
// the clamp check, and the generated command must equal its command bit for bit (the header
// is the runtime code with the design's numbers baked in).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "design/common/config_cast.hpp"
#include "design/spec/spec.hpp"
#include "hostile_double.hpp"
#include "hostile_float.hpp"
#include "tests/reliability/command_properties.hpp"
#include "tests/reliability/hostile_values.hpp"

#ifndef ROTORFORGE_PROPERTY_SAMPLES
#define ROTORFORGE_PROPERTY_SAMPLES 1000000
#endif

namespace rotorforge::testing {
namespace {

// The generated header's types are its own (NS::detail); copy the command across field by field.
template <class T, class GenCommand>
Command<T> from_generated(const GenCommand& g) {
  Command<T> c{};
  for (int i = 0; i < 4; ++i) {
    c.u[i] = g.u[i];
    c.rotor_speed_squared[i] = g.rotor_speed_squared[i];
  }
  c.status = g.status;
  return c;
}

template <class GenController, class GenReference, class T>
void fly_generated(const char* name, long samples, std::uint64_t seed) {
  // The sliding-mode law, as `rotorforge generate SPEC` designs it.
  const spec::Spec s = spec::load_spec(ROTORFORGE_HOSTILE_SPEC);
  const ControllerConfig<T> config = config_cast<T>(s.controller_config(AttitudeLaw::kSlidingMode, false));
  GenController generated;
  Controller<T> twin(config);
  Command<T> safe{{T(0), T(0), T(0), config.vehicle.gravity}, {}, kStatusNonFiniteInput};
  T requested[4];
  if (Mixer<T>(config.vehicle, config.max_rotor_speed).to_rotor_speeds_squared(safe.u, requested, safe.rotor_speed_squared))
    safe.status |= kStatusRotorSaturated;
  const T max_sq = config.max_rotor_speed * config.max_rotor_speed;
  HostileValues<T> gen(seed);
  PropertyCounts n;
  for (long i = 0; i < samples; ++i) {
    if (i % 4096 == 0) {
      generated.reset();
      twin.reset();
    }
    const HostileSample<T> h = gen.next();
    generated.set_thrust_fault_estimate(h.fault_estimate);
    twin.set_thrust_fault_estimate(h.fault_estimate);
    const Command<T> c = from_generated<T>(generated.update(h.x, reference_cast<GenReference>(h.r)));
    const Command<T> t = twin.update(h.x, h.r);
    std::string why = check_command(h, c, safe, max_sq, config.min_vertical_acceleration, twin.diagnostics(), n);
    if (why.empty() && !same_command(c, t)) why = "differs from the runtime controller of the same design";
    if (!why.empty()) {
      ADD_FAILURE() << name << ", sample " << i << ": " << why << "\n  " << describe(h, c);
      return;
    }
  }
  EXPECT_EQ(n.samples, samples);
  EXPECT_GT(n.non_finite_input, samples / 10);
  EXPECT_GT(n.singular, samples / 100);
  EXPECT_GT(n.v6_not_positive, samples / 100);
  EXPECT_GT(n.saturated, samples / 100);
}

TEST(GeneratedCommandFiniteness, DoubleHeader) {
  fly_generated<hostile_double::Controller, hostile_double::Reference, double>(
      "hostile_double.hpp", ROTORFORGE_PROPERTY_SAMPLES / 2, 7);
}

TEST(GeneratedCommandFiniteness, FloatHeader) {
  fly_generated<hostile_float::Controller, hostile_float::Reference, float>(
      "hostile_float.hpp", ROTORFORGE_PROPERTY_SAMPLES / 2, 8);
}

}  // namespace
}  // namespace rotorforge::testing
