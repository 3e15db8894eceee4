// The firmware loop on a Cortex-M4F (QEMU's mps2-an386): SysTick, counting the 25 MHz core
// clock down, for the timing; semihosting for the console. Start-up, vector table and linker
// script are the target test's (tests/target/firmware).
#include <cstdint>

#include "firmware_loop.hpp"
#include "semihosting.hpp"

namespace {

// SysTick (ARMv7-M System Control Space): CSR, RVR, CVR.
volatile std::uint32_t& systick_csr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E010u);
volatile std::uint32_t& systick_rvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E014u);
volatile std::uint32_t& systick_cvr = *reinterpret_cast<volatile std::uint32_t*>(0xE000E018u);
constexpr std::uint32_t kCoreHz = 25000000u;  // mps2-an386 SYSCLK

struct TargetPlatform {
  // Extends the 24-bit down-counter to 32 bits by counting its wraps (each call must come
  // within one wrap, 0.67 s, of the last: the loop calls it at every update).
  static std::uint32_t now_ns() {
    static std::uint32_t last = 0, high = 0;
    const std::uint32_t now = (0xFFFFFFu - systick_cvr) & 0xFFFFFFu;
    if (now < last) high += 0x1000000u;
    last = now;
    return (high + now) * (1000000000u / kCoreHz);
  }
  static void write(const char* text) { semihosting::write0(text); }
};

}  // namespace

extern "C" int program_main() {
  systick_rvr = 0xFFFFFFu;
  systick_cvr = 0u;
  systick_csr = 0x5u;  // enabled, core clock, no interrupt
  return firmware_loop::run_firmware_loop<TargetPlatform>();
}
