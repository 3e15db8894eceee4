// The pool runs every job exactly once and reports failures deterministically; this is what
// the bit-for-bit reproducibility of the tuner across thread counts rests on.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "design/tuning/thread_pool.hpp"

namespace rotorforge::tuning {
namespace {

TEST(ThreadPool, RunsEveryJobOnceIntoItsOwnSlot) {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    EXPECT_EQ(pool.size(), threads);
    for (int round = 0; round < 20; ++round) {  // batches reuse the same workers
      std::vector<int> hits(257, 0);
      std::vector<double> out(hits.size(), 0.0);
      pool.run(hits.size(), [&](std::size_t i) {
        ++hits[i];
        out[i] = std::sqrt(static_cast<double>(i));
      });
      for (std::size_t i = 0; i < hits.size(); ++i) {
        ASSERT_EQ(hits[i], 1) << "job " << i << " with " << threads << " threads";
        ASSERT_EQ(out[i], std::sqrt(static_cast<double>(i)));
      }
    }
  }
}

TEST(ThreadPool, UsesSeveralThreadsWhenAsked) {
  ThreadPool pool(2);
  std::atomic<int> running{0}, peak{0};
  pool.run(64, [&](std::size_t) {
    const int now = ++running;
    int p = peak.load();
    while (now > p && !peak.compare_exchange_weak(p, now)) {
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    --running;
  });
  EXPECT_EQ(peak.load(), 2);
}

TEST(ThreadPool, RethrowsTheFailureOfTheLowestIndexAfterAllJobsRan) {
  ThreadPool pool(2);
  std::atomic<int> ran{0};
  try {
    pool.run(50, [&](std::size_t i) {
      ++ran;
      if (i == 7 || i == 31) throw std::runtime_error("job " + std::to_string(i));
    });
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "job 7");
  }
  EXPECT_EQ(ran.load(), 50);
  // The pool still works after a failed batch.
  std::vector<int> v(10, 0);
  pool.run(v.size(), [&](std::size_t i) { v[i] = static_cast<int>(i); });
  EXPECT_EQ(v[9], 9);
}

TEST(ThreadPool, ZeroThreadsMeansOnePerCore) {
  EXPECT_GE(ThreadPool::resolve(0), 1);
  EXPECT_EQ(ThreadPool::resolve(3), 3);
}

}  // namespace
}  // namespace rotorforge::tuning
