// Reading an input file with a size limit (design/common/limits.hpp): at most limit + 1
// bytes are read, so a device (/dev/zero) or a FIFO that never ends is refused instead of
// read until memory runs out, and a FIFO without a writer reads as empty instead of blocking.
#pragma once

#include <cstddef>
#include <string>

namespace rotorforge {

// The file's bytes; throws InputError(path, 0, field) when it cannot be opened or read, is a
// folder, or holds more than `limit` bytes (the message names `limit_name`).
std::string read_bounded(const std::string& path, std::size_t limit, const std::string& field,
                         const std::string& limit_name);

}  // namespace rotorforge
