// What `rotorforge generate` (and `rotorforge design`) write: the header, and design.json
// when the design was made from a spec. Everything is rendered and validated before any
// file is written, so a failure leaves no output behind.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "codegen/design.hpp"
#include "design/spec/spec.hpp"

namespace rotorforge::codegen {

// Overrides of the design's codegen block (empty: keep the design's).
struct CodegenOverrides {
  std::string name_space, scalar, header;
};

using OutputFiles = std::vector<std::pair<std::string, std::string>>;  // file name, content

// The design of `rotorforge generate SPEC`: the spec as written, with its own gains (no
// tuning), the sliding-mode law, and the observer the LMI layer designs from its
// observer block (none when the spec has none).
Design design_from_spec_as_written(const spec::Spec& s);

void apply_overrides(Design& d, const CodegenOverrides& o);

// The rendered header, plus design.json when with_design_json; `source` names the design's
// origin in errors.
OutputFiles generated_files(const Design& d, const std::string& source, bool with_design_json);

// Writes the files into dir all-or-nothing (OutputDir).
void write_output_files(const std::string& dir, const OutputFiles& files);

}  // namespace rotorforge::codegen
