#include "design/verify/process_group.hpp"

namespace rotorforge::verify {

void ProcessGroup::block(long total, long& first, long& count) const noexcept {
  // Rank r takes [r N / R, (r + 1) N / R): sizes differ by at most one.
  const long r = rank_, n = size_;
  first = total * r / n;
  count = total * (r + 1) / n - first;
}

}  // namespace rotorforge::verify
