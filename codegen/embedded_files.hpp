// The files the generator needs at run time, embedded into the tool when it is built
// (codegen/embed_files.cmake): templates/*.hpp.in and runtime/*.hpp, keyed by their path
// relative to the repository ("runtime/controller.hpp"). Embedding them makes the tool
// self-contained and guarantees that the header amalgamates exactly the runtime the tool was
// built with and simulates with.
#pragma once

#include <map>
#include <string>

namespace rotorforge::codegen {

using FileSet = std::map<std::string, std::string>;

const FileSet& embedded_files();

// The embedded file `name`; std::logic_error when it is missing (a build problem).
const std::string& embedded_file(const std::string& name);

}  // namespace rotorforge::codegen
