// The spec loader: defaults, the built-in spec, and bad values rejected with the key's
// name and line.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "design/common/errors.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::spec {
namespace {

InputError load_error(const std::string& yaml) {
  try {
    load_spec_text(yaml, "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return InputError("", 0, "", "");
}

TEST(SpecLoader, EmptySpecIsAnErrorNamingTheVehicle) {
  const InputError e = load_error("");
  EXPECT_EQ(e.field(), "vehicle") << e.what();
  EXPECT_NE(std::string(e.what()).find("preset"), std::string::npos) << e.what();
}

TEST(SpecLoader, APresetAloneTakesTheTableDefaultsForTheRest) {
  const Spec s = load_spec_text("vehicle: {preset: paper}\n", "preset.yaml");
  EXPECT_DOUBLE_EQ(s.vehicle.mass, 2.0);
  EXPECT_DOUBLE_EQ(s.vehicle.inertia[2], 2.5);
  EXPECT_DOUBLE_EQ(s.vehicle.rotor_inertia, 3.357e-5);
  EXPECT_DOUBLE_EQ(s.simulation.step, 0.001);
  EXPECT_EQ(s.plant, model::PlantModel::kDesign);
  EXPECT_EQ(s.codegen.header, "rotorforge_generated.hpp");
  EXPECT_NE(sim::find_scenario(s.scenarios, "paper-III"), nullptr);
}

TEST(SpecLoader, BuiltinSpecIsTheShippedExampleFile) {
  std::ifstream f(std::string(ROTORFORGE_SOURCE_DIR) + "/examples/paper.yaml");
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_EQ(builtin_spec_text(), ss.str());
  const Spec s = load_spec("");
  EXPECT_EQ(s.file, kBuiltinSpecName);
  EXPECT_EQ(s.codegen.name_space, "paper_bsmc");
  EXPECT_TRUE(s.observer.IsMap());
}

TEST(SpecLoader, ReadsValuesAndScenarios) {
  const Spec s = load_spec_text(R"(
vehicle:
  preset: paper
  mass: 1.5
plant:
  model: rigid_body
scenarios:
  - name: heavy-hover
    duration: 4
    reference: {type: hover, point: [0, 0, 2]}
    mass_scale: 1.2
  - name: paper-II
    base: paper-II
    noise: {enabled: true}
)",
                                "s.yaml");
  EXPECT_DOUBLE_EQ(s.vehicle.mass, 1.5);
  EXPECT_EQ(s.plant, model::PlantModel::kRigidBody);
  const sim::Scenario* h = sim::find_scenario(s.scenarios, "heavy-hover");
  ASSERT_NE(h, nullptr);
  EXPECT_DOUBLE_EQ(h->duration, 4.0);
  EXPECT_EQ(h->reference.kind, sim::ReferenceSpec::Kind::kHover);
  EXPECT_DOUBLE_EQ(h->reference.point[2], 2.0);
  EXPECT_DOUBLE_EQ(h->mass_scale, 1.2);
  const sim::Scenario* p2 = sim::find_scenario(s.scenarios, "paper-II");
  ASSERT_NE(p2, nullptr);
  EXPECT_TRUE(p2->noise.enabled);
  EXPECT_DOUBLE_EQ(p2->inertia_scale[0], 0.75);  // kept from the base
}

struct BadCase {
  const char* yaml;
  int line;
  const char* field;
  const char* says;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.field; }

class BadSpec : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadSpec, IsRejectedNamingKeyAndLine) {
  const BadCase& c = GetParam();
  const InputError e = load_error(c.yaml);
  EXPECT_EQ(e.field(), c.field) << e.what();
  EXPECT_EQ(e.line(), c.line) << e.what();
  EXPECT_NE(std::string(e.what()).find(c.says), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Values, BadSpec,
    ::testing::Values(
        BadCase{"vehicle:\n  mass: 0\n", 2, "vehicle.mass", "must be positive"},
        BadCase{"vehicle:\n  mass: -2\n", 2, "vehicle.mass", "outside"},
        BadCase{"vehicle:\n  mass: .nan\n", 2, "vehicle.mass", "finite"},
        BadCase{"vehicle:\n  inertia: [1, 0, 1]\n", 2, "vehicle.inertia", "must be positive"},
        BadCase{"vehicle:\n  inertia: [1, 1]\n", 2, "vehicle.inertia", "expected 3 numbers"},
        BadCase{"vehicle:\n  mass: heavy\n", 2, "vehicle.mass", "expected a number"},
        BadCase{"vehicle: {preset: paper}\nsimulation:\n  step: 0\n", 3, "simulation.step", "must be positive"},
        BadCase{"vehicle: {preset: paper}\nsimulation:\n  duration: .inf\n", 3, "simulation.duration", "finite"},
        BadCase{"vehicle:\n  mas: 2\n", 2, "vehicle.mas", "did you mean `mass`"},
        BadCase{"vehicle: {preset: paper}\nvehicel:\n  mass: 2\n", 2, "vehicel", "did you mean `vehicle`"},
        BadCase{"vehicle: {preset: paper}\nplant:\n  model: rigid\n", 3, "plant.model", "not one of"},
        BadCase{"vehicle: {preset: paper}\ncontroller:\n  switching: sgn\n", 3, "controller.switching", "did you mean `sign`"},
        BadCase{"vehicle: [1, 2]\n", 1, "vehicle", "expected a block"},
        BadCase{"vehicle:\n  mass: [2\n", 3, "(syntax)", "malformed YAML"},
        BadCase{"vehicle: {preset: paper}\ncontroller:\n  sample_period: 0.0015\n", 3, "controller.sample_period", "multiple"},
        BadCase{"vehicle: {preset: paper}\ntuning:\n  budget: 0\n", 3, "tuning.budget", "outside"},
        BadCase{"vehicle: {preset: paper}\ntuning:\n  bounds:\n    c: [5, 1]\n", 4, "tuning.bounds.c", "inverted"},
        BadCase{"vehicle: {preset: paper}\ntuning:\n  scenarios: [paper-IV]\n", 3, "tuning.scenarios", "no scenario"},
        BadCase{"vehicle: {preset: paper}\nscenarios:\n  - duration: 3\n", 3, "scenarios[].name", "needs a `name`"},
        BadCase{"vehicle: {preset: paper}\nscenarios:\n  - name: a\n    base: nope\n", 4, "scenarios[].base", "no built-in"}));

TEST(SpecLoader, UnreadableFileIsAnInputError) {
  try {
    load_spec("/nonexistent/spec.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/spec.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace rotorforge::spec
