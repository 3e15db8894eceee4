// The Cortex-M4F test program: replays every case of the replay table (tests/target/
// replay_data.hpp) through one Controller of the generated float header, in order, and
// prints each command through semihosting as one line
//
//   c <index> <status> <u1> <u2> <u3> <u4> <Omega1^2> ... <Omega4^2> <stack bytes>
//
// after a line "filter <a00> <a01> <a10> <a11>" with the command filters' coefficients as
// the target computed them (the bound of the comparison uses their actual difference).
// status and the eight floats as 8 hex digits (the float's bits), the stack as a decimal:
// the deepest stack the call to update() used, from a painted stack (every word below the
// stack pointer set to a pattern before the call, the lowest word that changed after it).
// Each call is bracketed by calls of rf_mark(), whose address the instruction-counting QEMU
// plugin of bench/ watches; a few bare pairs first give the cost of the brackets themselves.
#include <cstdint>

#include "replay_data.hpp"
#include "semihosting.hpp"
#include "target_ctrl.hpp"

extern "C" __attribute__((noinline, used)) void rf_mark() { __asm__ volatile("" ::: "memory"); }

namespace {

// The class replayed: the Controller, or (replay_ftc.elf, for the cost figures of
// bench/target_cost.sh only) the FaultTolerantController of a header with the all-rotor
// observer, whose update() has the same signature.
#ifndef REPLAY_CONTROLLER
#define REPLAY_CONTROLLER target_ctrl::Controller
#endif
REPLAY_CONTROLLER g_controller;

// The call measured: one control step, out of line so that its frame counts.
__attribute__((noinline)) target_ctrl::Command control_step(const float (&x)[12],
                                                            const target_ctrl::Reference& r) {
  return g_controller.update(x, r);
}

constexpr unsigned kPaintWords = 1024;  // 4 KiB painted below the caller's stack pointer
constexpr std::uint32_t kPaint = 0xC5A5C5A5u;

char* put_hex(char* p, std::uint32_t v) {
  static const char digits[] = "0123456789abcdef";
  *p++ = ' ';
  for (int shift = 28; shift >= 0; shift -= 4) *p++ = digits[(v >> shift) & 0xFu];
  return p;
}

char* put_dec(char* p, unsigned v) {
  char tmp[12];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10u);
    v /= 10u;
  } while (v != 0u);
  *p++ = ' ';
  while (n > 0) *p++ = tmp[--n];
  return p;
}

}  // namespace

extern "C" int program_main() {
  for (int i = 0; i < 4; ++i) {
    rf_mark();
    rf_mark();
  }
  semihosting::write0("calibration 4\n");

  // The command filters' exp(A h) as this machine computes it (expf, cosf, sinf of the C
  // library): the same configure() with the same gains as the controller's own filters.
  char line[160];
  {
    const auto& cfg = target_ctrl::detail::ControllerConstants<void>::kConfig;
    const target_ctrl::detail::rotorforge::CommandFilter<float> filter(
        cfg.gains.filter_frequency, cfg.gains.filter_damping, cfg.sample_period);
    char* p = line;
    for (const char* t = "filter"; *t;) *p++ = *t++;
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) p = put_hex(p, replay::to_bits(filter.transition(i, j)));
    }
    *p++ = '\n';
    *p = '\0';
    semihosting::write0(line);
  }

  for (unsigned i = 0; i < replay::kCaseCount; ++i) {
    float x[12];
    target_ctrl::Reference r;
    replay::load(replay::kCases[i], x, r);

    std::uint32_t* sp;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    volatile std::uint32_t* bottom = sp - kPaintWords;
    for (volatile std::uint32_t* w = bottom; w < sp; ++w) *w = kPaint;

    rf_mark();
    const target_ctrl::Command c = control_step(x, r);
    rf_mark();

    volatile std::uint32_t* w = bottom;
    while (w < sp && *w == kPaint) ++w;
    const unsigned stack_bytes = static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(sp) -
                                                       reinterpret_cast<std::uintptr_t>(w));

    char* p = line;
    *p++ = 'c';
    p = put_dec(p, i);
    p = put_hex(p, c.status);
    for (int k = 0; k < 4; ++k) p = put_hex(p, replay::to_bits(c.u[k]));
    for (int k = 0; k < 4; ++k) p = put_hex(p, replay::to_bits(c.rotor_speed_squared[k]));
    p = put_dec(p, stack_bytes);
    *p++ = '\n';
    *p = '\0';
    semihosting::write0(line);
  }
  semihosting::write0("end\n");
  return 0;
}
