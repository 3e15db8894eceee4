// Counts heap allocations of the whole program: allocation_counter.cpp replaces the global
// operator new. The benchmarks report allocations per call as a counter, so "update() and the
// RK4 step do not allocate" is a measured figure, not a claim.
#pragma once

namespace rotorforge::bench {

// Allocations made through operator new since the program started.
long allocations() noexcept;

}  // namespace rotorforge::bench
