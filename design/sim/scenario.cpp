#include "design/sim/scenario.hpp"

#include "design/sim/builtin_missions.hpp"

namespace rotorforge::sim {

VehicleParams<double> Scenario::plant_params(const VehicleParams<double>& nominal) const noexcept {
  VehicleParams<double> p = nominal;
  for (int i = 0; i < 3; ++i) {
    p.inertia[i] *= inertia_scale[i];
    p.rotational_drag[i] *= drag_scale;
    p.translational_drag[i] *= drag_scale;
  }
  p.mass *= mass_scale;
  for (int i = 0; i < 4; ++i) {
    p.rotor_thrust_coefficient[i] *= rotor_effectiveness[i];
    p.rotor_drag_torque_coefficient[i] *= rotor_effectiveness[i];
  }
  return p;
}

VehicleParams<double> Scenario::plant_params_after_loss(const VehicleParams<double>& nominal) const noexcept {
  VehicleParams<double> p = plant_params(nominal);
  if (rotor_loss.active()) {
    p.rotor_thrust_coefficient[rotor_loss.rotor - 1] *= 1.0 - rotor_loss.fraction;
    p.rotor_drag_torque_coefficient[rotor_loss.rotor - 1] *= 1.0 - rotor_loss.fraction;
  }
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
    // Not the paper's: the position loop's integral action against a model error that (40)
    // alone leaves as a steady error (issue "flyable by construction": <= 3 mm).
    Scenario s = paper("paper-I-mass-10", "Scenario I with the plant's mass 10 % above the controller's model");
    s.mass_scale = 1.1;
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
  // Section V.B on the linear take-off model (58)-(60), then on the full plant, starting
  // off the vertical (0.5 m, -0.5 m, yaw 0.2 rad) so that the attitude loop works too.
  const std::vector<std::pair<std::string, FaultSpec>> faults = {
      {"step", FaultSpec::paper_steps()}, {"sine", FaultSpec::paper_sine()}};
  for (const auto& [kind, fault] : faults) {
    const std::string what = kind == "step" ? "thrust fault of Fig. 9 (1, 1.5 from 7 s, 0.5 after 20 s)"
                                            : "thrust fault 1.5 sin t (Fig. 10)";
    Scenario t = climb(("takeoff-" + kind + "-fault").c_str(),
                       ("Vertical take-off to 5 m on the linear model (58)-(60), " + what).c_str(), fault);
    t.plant = model::PlantModel::kVerticalTakeoff;
    v.push_back(t);
    Scenario c = climb(("climb-" + kind + "-fault").c_str(),
                       ("Take-off to 5 m and hover on the full plant from (0.5, -0.5, 0) m, yaw 0.2 rad, " + what).c_str(),
                       fault);
    c.initial_state[kX] = 0.5;
    c.initial_state[kY] = -0.5;
    c.initial_state[kPsi] = 0.2;
    v.push_back(c);
  }
  // Fault-tolerant variants: the observer's estimate is subtracted in U4.
  for (const char* base : {"takeoff-step-fault", "takeoff-sine-fault", "climb-step-fault", "climb-sine-fault"}) {
    Scenario s = *find_scenario(v, base);
    s.name += "-ftc";
    s.description += "; fault compensated with the observer's estimate";
    s.fault_compensation = true;
    v.push_back(s);
  }
  // Noisy variants: the observer reads y with the spec's observer.measurement_noise (the plain
  // scenarios stay noise-free).
  for (const char* base : {"takeoff-step-fault", "takeoff-sine-fault", "climb-step-fault", "climb-sine-fault",
                           "takeoff-step-fault-ftc", "takeoff-sine-fault-ftc"}) {
    Scenario s = *find_scenario(v, base);
    s.name += "-noisy";
    s.description += "; the observer's measurements carry the spec's observer.measurement_noise";
    s.observer_noise = true;
    v.push_back(s);
  }
  // All-rotor faults: rotor 1 loses 20 % / 40 % of its effectiveness at t = 5 s during the
  // helix; the all-rotor observer estimates the faults on U1..U4, and the -ftc variants
  // subtract them.
  for (int percent : {20, 40}) {
    const std::string n = std::to_string(percent);
    Scenario s = paper(("helix-rotor1-loss-" + n).c_str(), "");
    s.description = "Scenario I; rotor 1 loses " + n + " % of its thrust and drag torque at t = 5 s (estimated, not compensated)";
    s.rotor_loss = RotorLoss{1, percent / 100.0, 5.0};
    v.push_back(s);
    s.name += "-ftc";
    s.description = "Scenario I; rotor 1 loses " + n + " % at t = 5 s, compensated with the all-rotor observer's estimates";
    s.fault_compensation = true;
    v.push_back(s);
  }
  for (Scenario& m : builtin_missions()) v.push_back(std::move(m));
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
