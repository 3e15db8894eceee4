// The generated update() allocates nothing: the global operator new is counted around
// many steps of the generated controllers and observer.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "paper_double.hpp"
#include "paper_float.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace {

// Steps the controller and observer of namespace NS along a helix-like reference.
template <class Ctrl, class Obs, class Ref, class S>
long allocations_while_stepping(int steps) {
  Ctrl ctrl;
  Obs obs;
  S x[12] = {};
  Ref r{};
  const long before = g_allocations.load();
  for (int k = 0; k < steps; ++k) {
    const S t = static_cast<S>(k) * Ctrl::kSamplePeriod;
    r.position[0] = static_cast<S>(std::cos(t));
    r.position[1] = static_cast<S>(std::sin(t));
    r.position[2] = static_cast<S>(0.5) * t;
    x[10] = static_cast<S>(0.4) * t;  // some motion, so that every branch of the law runs
    const auto c = ctrl.update(x, r);
    const S y[2] = {x[10], x[11]};
    const S u[1] = {c.u[3] - static_cast<S>(9.81)};
    obs.update(y, u);
    if (k == steps / 2) ctrl.reset();
  }
  return g_allocations.load() - before;
}

TEST(Allocation, GeneratedDoubleControllerAndObserverAllocateNothing) {
  // GIVEN the counter works at all
  const long before = g_allocations.load();
  ::operator delete(::operator new(16));  // a call, not a new-expression: never elided
  ASSERT_EQ(g_allocations.load() - before, 1);
  // WHEN thousands of update() calls run, THEN no allocation happens
  EXPECT_EQ((allocations_while_stepping<paper_double::Controller, paper_double::FaultObserver, paper_double::Reference,
                                        double>(5000)),
            0);
}

TEST(Allocation, GeneratedFloatControllerAndObserverAllocateNothing) {
  EXPECT_EQ((allocations_while_stepping<paper_float::Controller, paper_float::FaultObserver, paper_float::Reference,
                                        float>(5000)),
            0);
}

}  // namespace
