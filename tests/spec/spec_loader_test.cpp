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

TEST(SpecLoader, EmptySpecTakesTheTableDefaults) {
  const Spec s = load_spec_text("", "empty.yaml");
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
        BadCase{"simulation:\n  step: 0\n", 2, "simulation.step", "must be positive"},
        BadCase{"simulation:\n  duration: .inf\n", 2, "simulation.duration", "finite"},
        BadCase{"vehicle:\n  mas: 2\n", 2, "vehicle.mas", "did you mean `mass`"},
        BadCase{"vehicel:\n  mass: 2\n", 1, "vehicel", "did you mean `vehicle`"},
        BadCase{"plant:\n  model: rigid\n", 2, "plant.model", "not one of"},
        BadCase{"controller:\n  switching: sgn\n", 2, "controller.switching", "did you mean `sign`"},
        BadCase{"vehicle: [1, 2]\n", 1, "vehicle", "expected a block"},
        BadCase{"vehicle:\n  mass: [2\n", 3, "(syntax)", "malformed YAML"},
        BadCase{"controller:\n  sample_period: 0.0015\n", 2, "controller.sample_period", "multiple"},
        BadCase{"tuning:\n  budget: 0\n", 2, "tuning.budget", "outside"},
        BadCase{"tuning:\n  bounds:\n    c: [5, 1]\n", 3, "tuning.bounds.c", "inverted"},
        BadCase{"tuning:\n  scenarios: [paper-IV]\n", 2, "tuning.scenarios", "no scenario"},
        BadCase{"scenarios:\n  - duration: 3\n", 2, "scenarios[].name", "needs a `name`"},
        BadCase{"scenarios:\n  - name: a\n    base: nope\n", 3, "scenarios[].base", "no built-in"}));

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
