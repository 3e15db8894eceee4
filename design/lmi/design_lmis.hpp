// The LMIs solved for an observer design, in the unknowns P = P^T (n x n), Y (n x p),
// F (r x p), with Q = P A - Y C = P (A - L C) once L = P^-1 Y (52):
//
//   normalisation   P >= I. Every condition below is homogeneous in (P, Y, F, t), so a
//                   solution can be scaled at will; fixing the scale keeps the SDP bounded
//                   and the strict margins meaningful.
//   equality_51     E^T P = F C (51); eliminated by the LMI layer (standard_form.hpp).
//   lyapunov_51     He(Q) < 0 (51)                                 law = adaptive, (49)
//   fast_law_lmi    Xi = [[He(Q), -Q^T E], [-E^T Q, -2 sigma E^T P E]] < 0      law = fast
//   decay_rate      He(Q) + 2 alpha P < 0: every error decays at least like exp(-alpha t)
//   disk            [[-r P, Q - c P], [Q^T - c P, -r P]] < 0: eig(A - L C) in |z - c| < r
//   sector          [[sin(th) He(Q), cos(th)(Q - Q^T)], [cos(th)(Q^T - Q), sin(th) He(Q)]] < 0:
//                   eig(A - L C) within th of the negative real axis (damping >= cos th)
//   min_gain        [[t I, Y], [Y^T, t I]] >= 0, i.e. ||Y|| <= t; minimise t. With P >= I,
//                   ||L|| = ||P^-1 Y|| <= t.
//   hinf_brl        [[He(Q) + I, Y], [Y^T, -g I]] < 0; minimise g = gamma^2. The bounded real
//                   lemma (Boyd, El Ghaoui, Feron, Balakrishnan, "Linear Matrix Inequalities in
//                   System and Control Theory", SIAM 1994, sec. 6.3.2, with the Schur
//                   complement of the output term) for the state-error dynamics (48) driven by
//                   noise v on the measurement, y = C x + v:
//                       de_x/dt = (A - L C) e_x + L v,   z = e_x,
//                   with V = e_x^T P e_x: dV/dt + z^T z - gamma^2 v^T v < 0 for all (e_x, v) != 0
//                   is this LMI (P L = Y), so gamma bounds the L2 gain from v to e_x, with the
//                   same P, Y as (51) and E^T P = F C imposed. The fault estimate's own noise
//                   path (df^/dt = Gamma F v under (49)) is not in it: the paper's Lyapunov
//                   function (53) has no e_f term to bound it with (its dV/dt (56) has a zero
//                   e_f block), so the gain certified is that of the state error at a given
//                   fault estimate.
// The region LMIs are Chilali and Gahinet's (IEEE TAC 41(3), 1996), written for A_L^T with
// the same P, which keeps them linear in (P, Y).
//
// Derivation of the fast law's condition. With the PI law
//     df^/dt = -Gamma F (de_y/dt + sigma e_y),   e_y = C e_x,
// a constant fault (df/dt = 0), the error dynamics (48) de_x/dt = A_L e_x + E e_f, and
//     V = e_x^T P e_x + sigma^-1 e_f^T Gamma^-1 e_f,
//     dV/dt = e_x^T He(P A_L) e_x + 2 e_x^T P E e_f
//             - 2 sigma^-1 e_f^T F C (A_L e_x + E e_f) - 2 e_f^T F C e_x.
// With F C = E^T P (51) the two cross terms 2 e_x^T P E e_f and -2 e_f^T E^T P e_x cancel:
//     dV/dt = [e_x; e_f]^T [[He(Q), -sigma^-1 Q^T E], [-sigma^-1 E^T Q, -2 sigma^-1 E^T P E]] [e_x;
//     e_f].
// The congruence diag(I, sigma I) gives Xi above, linear in (P, Y) for a given sigma. Xi < 0
// makes dV/dt negative definite in (e_x, e_f): both errors converge exponentially, where (49)
// gives only dV/dt = e_x^T He(Q) e_x <= 0 (56). For a bounded df/dt the extra term
// -2 sigma^-1 e_f^T Gamma^-1 df/dt leaves the errors uniformly ultimately bounded, the bound
// shrinking as the margin of Xi grows.
#pragma once

#include <optional>

#include "design/lmi/observer_problem.hpp"
#include "design/lmi/problem.hpp"

namespace rotorforge::observer {

struct ObserverLmi {
  lmi::Problem problem;
  lmi::MatrixVar P, Y, F;
  std::optional<lmi::MatrixVar> t;  // min_gain: the bound on ||Y||; hinf: gamma^2
};

// alpha: the decay rate imposed (none when 0); the decay_rate objective varies it.
ObserverLmi build_observer_lmi(const ObserverProblem& p, double alpha);

}  // namespace rotorforge::observer
