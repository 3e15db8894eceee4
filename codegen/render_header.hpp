// The generated header of a design: validates what goes into generated text, amalgamates
// the runtime, and renders templates/controller_header.hpp.in (and fault_observer.hpp.in
// when the design has an observer, fault_tolerant_controller.hpp.in when it has a
// rotor_observer block) in strict mode. Deterministic: the same design gives the
// same bytes (no timestamps, no paths, fixed orders).
#pragma once

#include <string>

#include "codegen/design.hpp"
#include "codegen/embedded_files.hpp"

namespace rotorforge::codegen {

struct GeneratedHeader {
  std::string file_name;  // d.codegen.header
  std::string text;
};

// Throws InputError (file: `source`, the design's origin) for a bad codegen.namespace,
// codegen.scalar or codegen.header, a rotor_observer block of the wrong sizes or with a
// non-finite number (naming the field), or a number the scalar type cannot hold, and
// NoSolution("certificate") when the observer's certificate did not pass. `files` holds
// the templates and runtime headers (default: those embedded in the tool).
GeneratedHeader render_header(const Design& d, const std::string& source, const FileSet& files);
GeneratedHeader render_header(const Design& d, const std::string& source);

// The runtime headers a design's header amalgamates, roots first.
std::vector<std::string> runtime_roots(const Design& d);

}  // namespace rotorforge::codegen
