#include "design/sim/scenario.hpp"

namespace rotorforge::sim {

VehicleParams<double> Scenario::plant_params(const VehicleParams<double>& nominal) const noexcept {
  VehicleParams<double> p = nominal;
  for (int i = 0; i < 3; ++i) {
    p.inertia[i] *= inertia_scale[i];
    p.rotational_drag[i] *= drag_scale;
    p.translational_drag[i] *= drag_scale;
  }
  p.mass *= mass_scale;
  return p;
}

namespace {

Scenario paper(const char* name, const char* description) {
  Scenario s;
  s.name = name;
  s.description = description;
  s.duration = 20.0;
  s.reference.kind = ReferenceSpec::Kind::kPaperHelix;
  return s;
}

Scenario climb(const char* name, const char* description, FaultSpec fault) {
  Scenario s;
  s.name = name;
  s.description = description;
  s.duration = 30.0;
  s.reference.kind = ReferenceSpec::Kind::kClimb;
  s.reference.point[2] = 5.0;
  s.reference.climb_rate = 1.0;
  s.fault = std::move(fault);
  return s;
}

std::vector<Scenario> make_builtins() {
  std::vector<Scenario> v;
  v.push_back(paper("paper-I", "Scenario I: nominal vehicle, start at rest at the origin"));
  {
    Scenario s = paper("paper-I-offset",
                       "Scenario I, second initial state: 1 m off in x and y, 0.5 m below, "
                       "yaw 0.3 rad, roll and pitch 0.1 rad");
    s.initial_state = {0.1, 0, -0.1, 0, 0.3, 0, 1.0, 0, -1.0, 0, -0.5, 0};
    v.push_back(s);
  }
  {
    Scenario s = paper("paper-II", "Scenario II: plant inertia 25 % below nominal on all axes");
    s.inertia_scale = {0.75, 0.75, 0.75};
    v.push_back(s);
    s.name = "paper-II-filtered";
    s.description = "Scenario II with the control filter 8/(s+8) on U1..U3 (Fig. 5(b))";
    s.control_filter = true;
    v.push_back(s);
  }
  {
    Scenario s = paper("paper-III",
                       "Scenario III: plant J_z 45 % above nominal, band-limited white noise "
                       "(power 0.005, 0.01 s, clipped to 0.3) on the six acceleration channels");
    s.inertia_scale = {1.0, 1.0, 1.45};
    s.noise.enabled = true;
    v.push_back(s);
  }
  v.push_back(climb("climb-step-fault",
                    "Take-off to 5 m and hover on the full plant, thrust fault of Fig. 9",
                    FaultSpec::paper_steps()));
  v.push_back(climb("climb-sine-fault",
                    "Take-off to 5 m and hover on the full plant, thrust fault 1.5 sin t",
                    FaultSpec::paper_sine()));
  return v;
}

}  // namespace

const std::vector<Scenario>& builtin_scenarios() {
  static const std::vector<Scenario> list = make_builtins();
  return list;
}

const Scenario* find_scenario(const std::vector<Scenario>& list, const std::string& name) noexcept {
  for (const Scenario& s : list)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace rotorforge::sim
