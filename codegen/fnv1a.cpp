#include "codegen/fnv1a.hpp"

#include <cstdio>

namespace rotorforge::codegen {

std::string hash_hex(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

bool parse_hash_hex(const std::string& text, std::uint64_t& out) noexcept {
  if (text.size() != 16) return false;
  std::uint64_t h = 0;
  for (char c : text) {
    int d;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
    else return false;
    h = (h << 4) | static_cast<std::uint64_t>(d);
  }
  out = h;
  return true;
}

}  // namespace rotorforge::codegen
