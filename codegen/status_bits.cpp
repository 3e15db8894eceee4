#include "codegen/status_bits.hpp"

#include <regex>
#include <sstream>

#include "codegen/amalgamate.hpp"

namespace rotorforge::codegen {

std::vector<StatusBit> parse_status_bits(const std::string& types_hpp, const std::string& file_name) {
  static const std::regex open(R"(\s*enum\s+StatusBit\b[^{]*\{\s*)");
  static const std::regex close(R"(\s*\};\s*)");
  static const std::regex comment(R"(\s*//\s?(.*))");
  static const std::regex item(R"(\s*(k[A-Za-z0-9_]+)\s*=\s*([^,]+?)\s*,?\s*)");
  std::istringstream in(types_hpp);
  std::vector<StatusBit> bits;
  std::vector<std::string> doc;
  bool inside = false, closed = false;
  int n = 0;
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (!inside) {
      inside = std::regex_match(line, open);
      continue;
    }
    if (std::regex_match(line, close)) {
      closed = true;
      break;
    }
    if (std::regex_match(line, m, comment)) {
      doc.push_back(m[1]);
    } else if (std::regex_match(line, m, item)) {
      bits.push_back(StatusBit{m[1], m[2], doc});
      doc.clear();
    } else if (line.find_first_not_of(" \t\r") != std::string::npos) {
      throw AmalgamationError(file_name + ":" + std::to_string(n) + ": unexpected line in enum StatusBit: " + line);
    }
  }
  if (!closed || bits.empty())
    throw AmalgamationError(file_name + ": no complete `enum StatusBit { ... };` with named bits");
  return bits;
}

}  // namespace rotorforge::codegen
