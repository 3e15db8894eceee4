// Mustache rendering (kainjow mustache, logic-less) in strict mode: before rendering, every
// tag of the template is collected and resolved against the data the way mustache resolves
// it (dotted names, the section context stack, each item of a list), and a tag without a
// value is an error naming the template, its line and the tag; a missing value never
// renders as an empty string (STYLE.md, "Templates that fail loudly").
//
// The data is JSON: objects, lists of objects, strings and booleans. Numbers are refused,
// so that every number of the generated text is formatted by the caller (literals.hpp),
// never by the template engine. Variables are substituted verbatim (no HTML escaping):
// the output is C++ source. Partials and delimiter changes are refused as well, so the tags
// seen are all the tags there are.
#pragma once

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace rotorforge::codegen {

class TemplateError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// Throws TemplateError for a malformed template, a tag the data lacks, or a value of the
// wrong kind (a section on a string, a variable holding a list).
std::string render_strict(const std::string& template_text, const std::string& template_name,
                          const nlohmann::ordered_json& data);

}  // namespace rotorforge::codegen
