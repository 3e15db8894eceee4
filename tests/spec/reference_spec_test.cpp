// Scenario references in a spec: circle and figure8 parameters, waypoints from a CSV next
// to the spec or from `points:`, samples, and the errors of each.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "design/common/errors.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::spec {
namespace {

namespace fs = std::filesystem;

struct Folder {
  fs::path dir = fs::temp_directory_path() / ("rf-ref-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
  Folder() { fs::create_directories(dir / "missions"); }
  ~Folder() { fs::remove_all(dir); }
  fs::path write(const std::string& rel, const std::string& text) const {
    std::ofstream(dir / rel, std::ios::binary) << text;
    return dir / rel;
  }
  static inline int n = 0;
};

InputError reference_load_error(const std::string& yaml, const std::string& file = "bad.yaml") {
  try {
    load_spec_text(yaml, file);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << yaml;
  return InputError("", 0, "", "");
}

TEST(ReferenceSpec, CircleAndFigureEightTakeTheirParameters) {
  const Spec s = load_spec_text(R"(vehicle: {preset: paper, max_rotor_speed: 0}
scenarios:
  - name: c
    reference: {type: circle, radius: 2, period: 8, height: 3, point: [1, 1, 0]}
  - name: f
    reference: {type: figure8, radius: 1.5, period: 12, height: 1}
)", "s.yaml");
  const sim::Scenario* c = sim::find_scenario(s.scenarios, "c");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->reference.kind, sim::ReferenceSpec::Kind::kCircle);
  const Reference<double> r = sim::evaluate(c->reference, 0.0);
  EXPECT_DOUBLE_EQ(r.position[0], 3.0);
  EXPECT_DOUBLE_EQ(r.position[2], 3.0);
  EXPECT_EQ(sim::find_scenario(s.scenarios, "f")->reference.kind, sim::ReferenceSpec::Kind::kFigure8);
}

TEST(ReferenceSpec, WaypointFileIsRelativeToTheSpec) {
  Folder f;
  f.write("missions/wp.csv", "t,x,y,z,yaw\n0,0,0,0,0\n3,1,0,1,0\n6,1,1,1,0.5\n");
  const fs::path spec = f.write("missions/spec.yaml", R"(vehicle: {preset: paper, max_rotor_speed: 0}
scenarios:
  - name: mine
    duration: 8
    reference: {type: waypoints, file: wp.csv}
)");
  const Spec s = load_spec(spec.string());
  const sim::Scenario* m = sim::find_scenario(s.scenarios, "mine");
  ASSERT_NE(m, nullptr);
  ASSERT_TRUE(m->reference.trajectory);
  const Reference<double> r = sim::evaluate(m->reference, 6.0);
  EXPECT_NEAR(r.position[1], 1.0, 1e-12);
  EXPECT_NEAR(r.yaw, 0.5, 1e-12);
}

TEST(ReferenceSpec, PointsInTheSpecWithTimesOrWithASpeedLimit) {
  const Spec s = load_spec_text(R"(vehicle: {preset: paper, max_rotor_speed: 0}
scenarios:
  - name: timed
    reference:
      type: waypoints
      points: [[0, 0, 0, 0, 0], [4, 2, 0, 1, 0], [8, 2, 2, 1, 0]]
  - name: paced
    reference:
      type: waypoints
      speed: 0.8
      points: [[0, 0, 0, 0], [2, 0, 1, 0], [2, 2, 1, 0]]
)", "s.yaml");
  EXPECT_NEAR(sim::evaluate(sim::find_scenario(s.scenarios, "timed")->reference, 4.0).position[0], 2.0, 1e-12);
  const auto& paced = sim::find_scenario(s.scenarios, "paced")->reference;
  double peak = 0;
  for (double t = 0; t < paced.trajectory->end_time(); t += 0.01) {
    const Reference<double> r = sim::evaluate(paced, t);
    peak = std::max(peak, std::hypot(r.velocity[0], r.velocity[1], r.velocity[2]));
  }
  EXPECT_NEAR(peak, 0.8, 1e-3);
}

TEST(ReferenceSpec, SamplesFromACsv) {
  Folder f;
  std::string csv = "t,x,y,z\n";
  for (int i = 0; i <= 50; ++i) csv += std::to_string(0.1 * i) + "," + std::to_string(0.1 * i) + ",0,1\n";
  f.write("s.csv", csv);
  const fs::path spec = f.write("spec.yaml", "vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: rec\n    reference: {type: samples, file: s.csv}\n");
  const Spec s = load_spec(spec.string());
  const Reference<double> r = sim::evaluate(sim::find_scenario(s.scenarios, "rec")->reference, 2.05);
  EXPECT_NEAR(r.position[0], 2.05, 1e-9);
  EXPECT_NEAR(r.velocity[0], 1.0, 1e-9);
}

TEST(ReferenceSpec, ErrorsNameTheFileLineAndKey) {
  InputError e = reference_load_error("vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: a\n    reference: {type: waypoints}\n");
  EXPECT_EQ(e.field(), "scenarios[].reference.file");
  EXPECT_EQ(e.line(), 4);

  e = reference_load_error("vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: a\n    reference:\n      type: waypoints\n      points: [[0, 0, 0, 0, 0], [1, 1, 1, 1]]\n");
  EXPECT_EQ(e.field(), "scenarios[].reference.points");
  EXPECT_EQ(e.line(), 6);
  EXPECT_NE(std::string(e.what()).find("(5 numbers), got 4"), std::string::npos) << e.what();

  e = reference_load_error("vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: a\n    reference:\n      type: waypoints\n      points: [[0, 0, 0, 0, 0], [0, 1, 1, 1, 0]]\n");
  EXPECT_NE(std::string(e.what()).find("increase strictly"), std::string::npos) << e.what();

  e = reference_load_error("vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: a\n    reference:\n      type: hover\n      radius: 2\n      speed: 1\n");
  EXPECT_EQ(e.field(), "scenarios[].reference.speed");
  EXPECT_EQ(e.line(), 7);
  EXPECT_NE(std::string(e.what()).find("does not apply to reference type `hover`"), std::string::npos) << e.what();

  e = reference_load_error("vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: a\n    reference: {type: waypoints, file: w.csv, points: [[0, 0, 0, 0, 0]]}\n");
  EXPECT_NE(std::string(e.what()).find("either `file` or `points`"), std::string::npos) << e.what();

  e = reference_load_error("vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: a\n    reference: {type: waypoint}\n");
  EXPECT_NE(std::string(e.what()).find("did you mean `waypoints`"), std::string::npos) << e.what();

  // An error inside the CSV names the CSV, its line and column.
  Folder f;
  f.write("wp.csv", "t,x,y,z,yaw\n0,0,0,0,0\n2,1,x,1,0\n");
  const fs::path spec = f.write("spec.yaml", "vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: a\n    reference: {type: waypoints, file: wp.csv}\n");
  try {
    load_spec(spec.string());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), (f.dir / "wp.csv").string());
    EXPECT_EQ(err.line(), 3);
    EXPECT_EQ(err.field(), "y");
  }
  // A missing file names the path the spec's folder gives it.
  const fs::path spec2 = f.write("spec2.yaml", "vehicle: {preset: paper, max_rotor_speed: 0}\nscenarios:\n  - name: a\n    reference: {type: waypoints, file: none.csv}\n");
  try {
    load_spec(spec2.string());
    ADD_FAILURE() << "accepted";
  } catch (const InputError& err) {
    EXPECT_EQ(err.file(), (f.dir / "none.csv").string());
    EXPECT_NE(std::string(err.what()).find("cannot open"), std::string::npos);
  }
}

TEST(ReferenceSpec, BuiltInMissionsAreScenariosOfEverySpecButNotTunedByDefault) {
  const Spec s = load_spec("");
  for (const char* m : {"takeoff-hover-land", "waypoint-square", "figure8"}) {
    EXPECT_NE(sim::find_scenario(s.scenarios, m), nullptr) << m;
    for (const std::string& t : s.tuning.scenarios) EXPECT_NE(t, m);
  }
  // A mission may be tuned for.
  const Spec t = load_spec_text("vehicle: {preset: paper, max_rotor_speed: 0}\ntuning: {scenarios: [figure8, paper-I]}\n", "t.yaml");
  EXPECT_EQ(t.tuning.scenarios.front(), "figure8");
}

}  // namespace
}  // namespace rotorforge::spec
