// A counter-based random stream (Random123's Philox4x64-10, Salmon et al., SC'11): the n-th
// number of stream (seed, draw, stream) is a pure function of those four integers, so a
// Monte Carlo draw gets the same numbers whichever thread, rank or batch flies it, and
// `verify --draw K` replays draw K alone. Counter = {draw, stream, block, 0}, key = {seed,
// kKeyTag}; each block gives four 64-bit words, consumed in order.
#pragma once

#include <cstdint>

#include <Random123/boxmuller.hpp>
#include <Random123/philox.h>
#include <Random123/uniform.hpp>

namespace rotorforge::sim {

class CounterStream {
 public:
  CounterStream(std::uint64_t seed, std::uint64_t draw, std::uint64_t stream) noexcept {
    ctr_ = {{draw, stream, 0, 0}};
    key_ = {{seed, kKeyTag}};
  }

  std::uint64_t next_u64() noexcept {
    if (used_ == 4) refill();
    return block_[used_++];
  }
  // Uniform in (0, 1] (Random123's u01: as dense as a double allows, never 0).
  double uniform() noexcept { return r123::u01<double>(next_u64()); }
  // Standard normal by Box-Muller on two words (Random123's boxmuller); the second value of
  // each pair is kept for the next call.
  double normal() noexcept {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const std::uint64_t a = next_u64(), b = next_u64();
    const r123::double2 p = r123::boxmuller(a, b);
    spare_ = p.y;
    has_spare_ = true;
    return p.x;
  }

 private:
  // Distinguishes these streams from any other use of Philox with the same seed.
  static constexpr std::uint64_t kKeyTag = 0x726f746f72666f72ULL;  // "rotorfor"
  void refill() noexcept {
    const r123::Philox4x64::ctr_type out = r123::Philox4x64()(ctr_, key_);
    for (int i = 0; i < 4; ++i) block_[i] = out[i];
    ++ctr_[2];
    used_ = 0;
  }
  r123::Philox4x64::ctr_type ctr_;
  r123::Philox4x64::key_type key_;
  std::uint64_t block_[4] = {0, 0, 0, 0};
  int used_ = 4;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace rotorforge::sim
