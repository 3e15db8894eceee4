// The resource limits of the design tool (docs/spec.md, "Limits"; docs/bad-input.md, class
// 3). Each is checked before the work or the allocation it bounds, and the error names it.
// They are far above anything the paper or a real vehicle needs, and low enough that no
// input makes a command run for hours, hold gigabytes, or read forever.
#pragma once

#include <cstddef>

namespace rotorforge::limits {

// Input files, read at most limit + 1 bytes (so /dev/zero or a FIFO cannot read forever).
constexpr std::size_t kMaxSpecBytes = 1u << 20;         // a spec (YAML): 1 MiB
constexpr std::size_t kMaxDesignJsonBytes = 16u << 20;  // design.json, gains.json, observer.json: 16 MiB
constexpr std::size_t kMaxCsvBytes = 64u << 20;         // --inputs, waypoint and sample CSVs: 64 MiB

// Simulation work: integration steps of one run (duration / step of one scenario), of one
// pass over every scenario of a spec, and rows of one trace.csv (duration / trace period).
constexpr double kMaxStepsPerRun = 1e8;
constexpr double kMaxStepsPerSpec = 4e8;
constexpr double kMaxTraceRows = 1e7;
// Tuning work: budget x (1 + monte_carlo) x the steps of the tuning scenarios (the default
// tuning is 2.2e8; 2e10 is about a day of one core, and no product of the keys' own bounds
// can overflow past it unnoticed).
constexpr double kMaxTuningSteps = 2e10;

// The observer LMI (51): states of A (the SDP grows with n^2 unknowns; 16 states solve in
// about 4 s with the decay-rate bisection, 40 states took 347 s).
constexpr int kMaxObserverStates = 16;

}  // namespace rotorforge::limits
