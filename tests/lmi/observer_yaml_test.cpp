// The spec's observer block.
#include "design/lmi/observer_yaml.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "design/common/errors.hpp"
#include "design/lmi/builtin_models.hpp"
#include "design/lmi/did_you_mean.hpp"

namespace rotorforge::observer {
namespace {

ObserverProblem parse(const std::string& yaml) {
  return observer_problem_from_yaml(YAML::Load(yaml)["observer"], "spec.yaml");
}

InputError error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return InputError("", 0, "", "");
}

TEST(ObserverYaml, AnEmptyBlockIsTheTakeoffModelWithDefaults) {
  const ObserverProblem p = parse("observer:\n");
  EXPECT_EQ(p.model, "takeoff");
  EXPECT_EQ(p.A, takeoff_problem().A);
  EXPECT_EQ(p.law, Law::adaptive);
  EXPECT_EQ(p.objective.kind, ObjectiveKind::decay_rate);
  EXPECT_EQ(p.objective.region.sector_half_angle_deg, kDefaultSectorHalfAngleDeg);
  EXPECT_EQ(p.Gamma(0, 0), kDefaultGamma);
}

TEST(ObserverYaml, ReadsEveryKey) {
  const ObserverProblem p = parse(R"(
observer:
  model: custom
  A: [[0, 1], [-2, -3]]
  B: [[0], [1]]
  C: [[1, 0], [0, 1]]
  E: [[0], [1]]
  gamma: [[4]]
  sigma: 2.5
  law: fast
  objective: min_gain
  decay_rate: 0.5
  pole_region: {disk_center: -3, disk_radius: 2}
)");
  EXPECT_EQ(p.model, "custom");
  EXPECT_EQ(p.A(1, 0), -2.0);
  EXPECT_EQ(p.E.rows(), 2);
  EXPECT_EQ(p.Gamma(0, 0), 4.0);
  EXPECT_EQ(p.sigma, 2.5);
  EXPECT_EQ(p.law, Law::fast);
  EXPECT_EQ(p.objective.kind, ObjectiveKind::min_gain);
  EXPECT_EQ(p.objective.decay_rate, 0.5);
  EXPECT_EQ(*p.objective.region.disk_center, -3.0);
  EXPECT_FALSE(p.objective.region.has_sector());  // an explicit region replaces the default
}

TEST(ObserverYaml, UnknownKeysNameKeyLineAndTheClosestKnownKey) {
  const InputError e = error_of("observer:\n  law: fast\n  sigmaa: 3\n");
  EXPECT_EQ(e.file(), "spec.yaml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.field(), "observer.sigmaa");
  EXPECT_NE(std::string(e.what()).find("did you mean 'sigma'"), std::string::npos) << e.what();

  const InputError nested =
      error_of("observer:\n  pole_region:\n    disk_centre: -2\n    disk_radius: 1\n");
  EXPECT_EQ(nested.line(), 3);
  EXPECT_EQ(nested.field(), "observer.pole_region.disk_centre");
  EXPECT_NE(std::string(nested.what()).find("did you mean 'disk_center'"), std::string::npos);

  const InputError list_key = error_of("observer:\n  ? [A]\n  : 1\n");
  EXPECT_EQ(list_key.line(), 2);
  EXPECT_EQ(list_key.field(), "observer");

  const InputError far = error_of("observer:\n  colour: blue\n");
  EXPECT_EQ(std::string(far.what()).find("did you mean"), std::string::npos);
}

TEST(ObserverYaml, BadValuesNameKeyAndLine) {
  EXPECT_EQ(error_of("observer:\n  sigma: fast\n").line(), 2);
  EXPECT_EQ(error_of("observer:\n  sigma: fast\n").field(), "observer.sigma");
  EXPECT_EQ(error_of("observer:\n  sigma: -1\n").field(), "observer.sigma");
  EXPECT_EQ(error_of("observer:\n  law: quick\n").field(), "observer.law");
  EXPECT_EQ(error_of("observer:\n  objective: fastest\n").field(), "observer.objective");
  EXPECT_EQ(error_of("observer:\n\n  gamma: -2\n").line(), 3);
  EXPECT_EQ(error_of("observer:\n  gamma: [[1, 2], [2, 1]]\n").field(),
            "observer.gamma");  // wrong size
  EXPECT_EQ(error_of("observer:\n  pole_region: {sector_half_angle_deg: 90}\n").field(),
            "observer.pole_region.sector_half_angle_deg");
  EXPECT_EQ(error_of("observer:\n  pole_region: {disk_radius: 2}\n").field(),
            "observer.pole_region.disk_radius");
  EXPECT_EQ(error_of("observer:\n  model: takeoff\n  A: [[0, 1], [0, 0]]\n").field(), "observer.A");
  EXPECT_EQ(error_of("observer:\n  model: rocket\n").field(), "observer.model");
  const InputError ragged =
      error_of("observer:\n  A: [[0, 1], [0]]\n  B: [[0], [1]]\n  C: [[1, 0]]\n  E: [[0], [1]]\n");
  EXPECT_EQ(ragged.field(), "observer.A");
  EXPECT_EQ(ragged.line(), 2);
  const InputError missing =
      error_of("observer:\n  A: [[0, 1], [0, 0]]\n  C: [[1, 0]]\n  E: [[0], [1]]\n");
  EXPECT_EQ(missing.field(), "observer.B");
  const InputError shape = error_of(
      "observer:\n  A: [[0, 1], [0, 0]]\n  B: [[0], [1]]\n  C: [[1, 0, 0]]\n  E: [[0], [1]]\n");
  EXPECT_EQ(shape.field(), "observer.C");
  EXPECT_EQ(shape.line(), 4);
}

TEST(ObserverYaml, MeasurementNoiseAndSelection) {
  // The take-off model has a default noise on y = [z, dz]; a custom model none.
  const ObserverProblem def = parse("observer:\n");
  ASSERT_EQ(def.measurement_noise.size(), 2);
  EXPECT_EQ(def.measurement_noise(0), kDefaultAltitudeNoise);
  EXPECT_EQ(def.measurement_noise(1), kDefaultClimbRateNoise);
  EXPECT_TRUE(def.select_by_simulation);
  const ObserverProblem given =
      parse("observer:\n  measurement_noise: [0.002, 0]\n  noise_sample_time: 0.02\n  selection: none\n");
  EXPECT_EQ(given.measurement_noise(0), 0.002);
  EXPECT_EQ(given.measurement_noise(1), 0.0);
  EXPECT_EQ(given.noise_sample_time, 0.02);
  EXPECT_FALSE(given.select_by_simulation);
  // A block that sets Gamma or the objective itself is designed as given, unless it asks.
  EXPECT_FALSE(parse("observer:\n  gamma: 50\n").select_by_simulation);
  EXPECT_FALSE(parse("observer:\n  decay_rate: 2\n").select_by_simulation);
  EXPECT_TRUE(parse("observer:\n  gamma: 50\n  selection: simulated\n").select_by_simulation);
  const ObserverProblem custom =
      parse("observer:\n  A: [[0, 1], [0, 0]]\n  B: [[0], [1]]\n  C: [[1, 0]]\n  E: [[0], [1]]\n");
  ASSERT_EQ(custom.measurement_noise.size(), 1);
  EXPECT_EQ(custom.measurement_noise(0), 0.0);

  // Bad inputs name the file, line and field, and say what was expected.
  const InputError wrong_length = error_of("observer:\n  measurement_noise: [0.01]\n");
  EXPECT_EQ(wrong_length.field(), "observer.measurement_noise");
  EXPECT_EQ(wrong_length.line(), 2);
  EXPECT_NE(std::string(wrong_length.what()).find("list of 2 standard deviations"), std::string::npos)
      << wrong_length.what();
  const InputError negative = error_of("observer:\n  measurement_noise:\n    - 0.01\n    - -1\n");
  EXPECT_EQ(negative.field(), "observer.measurement_noise");
  EXPECT_EQ(negative.line(), 4);
  EXPECT_NE(std::string(negative.what()).find("entry 2 must be a finite number >= 0"), std::string::npos);
  EXPECT_NE(std::string(error_of("observer:\n  measurement_noise: [a, 1]\n").what()).find("entry 1 is not a number"),
            std::string::npos);
  EXPECT_EQ(error_of("observer:\n  measurement_noise: 0.01\n").field(), "observer.measurement_noise");
  EXPECT_EQ(error_of("observer:\n  measurement_noise: [.nan, 0]\n").field(), "observer.measurement_noise");
  EXPECT_EQ(error_of("observer:\n  noise_sample_time: 0\n").field(), "observer.noise_sample_time");
  EXPECT_EQ(error_of("observer:\n  noise_sample_time: fast\n").field(), "observer.noise_sample_time");
  const InputError how = error_of("observer:\n  law: fast\n  selection: grid\n");
  EXPECT_EQ(how.field(), "observer.selection");
  EXPECT_EQ(how.line(), 3);
  EXPECT_NE(std::string(how.what()).find("simulated or none"), std::string::npos);
}

TEST(ObserverYaml, RequirementsAreReadAndBadOnesNamed) {
  const ObserverProblem none = parse("observer:\n  model: takeoff\n");
  EXPECT_FALSE(none.requirements.any());
  const ObserverProblem req =
      parse("observer:\n  requirements:\n    step_settling_time: 1.0\n    sine_rms_error: 0.005\n"
            "    sine_frequency: 2\n");
  ASSERT_TRUE(req.requirements.step_settling_time && req.requirements.sine_rms_error);
  EXPECT_EQ(*req.requirements.step_settling_time, 1.0);
  EXPECT_EQ(*req.requirements.sine_rms_error, 0.005);
  EXPECT_EQ(req.requirements.sine_frequency, 2.0);
  EXPECT_EQ(parse("observer:\n  requirements: {step_settling_time: 2}\n").requirements.sine_frequency, 1.0);
  const InputError neg = error_of("observer:\n  requirements:\n    step_settling_time: -1\n");
  EXPECT_EQ(neg.field(), "observer.requirements.step_settling_time");
  EXPECT_EQ(neg.line(), 3);
  EXPECT_EQ(error_of("observer:\n  requirements:\n    sine_rms_error: 0\n").field(),
            "observer.requirements.sine_rms_error");
  EXPECT_EQ(error_of("observer:\n  requirements:\n    sine_rms_error: 1e-3\n    sine_frequency: 1000\n").field(),
            "observer.requirements.sine_frequency");
  EXPECT_EQ(error_of("observer:\n  requirements:\n    sine_frequency: 2\n").field(),
            "observer.requirements.sine_frequency");
  EXPECT_EQ(error_of("observer:\n  requirements: 1\n").field(), "observer.requirements");
  // Requirements belong to the simulated selection: refused where it does not run.
  const InputError off = error_of("observer:\n  gamma: 50\n  requirements: {step_settling_time: 1}\n");
  EXPECT_EQ(off.field(), "observer.requirements");
  EXPECT_NE(std::string(off.what()).find("selection: simulated"), std::string::npos);
  EXPECT_EQ(error_of("observer:\n  A: [[0, 1, 0], [0, 0, 1], [0, 0, 0]]\n  B: [[0], [0], [1]]\n  C: [[1, 0, 0], "
                     "[0, 1, 0]]\n  E: [[0], [0], [1]]\n  requirements: {step_settling_time: 1}\n")
                .field(),
            "observer.requirements");
}

TEST(ObserverYaml, KeyTableListsExactlyTheAcceptedKeys) {
  std::set<std::string> listed;
  for (const auto& k : observer_spec_keys()) {
    listed.insert(k.key);
    EXPECT_FALSE(k.type.empty() || k.default_value.empty() || k.unit.empty() || k.meaning.empty())
        << k.key;
  }
  // Every listed key is one the reader accepts: a typo of it is answered with it.
  for (const auto& k : listed) {
    const auto dot = k.find('.');
    const std::string yaml = dot == std::string::npos
                                 ? "observer:\n  " + k + "x: 1\n"
                                 : "observer:\n  " + k.substr(0, dot) + ":\n    " + k.substr(dot + 1) + "x: 1\n";
    const std::string leaf = dot == std::string::npos ? k : k.substr(dot + 1);
    EXPECT_NE(std::string(error_of(yaml).what()).find("did you mean '" + leaf + "'"),
              std::string::npos)
        << k;
  }
  EXPECT_EQ(listed.count("pole_region.disk_center"), 1u);
  EXPECT_EQ(listed.count("sigma"), 1u);
  EXPECT_EQ(listed.count("requirements.sine_rms_error"), 1u);
  EXPECT_EQ(listed.size(), 21u);
}

TEST(ObserverYaml, DocumentationTableMatchesTheKeyTable) {
  std::ifstream f(ROTORFORGE_OBSERVER_DOC);
  ASSERT_TRUE(f) << ROTORFORGE_OBSERVER_DOC;
  std::stringstream doc;
  doc << f.rdbuf();
  for (const auto& k : observer_spec_keys()) {
    const std::string row = "| `" + k.key + "` | " + k.type + " | " + k.default_value + " | " +
                            k.unit + " | " + k.meaning + " |\n";
    EXPECT_NE(doc.str().find(row), std::string::npos) << "docs/observer.md lacks or differs in:\n"
                                                      << row;
  }
}

TEST(DidYouMean, PicksTheNearestWithinAFewEdits) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(closest_match("decay_rte", {"decay_rate", "disk_radius"}), "decay_rate");
  EXPECT_EQ(closest_match("zzz", {"decay_rate", "law"}), "");
}

}  // namespace
}  // namespace rotorforge::observer
