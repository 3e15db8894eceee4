// The named bits of Command::status, read from the runtime's own definition (enum StatusBit
// in runtime/types.hpp) so that the header documents and re-exports exactly the bits the
// amalgamated runtime sets.
#pragma once

#include <string>
#include <vector>

namespace rotorforge::codegen {

struct StatusBit {
  std::string name;                // kStatusRotorSaturated
  std::string value;               // its initialiser as written: "1u << 0"
  std::vector<std::string> doc;    // the comment lines above it, without "//"
};

// Parses `enum StatusBit ... { ... };` of types_hpp; AmalgamationError (amalgamate.hpp) when
// the enum is missing, empty or has a line it does not understand.
std::vector<StatusBit> parse_status_bits(const std::string& types_hpp, const std::string& file_name);

}  // namespace rotorforge::codegen
