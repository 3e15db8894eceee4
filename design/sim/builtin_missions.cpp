#include "design/sim/builtin_missions.hpp"

#include "design/sim/waypoint_reference.hpp"

namespace rotorforge::sim {

namespace {

Scenario waypoint_mission(const char* name, const char* description, double duration,
                          const std::vector<Waypoint>& points) {
  Scenario s;
  s.name = name;
  s.description = description;
  s.duration = duration;
  s.reference.kind = ReferenceSpec::Kind::kWaypoints;
  s.reference.trajectory = waypoints_at_times(points);
  return s;
}

}  // namespace

std::vector<Scenario> builtin_missions() {
  std::vector<Scenario> v;
  // Rest to 2 m in 4 s, hold for 8 s, down again in 4 s; every leg a minimum-snap segment.
  v.push_back(waypoint_mission("takeoff-hover-land",
                               "Take-off to 2 m in 4 s, hover for 8 s, land in 4 s (minimum-snap waypoints)", 20.0,
                               {{0, {0, 0, 0}, 0}, {4, {0, 0, 2}, 0}, {12, {0, 0, 2}, 0}, {16, {0, 0, 0}, 0}}));
  // A 2 m square at 2 m altitude after the climb: a stop of 0.5 s at every corner (a
  // repeated waypoint), so each side is a rest-to-rest minimum-snap segment along a
  // straight line, 4 s long. 4 s, not 3: a 2 m rest-to-rest leg asks for an angular
  // acceleration of the tilt that falls with the fourth power of its time, and in 3 s it
  // needs 2.03 rad/s^2, more than the 1.57 rad/s^2 of Table 1's vehicle at 1924 rad/s (the
  // plausibility check refuses such a mission in a tuning set); in 4 s 0.64 rad/s^2.
  v.push_back(waypoint_mission("waypoint-square",
                               "Climb to 2 m, then a 2 m square, 4 s per side with a 0.5 s stop at every corner", 24.0,
                               {{0, {0, 0, 0}, 0},
                                {3, {0, 0, 2}, 0},
                                {4, {0, 0, 2}, 0},
                                {8, {2, 0, 2}, 0},
                                {8.5, {2, 0, 2}, 0},
                                {12.5, {2, 2, 2}, 0},
                                {13, {2, 2, 2}, 0},
                                {17, {0, 2, 2}, 0},
                                {17.5, {0, 2, 2}, 0},
                                {21.5, {0, 0, 2}, 0}}));
  {
    Scenario s;
    s.name = "figure8";
    s.description = "Figure eight 1.5 m wide each side at 1 m altitude, 12 s per lap, from hover at its centre";
    s.duration = 24.0;
    s.reference.kind = ReferenceSpec::Kind::kFigure8;
    s.reference.radius = 1.5;
    s.reference.period = 12.0;
    s.reference.height = 1.0;
    s.initial_state[kZ] = 1.0;
    v.push_back(s);
  }
  return v;
}

}  // namespace rotorforge::sim
