// The process group's pieces the tuner relies on: the split of n jobs into contiguous blocks
// (empty ones when there are more ranks than jobs) and the all-gather that hands every rank
// all blocks in rank order, bit for bit. Run as one process by ctest and under mpirun -np 3
// (process_group_all_gather_under_mpirun), where the all-gather crosses ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "design/verify/process_group.hpp"

namespace rotorforge::verify {
namespace {

TEST(ProcessGroupBlocks, CoverTheJobsInOrderWithSizesWithinOne) {
  for (long total : {0L, 1L, 2L, 5L, 7L, 64L})
    for (int size : {1, 2, 3, 4, 8}) {
      long next = 0, smallest = total, largest = 0;
      for (int r = 0; r < size; ++r) {
        long first = -1, count = -1;
        ProcessGroup::block_of(total, r, size, first, count);
        EXPECT_EQ(first, next) << total << " jobs, rank " << r << " of " << size;
        EXPECT_GE(count, 0);
        next = first + count;
        smallest = std::min(smallest, count);
        largest = std::max(largest, count);
      }
      EXPECT_EQ(next, total) << total << " jobs over " << size;
      EXPECT_LE(largest - smallest, 1) << total << " jobs over " << size;
    }
}

TEST(ProcessGroupBlocks, MoreRanksThanJobsLeaveSomeRanksEmpty) {
  // GIVEN the 2 runs of one point on 2 scenarios WHEN 3 ranks share them THEN one rank has
  // none, and each run has exactly one rank.
  std::vector<long> counts;
  for (int r = 0; r < 3; ++r) {
    long first = 0, count = 0;
    ProcessGroup::block_of(2, r, 3, first, count);
    counts.push_back(count);
  }
  EXPECT_EQ(counts, (std::vector<long>{0, 1, 1}));
  long first = 0, count = 0;
  ProcessGroup::block_of(0, 1, 3, first, count);
  EXPECT_EQ(count, 0);
}

TEST(ProcessGroupAllGather, EveryRankGetsEveryBlockInRankOrderBitForBit) {
  const ProcessGroup& g = ProcessGroup::world();
  // Rank r gives r + 1 values, except every second rank gives none (an empty block); the
  // values include what must survive unchanged: NaN, infinities, -0 and a subnormal.
  auto block = [](int r) {
    std::vector<double> v;
    if (r % 2 == 1) return v;
    const double special[] = {std::numeric_limits<double>::quiet_NaN(), -0.0, INFINITY, -INFINITY, 4.9e-324};
    for (int i = 0; i <= r; ++i) v.push_back(i < 5 ? special[i] : 100.0 * r + i);
    v.push_back(0.1 * r);
    return v;
  };
  std::vector<double> want;
  for (int r = 0; r < g.size(); ++r) {
    const std::vector<double> b = block(r);
    want.insert(want.end(), b.begin(), b.end());
  }
  const std::vector<double> got = g.all_gather(block(g.rank()));
  ASSERT_EQ(got.size(), want.size()) << "rank " << g.rank() << " of " << g.size();
  EXPECT_EQ(std::memcmp(got.data(), want.data(), want.size() * sizeof(double)), 0) << "rank " << g.rank();
  // All blocks empty: nothing, on every rank.
  EXPECT_TRUE(g.all_gather({}).empty());
}

}  // namespace
}  // namespace rotorforge::verify
