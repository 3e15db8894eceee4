// The firmware loop on the host: steady_clock for the timing, stdout for the console.
#include <chrono>
#include <cstdint>
#include <cstdio>

#include "firmware_loop.hpp"

namespace {

struct HostPlatform {
  static std::uint32_t now_ns() {
    using namespace std::chrono;
    return static_cast<std::uint32_t>(duration_cast<nanoseconds>(steady_clock::now().time_since_epoch()).count());
  }
  static void write(const char* text) { std::fputs(text, stdout); }
};

}  // namespace

int main() { return firmware_loop::run_firmware_loop<HostPlatform>(); }
