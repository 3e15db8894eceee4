// Reference trajectories: position, velocity, acceleration, yaw and its derivatives,
// evaluated analytically (or from the polynomials of a data reference) so the position
// loop's dv1, dv3, dv5 are exact (eq. 20-40).
#pragma once

#include <memory>
#include <string>

#include "design/sim/trajectory.hpp"
#include "runtime/types.hpp"

namespace rotorforge::sim {

struct ReferenceSpec {
  enum class Kind {
    kPaperHelix,  // Section V.A: {cos t, sin t, 0.5 t, sin 0.5 t}
    kHover,       // hold `point` and `yaw`
    kClimb,       // vertical take-off: smooth climb to `point`[2] at `climb_rate`, then hover
    kCircle,      // circle of `radius` about `point`'s x, y at `height`, one lap per `period`
    kFigure8,     // figure eight (lemniscate of Gerono) of half-width `radius`, likewise
    kWaypoints,   // minimum-snap polynomial through waypoints (waypoint_reference.hpp)
    kSamples      // smoothing spline or Hermite interpolant of samples (sample_reference.hpp)
  };
  Kind kind = Kind::kPaperHelix;
  double point[3] = {0, 0, 0};  // hover / climb target [m]
  double yaw = 0;               // [rad]
  double climb_rate = 0.5;      // [m/s]
  double radius = 1.0;          // circle, figure8 [m]
  double period = 10.0;         // circle, figure8: time of one lap [s]
  double height = 1.0;          // circle, figure8: altitude [m]
  // waypoints, samples: the trajectory built from the data (shared, immutable).
  std::shared_ptr<const Trajectory> trajectory;
};

const char* to_string(ReferenceSpec::Kind k) noexcept;
// Returns false when name is not a known kind.
bool parse_reference_kind(const std::string& name, ReferenceSpec::Kind& out) noexcept;

Reference<double> evaluate(const ReferenceSpec& spec, double t) noexcept;

// Whether evaluate() gives the same reference for a and b at every t: every field equal and
// the same trajectory object (a trajectory is compared by identity, not by its data). The
// batched engine evaluates such a reference once per step for all its lanes.
bool same_reference(const ReferenceSpec& a, const ReferenceSpec& b) noexcept;

}  // namespace rotorforge::sim
