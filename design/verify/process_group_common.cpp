#include "design/verify/process_group.hpp"

namespace rotorforge::verify {

void ProcessGroup::block_of(long total, int rank, int size, long& first, long& count) noexcept {
  // Rank r takes [r N / R, (r + 1) N / R): sizes differ by at most one.
  const long r = rank, n = size;
  first = total * r / n;
  count = total * (r + 1) / n - first;
}

void ProcessGroup::block(long total, long& first, long& count) const noexcept {
  block_of(total, rank_, size_, first, count);
}

}  // namespace rotorforge::verify
