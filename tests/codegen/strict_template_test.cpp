// Templates render in strict mode: a tag without a value is an error, never an empty string.
#include <gtest/gtest.h>

#include "codegen/strict_template.hpp"

namespace rotorforge::codegen {
namespace {

using Json = nlohmann::ordered_json;

std::string error_of(const std::string& tmpl, const Json& data) {
  try {
    render_strict(tmpl, "t.hpp.in", data);
  } catch (const TemplateError& e) {
    return e.what();
  }
  return "";
}

TEST(StrictTemplate, RendersVariablesSectionsAndListsVerbatim) {
  const Json data = {{"ns", "q"}, {"flag", true}, {"off", false},
                     {"items", Json::array({{{"name", "a<b>"}}, {{"name", "c&d"}}})}};
  const std::string out = render_strict(
      "namespace {{ns}} {\n{{#items}}\nint {{name}};\n{{/items}}\n{{#flag}}on{{/flag}}{{^off}}!{{/off}}\n}\n", "t", data);
  // No HTML escaping: the output is C++.
  EXPECT_EQ(out, "namespace q {\nint a<b>;\nint c&d;\non!\n}\n");
}

TEST(StrictTemplate, AMissingValueNamesTheTagAndItsLine) {
  const std::string e = error_of("line one\n{{#items}}\n{{name}} {{unit}}\n{{/items}}\n",
                                 Json{{"items", Json::array({{{"name", "a"}, {"unit", "s"}}, {{"name", "b"}}})}});
  // The second item lacks `unit`: found although the first item has it.
  EXPECT_NE(e.find("t.hpp.in:3"), std::string::npos) << e;
  EXPECT_NE(e.find("`unit`"), std::string::npos) << e;
}

TEST(StrictTemplate, OuterContextsResolveInsideSections) {
  EXPECT_EQ(render_strict("{{#items}}{{ns}}.{{name}} {{/items}}", "t",
                          Json{{"ns", "q"}, {"items", Json::array({{{"name", "a"}}})}}),
            "q.a ");
}

TEST(StrictTemplate, TagsInsideAFalseSectionNeedNoValue) {
  EXPECT_EQ(render_strict("{{#observer}}{{matrix}}{{/observer}}x", "t", Json{{"observer", false}}), "x");
}

TEST(StrictTemplate, NumbersAndWrongKindsAreRefused) {
  EXPECT_NE(error_of("{{x}}", Json{{"x", 1.5}}), "");                        // numbers are pre-formatted
  EXPECT_NE(error_of("{{x}}", Json{{"x", Json::array()}}), "");              // a list as a variable
  EXPECT_NE(error_of("{{#x}}y{{/x}}", Json{{"x", "text"}}), "");             // a section on a string
  EXPECT_NE(error_of("{{#a}}{{/b}}", Json{{"a", true}, {"b", true}}), "");   // unbalanced
  EXPECT_NE(error_of("{{#a}}", Json{{"a", true}}), "");                      // never closed
  EXPECT_NE(error_of("{{> part}}", Json::object()), "");                     // partials
  EXPECT_NE(error_of("{{=<% %>=}}", Json::object()), "");                    // delimiter changes
  EXPECT_NE(error_of("{{^missing}}x{{/missing}}", Json::object()), "");      // inverted, missing
}

}  // namespace
}  // namespace rotorforge::codegen
