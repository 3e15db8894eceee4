// Controller::update() allocates nothing: the global operator new of this test binary is
// replaced by a counting one.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/runtime/closed_loop.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// GCC pairs the inlined delete below with the library's new (not this replacement) and
// warns of a mismatch; both sides of the pair are the replacements, on malloc and free.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace rotorforge {
namespace {

TEST(ControllerAllocation, CounterSeesAllocations) {
  // The replacement is in effect (otherwise the next test would pass vacuously).
  const long before = g_allocations.load();
  int* p = new int(3);
  const long after = g_allocations.load();
  delete p;
  EXPECT_EQ(after - before, 1);
}

template <class T>
long allocations_during_flight(const ControllerConfig<T>& config) {
  Controller<T> c(config);  // construction may do what it likes; update() may not
  const testing::TestPlant plant;
  double x[12] = {};
  T xs[12];
  long counted = 0;
  for (int k = 0; k < 2000; ++k) {
    const Reference<T> rs = reference_cast<Reference<T>>(testing::paper_reference(k * 1e-3));
    for (int i = 0; i < 12; ++i) xs[i] = static_cast<T>(x[i]);
    if (k == 1000) xs[3] = std::numeric_limits<T>::quiet_NaN();  // the fail-safe path too
    const long before = g_allocations.load();
    const Command<T> cmd = c.update(xs, rs);
    counted += g_allocations.load() - before;
    double u[4];
    for (int i = 0; i < 4; ++i) u[i] = static_cast<double>(cmd.u[i]);
    plant.step_inputs(x, u, 0.0, 1e-3);
  }
  return counted;
}

TEST(ControllerAllocation, UpdateAllocatesNothing) {
  // GIVEN each attitude law and switching form, with the control filter on, double and float
  // WHEN 2000 updates are made in closed loop THEN not one allocation happens in update()
  ControllerConfig<double> d = testing::paper_config<double>();
  d.control_filter = true;
  EXPECT_EQ(allocations_during_flight(d), 0);
  d.law = AttitudeLaw::kBackstepping;
  d.switching = Switching::kTanh;
  EXPECT_EQ(allocations_during_flight(d), 0);
  ControllerConfig<float> f = testing::paper_config<float>();
  f.switching = Switching::kSaturation;
  EXPECT_EQ(allocations_during_flight(f), 0);
}

}  // namespace
}  // namespace rotorforge
