// The spec hash of design.json and of the header's banner: 64-bit FNV-1a over the spec's
// bytes (offset basis 14695981039346656037, prime 1099511628211). Stable across platforms
// and versions, so a header can be traced back to the exact spec text it came from.
#pragma once

#include <cstdint>
#include <string>

namespace rotorforge::codegen {

inline std::uint64_t fnv1a64(const std::string& bytes) noexcept {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// The hash as design.json and the banner print it: 16 lower-case hex digits.
std::string hash_hex(std::uint64_t h);
// Inverse of hash_hex; false unless the text is exactly 16 hex digits.
bool parse_hash_hex(const std::string& text, std::uint64_t& out) noexcept;

constexpr const char* kSpecHashAlgorithm = "FNV-1a 64";

}  // namespace rotorforge::codegen
