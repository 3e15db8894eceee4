#include <stdexcept>

#include "codegen/embedded_files.hpp"

namespace rotorforge::codegen {

const std::string& embedded_file(const std::string& name) {
  const FileSet& files = embedded_files();
  const auto it = files.find(name);
  if (it == files.end()) throw std::logic_error("the tool was built without the file " + name);
  return it->second;
}

}  // namespace rotorforge::codegen
