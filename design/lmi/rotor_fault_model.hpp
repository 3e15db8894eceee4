// The all-rotor fault model: an additive fault on each of U1..U4, i.e. any loss of rotor
// effectiveness seen through the allocation (10) (a rotor i at (1 - delta) of its kappa_i
// and tau_i adds f = -delta B_i Omega_i^2 to U, B_i the mixer's column of rotor i).
//
// States x = [phi, dphi, theta, dtheta, psi, dpsi, z, dz] (the channels U acts on directly),
// all measured (C = I8). With the vehicle's own products of rates, gyroscopic term and tilt
// moved into the known input (they are functions of the measured state and of the command),
// (9) corrected by ERRATA items 2-5 is exactly
//   d(dphi)/dt   = -a3 dphi   + u1 + f1,   u1 = U1 + a1 dtheta dpsi - a2 varpi dtheta
//   d(dtheta)/dt = -a6 dtheta + u2 + f2,   u2 = U2 + a4 dphi dpsi + a5 varpi dphi
//   d(dpsi)/dt   = -a8 dpsi   + u3 + f3,   u3 = U3 + a7 dphi dtheta
//   d(dz)/dt     = -a11 dz    + u4 + f4,   u4 = cos(phi) cos(theta) U4 - g
// with f4 the fault's vertical acceleration, cos(phi) cos(theta) times the thrust fault. So
// A is block diagonal ([[0, 1], [0, -a]] per channel), B = E (one column per channel), and
// the observer is linear and exact whatever the attitude (to the input being held over the
// sample period). The hover linearisation of (9) has the same A: the products and the tilt
// are the parts it drops.
#pragma once

#include "design/lmi/observer_problem.hpp"
#include "runtime/vehicle.hpp"

namespace rotorforge::observer {

constexpr int kRotorFaultStates = 8;
constexpr int kRotorFaultChannels = 4;

// The problem for the vehicle, with the fast (proportional-integral) law, learning rate
// gamma I4 and integral weight sigma, and the default objective and pole region.
ObserverProblem rotor_fault_problem(const VehicleParams<double>& vehicle, double gamma, double sigma);

}  // namespace rotorforge::observer
