// The batched engine (design/sim/batch_simulator.hpp) against the scalar one: every lane's
// metrics equal simulate()'s to the last bit, because both run the same per-lane code and the
// plant's equations are one template whose simd lanes round as doubles do (no tolerance is
// needed, so none is allowed: a tolerance would hide a second model creeping in). Metrics are
// compared through their JSON, whose numbers print with every digit that tells them apart.
#include <gtest/gtest.h>

#include <cmath>

#include "design/runs/run_batch.hpp"
#include "design/sim/batch_plant.hpp"
#include "design/sim/metrics_json.hpp"
#include "design/spec/spec.hpp"
#include "verify_test_spec.hpp"

namespace rotorforge::verify {
namespace {

spec::Spec batch_test_spec() {
  return spec::load_spec_text(testing::short_campaign_spec(testing::kMixedCampaign), "batch.yaml");
}

// Lane l: paper-I with its own mass, inertia, drag, rotors, wind, gusts, sensor noise, start
// and rotor lag; `diverging` lanes start tumbling and must leave the batch early.
std::vector<sim::Scenario> batch_lanes(const spec::Spec& s, int n, int diverging, std::vector<runs::RunOptions>& opts) {
  std::vector<sim::Scenario> out;
  opts.clear();
  for (int l = 0; l < n; ++l) {
    sim::Scenario sc = *sim::find_scenario(s.scenarios, "paper-I");
    sc.mass_scale = 0.9 + 0.05 * l;
    sc.inertia_scale = {1.0 + 0.1 * l, 0.8 + 0.05 * l, 1.2};
    sc.drag_scale = 1.0 + 0.2 * l;
    sc.rotor_effectiveness[l % 4] = 0.97;
    sc.wind.mean = {0.5 * l, -0.3, 0.0};
    sc.wind.gust_intensity = 0.4;
    sc.wind.seed = 11;
    sc.wind.draw = static_cast<std::uint64_t>(l);
    sc.sensor_noise.angle = 1e-3;
    sc.sensor_noise.position = 2e-3;
    sc.sensor_noise.seed = 11;
    sc.sensor_noise.draw = static_cast<std::uint64_t>(l);
    sc.initial_state[kX] = 0.1 * l;
    if (l == diverging) {
      sc.initial_state[kPhi] = 1.4;
      sc.initial_state[kDPhi] = 40.0;
    }
    out.push_back(sc);
    runs::RunOptions o;
    o.record_trace = false;
    o.motor_time_constant = 0.004 * l;
    opts.push_back(o);
  }
  return out;
}

std::string scalar_metrics(const spec::Spec& s, const sim::Scenario& sc, const runs::RunOptions& o) {
  return sim::to_json(runs::run_scenario(s, sc, o).metrics).dump();
}

TEST(BatchEngine, EachLaneFliesTheScalarRunToTheLastBit) {
  const spec::Spec s = batch_test_spec();
  for (model::PlantModel plant : {model::PlantModel::kDesign, model::PlantModel::kRigidBody}) {
    // A full batch with one tumbling lane, and a partial one (a campaign's last batch).
    for (int n : {sim::kBatchLanes, sim::kBatchLanes - 1}) {
      std::vector<runs::RunOptions> opts;
      const std::vector<sim::Scenario> lanes = batch_lanes(s, n, 1, opts);
      for (runs::RunOptions& o : opts) o.plant = plant;
      const std::vector<sim::Metrics> batch = runs::run_scenario_batch(s, lanes, opts);
      ASSERT_EQ(batch.size(), lanes.size());
      for (int l = 0; l < n; ++l) {
        SCOPED_TRACE("plant " + std::string(model::to_string(plant)) + ", lane " + std::to_string(l));
        EXPECT_EQ(batch[l].divergence.diverged, l == 1);
        EXPECT_EQ(sim::to_json(batch[l]).dump(), scalar_metrics(s, lanes[l], opts[l]));
      }
    }
  }
}

TEST(BatchEngine, ALanesNumbersDoNotDependOnItsNeighboursOrItsLane) {
  const spec::Spec s = batch_test_spec();
  std::vector<runs::RunOptions> opts;
  std::vector<sim::Scenario> lanes = batch_lanes(s, sim::kBatchLanes, 0, opts);
  const std::string first = sim::to_json(runs::run_scenario_batch(s, lanes, opts)[2]).dump();
  // Lane 2's run alone, and moved to lane 0 among other neighbours.
  EXPECT_EQ(sim::to_json(runs::run_scenario_batch(s, {lanes[2]}, {opts[2]})[0]).dump(), first);
  std::swap(lanes[0], lanes[2]);
  std::swap(opts[0], opts[2]);
  lanes[3].initial_state[kPsi] = 1e4;  // a neighbour whose yaw needs another argument reduction
  EXPECT_EQ(sim::to_json(runs::run_scenario_batch(s, lanes, opts)[0]).dump(), first);
}

TEST(BatchEngine, BothSimdWidthsStepEachLaneAsTheScalarPlantDoes) {
  // Lanes with their own vehicle, state and rotors, one lane empty; AVX2's one group of 4
  // (when the CPU has it) and the default target's two groups of 2 against rk4_step.
  for (model::PlantModel m : {model::PlantModel::kDesign, model::PlantModel::kRigidBody}) {
    std::vector<model::Plant> plants;
    std::array<model::PlantInput, sim::kBatchLanes> in{};
    std::array<model::State, sim::kBatchLanes> x0{};
    for (int l = 0; l < sim::kBatchLanes; ++l) {
      VehicleParams<double> v = paper_vehicle<double>();
      v.mass *= 1.0 + 0.03 * l;
      v.inertia[l % 3] *= 1.2;
      plants.emplace_back(v, m);
      for (int i = 0; i < 4; ++i) in[l].rotor_speed_squared[i] = 1.7e6 * (1.0 + 0.02 * (i + l));
      in[l].acceleration_disturbance[l % 6] = 0.3;
      in[l].thrust_fault = -0.1 * l;
      for (int i = 0; i < kStateSize; ++i) x0[l][i] = 0.05 * std::sin(1.0 + i + 3.0 * l);
      x0[l][kPsi] = 2.0 + l;  // past pi/4: the reduction at work
    }
    // Ideal rotors pass on a request below zero; varpi counts it (and a zero) as no speed.
    in[1].rotor_speed_squared[2] = -2.0e5;
    in[3].rotor_speed_squared[0] = 0.0;
    const std::array<const model::Plant*, sim::kBatchLanes> lanes = {&plants[0], &plants[1], nullptr, &plants[3]};
    std::array<const model::PlantInput*, sim::kBatchLanes> inputs{};
    for (int l = 0; l < sim::kBatchLanes; ++l) inputs[l] = &in[l];
    for (auto isa : {sim::BatchPlant::Isa::kBest, sim::BatchPlant::Isa::kBaseline}) {
      const sim::BatchPlant plant(lanes, isa);
      std::array<model::State, sim::kBatchLanes> x = x0, expected = x0;
      const std::array<model::State*, sim::kBatchLanes> flying = {&x[0], &x[1], nullptr, &x[3]};
      for (int k = 0; k < 500; ++k) {
        plant.step(inputs, 1e-3, flying);
        for (int l : {0, 1, 3}) sim::rk4_step(plants[l], in[l], 1e-3, expected[l]);
      }
      SCOPED_TRACE(std::string(model::to_string(m)) + (plant.uses_avx2() ? ", AVX2" : ", baseline"));
      for (int l : {0, 1, 3}) EXPECT_EQ(x[l], expected[l]) << "lane " << l;
      EXPECT_EQ(x[2], x0[2]);  // the empty lane kept what it had
      EXPECT_NE(x[0], x0[0]);
    }
  }
}

TEST(BatchEngine, LanesThatCannotShareOneTimeLoopAreRefused) {
  const spec::Spec s = batch_test_spec();
  std::vector<runs::RunOptions> opts;
  std::vector<sim::Scenario> lanes = batch_lanes(s, 2, -1, opts);
  lanes[1].duration = 2.0;
  EXPECT_THROW(runs::run_scenario_batch(s, lanes, opts), std::invalid_argument);
  lanes[1].duration = lanes[0].duration;
  opts[1].plant = model::PlantModel::kRigidBody;
  EXPECT_THROW(runs::run_scenario_batch(s, lanes, opts), std::invalid_argument);
}

}  // namespace
}  // namespace rotorforge::verify
