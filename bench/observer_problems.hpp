// The observer problems the LMI benchmarks solve (and bench/compare/cvxopt_lmi.py solves
// again with cvxopt, from the JSON that export_bench_inputs writes):
//   takeoff    the built-in take-off model of Section V-B, (58)-(60), ERRATA items 12-13
//   hover12    the design model (9) linearised at hover for Table 1 case 1: 12 states, all
//              measured (C = I, as (60) does for take-off), additive faults on the four
//              inputs (E = B, r = 4)
//   random-<n> random systems with n states, p = max(2, n/2) outputs and r = 1 fault, drawn
//              from fixed seeds; with p > r a generic system has no invariant zeros and is
//              observable, so (51) is feasible (the structural checks and the certificate
//              confirm it for every draw)
// Two ways of posing (51) are timed. Feasibility alone is what the design needs; but Y enters
// (51) only through He(Y C), so the part of Y with Y C + C^T Y^T = 0 (e.g. the skew part when
// C = I) is free, and a general-purpose SDP solver such as cvxopt refuses the problem
// ("Rank([G; A]) < n"). The min_gain objective (minimise t with ||Y|| <= t) pins every entry
// of Y; it needs the least decay rate as well (He(P A - Y C) + 2 alpha P < 0), without which
// the minimum sits where (51) holds only by the strict margin and the certificate rightly
// refuses the answer. That form, with the built-in alpha = 1/s, is what both solvers are
// compared on.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "design/lmi/observer_problem.hpp"

namespace rotorforge::bench {

// (51) alone: the feasibility objective, no decay rate, no pole region.
observer::ObserverProblem lmi51_only(observer::ObserverProblem p);
// (51) with the min_gain objective and the built-in least decay rate, no pole region: the
// LMI rotorforge and cvxopt are both timed on.
observer::ObserverProblem lmi51_min_gain(observer::ObserverProblem p);

observer::ObserverProblem takeoff_observer();  // with the built-in default objective
observer::ObserverProblem hover_observer();    // with the built-in default objective
observer::ObserverProblem random_observer(int n, std::uint64_t seed);

// The n of the scaling series and the seed of each draw.
const std::vector<int>& random_series_sizes();
std::uint64_t random_series_seed(int n);

}  // namespace rotorforge::bench
