// The one YAML document of a spec file, parsed without yaml-cpp's LoadAll.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace rotorforge::spec {

// The first document of `text`; InputError (naming `file` and the line) for malformed YAML,
// for a second document (after `---`, which would be ignored), and for the malformed input on
// which yaml-cpp's parser stops making progress. Never loops: at most two documents are read.
YAML::Node load_single_document(const std::string& text, const std::string& file);

}  // namespace rotorforge::spec
