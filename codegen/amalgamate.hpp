// Amalgamation of runtime/ headers into one self-contained text for the generated header:
// `#include "runtime/..."` is resolved recursively and each header appears once, after the
// headers it includes (dependency order); the standard includes are collected for the top
// of the generated file; each header's include guard is stripped, since the generated
// header has its own guard and wraps this code in `namespace <ns> { namespace detail {`.
//
// Every runtime header must follow the pattern the runtime's rules set: leading comment
// lines, `#ifndef G` / `#define G`, the body, and a final `#endif`; only the standard headers
// <cmath>, <cstdint>, <cstddef> and <limits> and other runtime headers may be included.
// Anything else throws AmalgamationError naming the file and line: the header would not be
// self-contained or would not keep the contract, so no header is generated.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "codegen/embedded_files.hpp"

namespace rotorforge::codegen {

class AmalgamationError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

struct Amalgamation {
  std::vector<std::string> std_includes;  // "cmath", ... sorted, each once
  std::vector<std::string> order;         // the runtime headers, dependencies first
  std::string code;                       // their bodies in that order
};

// roots: the headers the generated code uses, e.g. {"runtime/controller.hpp"}.
Amalgamation amalgamate(const std::vector<std::string>& roots, const FileSet& files);

}  // namespace rotorforge::codegen
