// observer.json: written from a design, read back for `lmi --check`.
#include "design/lmi/observer_json.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "design/common/errors.hpp"
#include "design/lmi/builtin_models.hpp"
#include "design/lmi/design_observer.hpp"

namespace rotorforge::observer {
namespace {

using nlohmann::json;

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "<no error>";
}

TEST(ObserverJson, RoundTripKeepsEveryMatrixBitForBitAndStillCertifies) {
  ObserverProblem p = takeoff_problem();
  p.law = Law::fast;
  const ObserverDesign d = design_observer(p);
  const json j = json::parse(design_to_json(d).dump(2));  // through text, as on disk
  const CheckInput in = check_input_from_json(j, "observer.json");
  EXPECT_EQ(in.problem.A, d.problem.A);
  EXPECT_EQ(in.problem.B, d.problem.B);
  EXPECT_EQ(in.problem.C, d.problem.C);
  EXPECT_EQ(in.problem.E, d.problem.E);
  EXPECT_EQ(in.problem.Gamma, d.problem.Gamma);
  EXPECT_EQ(in.problem.sigma, d.problem.sigma);
  EXPECT_EQ(in.problem.law, Law::fast);
  EXPECT_EQ(in.problem.objective.kind, d.problem.objective.kind);
  EXPECT_EQ(in.problem.objective.region.disk_radius, d.problem.objective.region.disk_radius);
  EXPECT_EQ(in.gains.P, d.P);
  EXPECT_EQ(in.gains.Y, d.Y);
  EXPECT_EQ(in.gains.F, d.F);
  ASSERT_TRUE(in.gains.L.has_value());
  EXPECT_EQ(*in.gains.L, d.L);
  EXPECT_EQ(in.objective_value, d.objective_value);
  const Certificate c = certify(in.problem, in.gains, in.objective_value);
  EXPECT_TRUE(c.passed) << c.first_failure << ": " << c.reason;
  // Reading L as well adds one condition: L = P^-1 Y (52) against the file's Y.
  EXPECT_EQ(c.conditions.size(), d.certificate.conditions.size() + 1);
  ASSERT_NE(c.find("gain_consistent"), nullptr);
  EXPECT_TRUE(c.find("gain_consistent")->passed);
  EXPECT_TRUE(j["certificate"]["passed"].get<bool>());
  EXPECT_EQ(j["GammaF"][0][1].get<double>(), d.gamma_f()(0, 1));
}

TEST(ObserverJson, AcceptsLInsteadOfYAndABuiltinModelName) {
  // The paper's (61) as a user would type it: Y = P L is derived.
  const json j = json::parse(R"({"model": "takeoff-printed", "P": [[1, 0], [0, 1]],
                                 "L": [[0.5, -22.5519], [23.5469, 0.5]], "F": [[0, 1]]})");
  const CheckInput in = check_input_from_json(j, "paper.json");
  EXPECT_EQ(in.gains.Y, paper_gain_L());
  EXPECT_EQ(in.problem.A, takeoff_printed_problem().A);
  EXPECT_EQ(in.problem.objective.kind, ObjectiveKind::feasibility);
  EXPECT_TRUE(certify(in.problem, in.gains, in.objective_value).passed);
}

TEST(ObserverJson, MissingOrMalformedFieldsNameTheField) {
  const json ok = json::parse(
      R"({"model": "takeoff", "P": [[1, 0], [0, 1]], "Y": [[1, 0], [0, 1]], "F": [[0, 1]]})");
  EXPECT_NO_THROW(check_input_from_json(ok, "f.json"));
  auto without = [&](const char* key) {
    json j = ok;
    j.erase(key);
    return j;
  };
  EXPECT_EQ(field_of([&] { check_input_from_json(without("P"), "f.json"); }), "P");
  EXPECT_EQ(field_of([&] { check_input_from_json(without("F"), "f.json"); }), "F");
  EXPECT_EQ(field_of([&] { check_input_from_json(without("Y"), "f.json"); }), "Y");
  json custom = ok;
  custom["model"] = "custom";
  EXPECT_EQ(field_of([&] { check_input_from_json(custom, "f.json"); }), "A");
  json ragged = ok;
  ragged["P"] = json::parse("[[1, 0], [0]]");
  EXPECT_EQ(field_of([&] { check_input_from_json(ragged, "f.json"); }), "P");
  json text = ok;
  text["F"] = json::parse(R"([["zero", 1]])");
  EXPECT_EQ(field_of([&] { check_input_from_json(text, "f.json"); }), "F");
  json law = ok;
  law["law"] = "fastest";
  EXPECT_EQ(field_of([&] { check_input_from_json(law, "f.json"); }), "law");
  json obj = ok;
  obj["objective"] = json::parse(R"({"kind": "decay_rate"})");
  EXPECT_EQ(field_of([&] { check_input_from_json(obj, "f.json"); }), "objective.value");
}

TEST(ObserverJson, SyntaxErrorsGiveTheLine) {
  const std::string path = ::testing::TempDir() + "broken_observer.json";
  std::ofstream(path)
      << "{\n  \"P\": [[1, 0],\n  [0, 1]]\n  \"F\": [[0, 1]]\n}\n";  // missing comma
  try {
    read_check_input(path);
    FAIL() << "malformed JSON accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 4);
  }
  EXPECT_THROW(read_check_input(::testing::TempDir() + "no_such_file.json"), InputError);
}

}  // namespace
}  // namespace rotorforge::observer
