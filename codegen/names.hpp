// Validation of what a design puts into generated text (ARCHITECTURE.md, "The generated
// header contract"): the namespace becomes C++ source and the header name a path, so both
// are checked before anything is rendered or written.
#pragma once

#include <string>

namespace rotorforge::codegen {

// Empty when `name` is usable as the header's namespace, else the reason: it must be a C++
// identifier ([A-Za-z_][A-Za-z0-9_]*), not a keyword or alternative token, and not reserved
// to the implementation (a leading underscore, or a double underscore anywhere), and not a
// macro or global name of the standard headers or the compiler (NULL, M_PI, errno, linux,
// size_t, main, sqrt, ...).
std::string namespace_problem(const std::string& name);

// Empty when `name` is a plain file name that lands inside the output folder (no '/', no
// '\\', no "..", no leading '.', only [A-Za-z0-9_.+-]) ending in .hpp or .h; else the reason.
std::string header_name_problem(const std::string& name);

// Empty for "double" and "float", else the reason.
std::string scalar_problem(const std::string& scalar);

}  // namespace rotorforge::codegen
