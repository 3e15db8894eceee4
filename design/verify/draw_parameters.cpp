#include "design/verify/draw_parameters.hpp"

#include <cmath>

#include "design/sim/counter_rng.hpp"

namespace rotorforge::verify {

namespace {

using spec::Distribution;
using spec::VerificationParameter;

// Stream numbers beyond the parameters': sensor noise, gusts and the scenario's acceleration
// noise seed, each offset by the scenario's index.
constexpr std::uint64_t kSensorStream = 1000, kGustStream = 2000, kNoiseSeedStream = 3000;
constexpr double kTwoPi = 6.283185307179586476925286766559;

double sample(const Distribution& d, bool positive, sim::CounterStream& rng) {
  switch (d.kind) {
    case Distribution::Kind::kFixed: return d.value;
    case Distribution::Kind::kUniform: {
      // u01 is in (0, 1]; 1 - u is in [0, 1), so the draw lies in [min, max).
      const double u = 1.0 - rng.uniform();
      return d.min + (d.max - d.min) * u;
    }
    case Distribution::Kind::kNormal:
      for (;;) {
        const double x = d.mean + d.stddev * rng.normal();
        if (!positive || x > 0) return x;  // the loader asks mean > 6 stddev of a ratio
      }
    case Distribution::Kind::kTruncatedNormal:
      // Rejection keeps the exact shape; the loader asks for at least 0.1 % of the mass.
      for (;;) {
        const double x = d.mean + d.stddev * rng.normal();
        if (x >= d.min && x <= d.max) return x;
      }
  }
  return d.value;
}

}  // namespace

const std::array<const char*, DrawParameters::kSize>& DrawParameters::names() {
  static const std::array<const char*, kSize> n = {
      "mass_scale",         "inertia_scale_x",      "inertia_scale_y",      "inertia_scale_z",
      "drag_scale",         "rotor_effectiveness_1", "rotor_effectiveness_2", "rotor_effectiveness_3",
      "rotor_effectiveness_4", "motor_time_constant", "wind_x",              "wind_y",
      "gust_intensity",     "initial_x_offset",     "initial_y_offset",     "initial_z_offset",
      "initial_roll_offset", "initial_pitch_offset", "initial_yaw_offset"};
  return n;
}

std::array<double, DrawParameters::kSize> DrawParameters::to_array() const noexcept {
  return {mass_scale,          inertia_scale[0],       inertia_scale[1],       inertia_scale[2],
          drag_scale,          rotor_effectiveness[0], rotor_effectiveness[1], rotor_effectiveness[2],
          rotor_effectiveness[3], motor_time_constant, wind[0],                wind[1],
          gust_intensity,      initial_position[0],    initial_position[1],    initial_position[2],
          initial_attitude[0], initial_attitude[1],    initial_attitude[2]};
}

DrawParameters DrawParameters::from_array(const double* v) noexcept {
  DrawParameters p;
  p.mass_scale = v[0];
  for (int i = 0; i < 3; ++i) p.inertia_scale[i] = v[1 + i];
  p.drag_scale = v[4];
  for (int i = 0; i < 4; ++i) p.rotor_effectiveness[i] = v[5 + i];
  p.motor_time_constant = v[9];
  p.wind = {v[10], v[11]};
  p.gust_intensity = v[12];
  for (int i = 0; i < 3; ++i) p.initial_position[i] = v[13 + i];
  for (int i = 0; i < 3; ++i) p.initial_attitude[i] = v[16 + i];
  return p;
}

DrawParameters sample_parameters(const spec::VerificationSettings& v, std::uint64_t seed, std::uint64_t draw) {
  const auto& table = spec::verification_parameters();
  auto stream = [&](VerificationParameter p) { return sim::CounterStream(seed, draw, static_cast<std::uint64_t>(p)); };
  auto one = [&](VerificationParameter p, sim::CounterStream& rng) {
    return sample(v.parameter(p), table[static_cast<std::size_t>(p)].scale, rng);
  };
  DrawParameters d;
  {
    auto r = stream(VerificationParameter::kMass);
    d.mass_scale = one(VerificationParameter::kMass, r);
  }
  const VerificationParameter axes[3] = {VerificationParameter::kInertiaX, VerificationParameter::kInertiaY,
                                         VerificationParameter::kInertiaZ};
  for (int i = 0; i < 3; ++i) {
    auto r = stream(axes[i]);
    d.inertia_scale[i] = one(axes[i], r);
  }
  {
    auto r = stream(VerificationParameter::kDrag);
    d.drag_scale = one(VerificationParameter::kDrag, r);
  }
  {
    auto r = stream(VerificationParameter::kRotorEffectiveness);
    for (double& e : d.rotor_effectiveness) e = one(VerificationParameter::kRotorEffectiveness, r);
  }
  {
    auto r = stream(VerificationParameter::kMotorTimeConstant);
    d.motor_time_constant = one(VerificationParameter::kMotorTimeConstant, r);
  }
  {
    auto r = stream(VerificationParameter::kWindSpeed);
    const double speed = one(VerificationParameter::kWindSpeed, r);
    const double direction = kTwoPi * (1.0 - r.uniform());
    d.wind = {speed * std::cos(direction), speed * std::sin(direction)};
  }
  {
    auto r = stream(VerificationParameter::kGustIntensity);
    d.gust_intensity = std::fabs(one(VerificationParameter::kGustIntensity, r));
  }
  {
    auto r = stream(VerificationParameter::kInitialPosition);
    for (double& o : d.initial_position) o = one(VerificationParameter::kInitialPosition, r);
  }
  {
    auto r = stream(VerificationParameter::kInitialAttitude);
    for (double& o : d.initial_attitude) o = one(VerificationParameter::kInitialAttitude, r);
  }
  return d;
}

sim::Scenario perturbed_scenario(const sim::Scenario& base, const DrawParameters& p, const spec::VerificationSettings& v,
                                 std::uint64_t seed, std::uint64_t draw, std::size_t scenario_index) {
  sim::Scenario s = base;
  s.mass_scale *= p.mass_scale;
  for (int i = 0; i < 3; ++i) s.inertia_scale[i] *= p.inertia_scale[i];
  s.drag_scale *= p.drag_scale;
  for (int i = 0; i < 4; ++i) s.rotor_effectiveness[i] *= p.rotor_effectiveness[i];
  // Eq. (8) order: x at 6, y at 8, z at 10; roll, pitch, yaw at 0, 2, 4.
  for (int i = 0; i < 3; ++i) {
    s.initial_state[6 + 2 * i] += p.initial_position[i];
    s.initial_state[2 * i] += p.initial_attitude[i];
  }
  s.wind.mean = {s.wind.mean[0] + p.wind[0], s.wind.mean[1] + p.wind[1], s.wind.mean[2]};
  s.wind.gust_intensity = p.gust_intensity;
  s.wind.gust_time_constant = v.gust_time_constant;
  s.wind.seed = seed;
  s.wind.draw = draw;
  s.wind.stream = kGustStream + scenario_index;
  s.sensor_noise.angle = v.sensor_angle;
  s.sensor_noise.rate = v.sensor_rate;
  s.sensor_noise.position = v.sensor_position;
  s.sensor_noise.velocity = v.sensor_velocity;
  s.sensor_noise.seed = seed;
  s.sensor_noise.draw = draw;
  s.sensor_noise.stream = kSensorStream + scenario_index;
  // A scenario with acceleration noise (paper-III) gets a realisation of its own per draw.
  s.noise.seed = sim::CounterStream(seed, draw, kNoiseSeedStream + scenario_index).next_u64();
  return s;
}

}  // namespace rotorforge::verify
