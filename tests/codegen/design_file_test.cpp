// design.json: the writer and the strict reader round-trip exactly, and every missing or
// malformed field is rejected with the field named.
#include <cstring>
#include <functional>

#include <gtest/gtest.h>

#include "codegen/design_file.hpp"
#include "codegen/fnv1a.hpp"
#include "codegen/generate.hpp"
#include "design/common/errors.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::codegen {
namespace {

using Json = nlohmann::ordered_json;

// The paper's design (the built-in spec, its observer designed by the LMI layer), once.
const Design& paper_design() {
  static const Design d = design_from_spec_as_written(spec::load_spec(""));
  return d;
}
const std::string& paper_text() {
  static const std::string t = write_design_json(paper_design());
  return t;
}

// Field name of `err` when `text` is rejected, "" when it is accepted.
std::string rejected_field(const std::string& text) {
  try {
    read_design_json(text, "design.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "design.json");
    return e.field();
  }
  return "";
}

// Visits every node below `j` with its dotted field name and JSON pointer.
void walk(const Json& j, const std::string& name, const Json::json_pointer& ptr,
          const std::function<void(const Json&, const std::string&, const Json::json_pointer&)>& f) {
  f(j, name, ptr);
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      walk(it.value(), name.empty() ? it.key() : name + "." + it.key(), ptr / it.key(), f);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) walk(j[i], name + "[" + std::to_string(i) + "]", ptr / i, f);
  }
}

// The certificate is the LMI layer's report, kept verbatim; only `passed` is read.
bool inside_certificate(const std::string& name) {
  return name.rfind("observer.certificate.", 0) == 0 && name != "observer.certificate.passed";
}

TEST(DesignFile, WriterAndReaderRoundTripExactly) {
  // GIVEN the paper's design written as design.json
  const Design& d = paper_design();
  ASSERT_TRUE(d.observer.has_value());
  // WHEN it is read back and written again
  const Design back = read_design_json(paper_text(), "design.json");
  // THEN the text is identical and the numbers have the same bits
  EXPECT_EQ(write_design_json(back), paper_text());
  EXPECT_EQ(std::memcmp(&back.vehicle, &d.vehicle, sizeof d.vehicle), 0);
  EXPECT_EQ(std::memcmp(&back.gains, &d.gains, sizeof d.gains), 0);
  EXPECT_EQ(back.spec.hash, d.spec.hash);
  EXPECT_EQ(back.observer->L.data, d.observer->L.data);
  EXPECT_EQ(back.observer->GammaF.data, d.observer->GammaF.data);
  EXPECT_EQ(back.observer->certificate, d.observer->certificate);
}

TEST(DesignFile, CarriesTheFormatSpecHashAndGainMetadata) {
  const Json j = Json::parse(paper_text());
  EXPECT_EQ(j["format"], kDesignFormat);
  EXPECT_EQ(j["spec"]["hash"]["algorithm"], "FNV-1a 64");
  EXPECT_EQ(j["spec"]["hash"]["value"], hash_hex(fnv1a64(spec::builtin_spec_text())));
  const Json& c = j["controller"]["gains"]["c"];
  EXPECT_EQ(c["unit"], "1/s");
  EXPECT_TRUE(c["min_exclusive"].get<bool>());
  EXPECT_EQ(c["value"].size(), 3u);
  EXPECT_FALSE(c["meaning"].get<std::string>().empty());
  EXPECT_TRUE(j["observer"]["certificate"]["passed"].get<bool>());
}

TEST(DesignFile, Fnv1aMatchesTheReferenceVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
}

TEST(DesignFile, EveryMissingFieldIsRejectedByName) {
  const Json j = Json::parse(paper_text());
  int checked = 0;
  walk(j, "", Json::json_pointer(), [&](const Json&, const std::string& name, const Json::json_pointer& ptr) {
    if (name.empty() || name == "observer" || inside_certificate(name) || name.back() == ']') return;
    // GIVEN design.json without this field
    Json broken = j;
    broken.at(ptr.parent_pointer()).erase(ptr.back());
    // THEN the reader names it
    EXPECT_EQ(rejected_field(broken.dump()), name);
    ++checked;
  });
  EXPECT_GT(checked, 60);
}

TEST(DesignFile, EveryMistypedValueIsRejectedByName) {
  const Json j = Json::parse(paper_text());
  int checked = 0;
  walk(j, "", Json::json_pointer(), [&](const Json& v, const std::string& name, const Json::json_pointer& ptr) {
    if (!v.is_primitive() || inside_certificate(name)) return;
    // GIVEN a value of the wrong type: a string for a number or flag, a number for a string
    Json broken = j;
    broken.at(ptr) = v.is_string() ? Json(1.5) : Json("oops");
    EXPECT_EQ(rejected_field(broken.dump()), name);
    ++checked;
  });
  EXPECT_GT(checked, 100);
}

TEST(DesignFile, OutOfRangeUnknownAndInconsistentFieldsAreRejected) {
  const Json j = Json::parse(paper_text());
  auto with = [&](const std::function<void(Json&)>& change) {
    Json b = j;
    change(b);
    return rejected_field(b.dump());
  };
  EXPECT_EQ(with([](Json& b) { b["vehicle"]["mass"] = -2.0; }), "vehicle.mass");
  EXPECT_EQ(with([](Json& b) { b["controller"]["gains"]["c"]["value"][1] = 0.0; }), "controller.gains.c.value[1]");
  EXPECT_EQ(with([](Json& b) { b["controller"]["gains"]["rho"]["value"].push_back(1.0); }), "controller.gains.rho.value");
  EXPECT_EQ(with([](Json& b) { b["controller"]["law"] = "pid"; }), "controller.law");
  EXPECT_EQ(with([](Json& b) { b["vehicle"]["masss"] = 2.0; }), "vehicle.masss");
  EXPECT_EQ(with([](Json& b) { b["controller"]["gains"]["c_extra"] = b["controller"]["gains"]["c"]; }),
            "controller.gains.c_extra");
  EXPECT_EQ(with([](Json& b) { b["format_version"] = 1; }), "format_version");
  EXPECT_EQ(with([](Json& b) { b["spec"]["hash"]["value"] = "12ab"; }), "spec.hash.value");
  EXPECT_EQ(with([](Json& b) { b["observer"]["L"].erase(1); }), "observer.L");
  EXPECT_EQ(with([](Json& b) { b["observer"]["GammaF"][0][1] = 123.0; }), "observer.GammaF[0]");
  // The observer selection's block is optional, strict when present, and must name the Gamma
  // the observer runs.
  const Json selection = {{"gamma", 10.0},          {"decay_rate", 1.0},         {"objective", "min_gain"},
                          {"noise_free_rms_error", 0.1},
                          {"noisy_rms_error", 0.2}, {"measurement_noise", {0.01, 0.02}}, {"candidates", 78},
                          {"certified_candidates", 78}, {"seconds", 0.5}};
  EXPECT_EQ(with([&](Json& b) { b["observer"]["selection"] = selection; }), "");
  EXPECT_EQ(with([&](Json& b) {
              b["observer"]["selection"] = selection;
              b["observer"]["selection"]["gamma"] = 11.0;
            }),
            "observer.selection.gamma");
  EXPECT_EQ(with([&](Json& b) {
              b["observer"]["selection"] = selection;
              b["observer"]["selection"]["measurement_noise"] = {0.01};
            }),
            "observer.selection.measurement_noise");
  EXPECT_EQ(with([&](Json& b) {
              b["observer"]["selection"] = selection;
              b["observer"]["selection"]["cost"] = 1.0;
            }),
            "observer.selection.cost");
  EXPECT_EQ(with([](Json& b) { b["observer"]["selection"] = 1.0; }), "observer.selection");
  // The LMI objective of the chosen candidate: one of the grid's two, named.
  EXPECT_EQ(with([&](Json& b) {
              b["observer"]["selection"] = selection;
              b["observer"]["selection"]["objective"] = "hinf";
            }),
            "observer.selection.objective");
  EXPECT_EQ(with([&](Json& b) {
              b["observer"]["selection"] = selection;
              b["observer"]["selection"].erase("objective");
            }),
            "observer.selection.objective");
  EXPECT_EQ(with([](Json& b) { b["codegen"]["namespace"] = "class"; }), "codegen.namespace");
  EXPECT_EQ(with([](Json& b) { b["codegen"]["header"] = "../x.hpp"; }), "codegen.header");
  EXPECT_EQ(with([](Json& b) { b["codegen"]["scalar"] = "half"; }), "codegen.scalar");
  EXPECT_EQ(rejected_field("{\"format\": "), "(syntax)");
  EXPECT_EQ(rejected_field("[1, 2]"), "(document)");
}

TEST(DesignFile, ASpecIsNotMistakenForADesign) {
  EXPECT_TRUE(looks_like_design_json("  \n{\"format\": 1}"));
  EXPECT_FALSE(looks_like_design_json("vehicle:\n  mass: 2\n"));
  EXPECT_FALSE(looks_like_design_json(""));
}

}  // namespace
}  // namespace rotorforge::codegen
