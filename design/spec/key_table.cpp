#include "design/spec/key_table.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "design/common/did_you_mean.hpp"
#include "design/spec/vehicle_presets.hpp"
#include "design/common/limits.hpp"
#include "design/common/text_checks.hpp"
#include "design/spec/verification_keys.hpp"
#include "runtime/gains.hpp"

namespace rotorforge::spec {

namespace {

using T = KeyType;
KeyInfo base(std::string path, KeyType type, std::string def) {
  KeyInfo k;
  k.path = std::move(path);
  k.type = type;
  k.default_yaml = std::move(def);
  return k;
}

KeyInfo num(std::string path, std::string def, double lo, double hi, bool lo_excl, std::string unit,
            std::string meaning) {
  KeyInfo k = base(std::move(path), T::kNumber, std::move(def));
  k.min = lo; k.max = hi; k.min_exclusive = lo_excl; k.unit = std::move(unit); k.meaning = std::move(meaning);
  return k;
}
KeyInfo integer(std::string path, std::string def, double lo, double hi, std::string meaning) {
  KeyInfo k = base(std::move(path), T::kInteger, std::move(def));
  k.min = lo; k.max = hi; k.meaning = std::move(meaning);
  return k;
}
KeyInfo list(std::string path, std::string def, int size, double lo, double hi, bool lo_excl,
             std::string unit, std::string meaning) {
  KeyInfo k = base(std::move(path), T::kNumberList, std::move(def));
  k.size = size; k.min = lo; k.max = hi; k.min_exclusive = lo_excl; k.unit = std::move(unit);
  k.meaning = std::move(meaning);
  return k;
}
KeyInfo str(std::string path, std::string def, std::string choices, std::string meaning) {
  KeyInfo k = base(std::move(path), T::kString, std::move(def));
  k.choices = std::move(choices); k.meaning = std::move(meaning);
  return k;
}
KeyInfo boolean(std::string path, std::string def, std::string meaning) {
  KeyInfo k = base(std::move(path), T::kBool, std::move(def));
  k.meaning = std::move(meaning);
  return k;
}
KeyInfo block(std::string path, std::string meaning, T type = T::kBlock) {
  KeyInfo k = base(std::move(path), type, "");
  k.meaning = std::move(meaning);
  return k;
}
KeyInfo gain(KeyInfo k, double tmin, double tmax) {
  k.tunable = true; k.tune_min = tmin; k.tune_max = tmax;
  return k;
}

// Gain defaults come from the runtime's default_gains(), their one source.
std::string yaml_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string yaml_list(const double* v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + yaml_number(v[i]);
  return s + "]";
}

// scenarios[].reference: what to track (design/sim/reference.hpp and the data references).
void add_reference_keys(std::vector<KeyInfo>& t) {
  t.push_back(block("scenarios[].reference", "What to track"));
  t.push_back(str("scenarios[].reference.type", "paper_helix", "paper_helix|hover|climb|circle|figure8|waypoints|samples",
                  "paper_helix: {cos t, sin t, 0.5 t, sin 0.5 t}; hover: hold point; climb: smooth climb to point; "
                  "circle, figure8: about point's x, y at height; waypoints: minimum-snap polynomial through file or "
                  "points; samples: a CSV of t and position (docs/missions.md)"));
  t.push_back(list("scenarios[].reference.point", "[0, 0, 0]", 3, -1e6, 1e6, false, "m",
                   "Hover or climb target; centre of circle and figure8 (x, y)"));
  t.push_back(num("scenarios[].reference.yaw", "0", -10, 10, false, "rad",
                  "Yaw to hold (hover, climb, circle, figure8; waypoints and samples without a yaw column)"));
  t.push_back(num("scenarios[].reference.climb_rate", "0.5", 0, 100, true, "m/s", "Peak climb speed"));
  t.push_back(num("scenarios[].reference.radius", "1.0", 0, 1e4, true, "m", "Radius of circle; half-width of figure8"));
  t.push_back(num("scenarios[].reference.period", "10.0", 0, 1e5, true, "s", "Time of one lap of circle or figure8"));
  t.push_back(num("scenarios[].reference.height", "1.0", -1e4, 1e4, false, "m", "Altitude of circle and figure8"));
  t.push_back(str("scenarios[].reference.file", "", "",
                  "waypoints: CSV with header t,x,y,z,yaw (x,y,z,yaw with speed); samples: CSV t,x,y,z[,yaw]"
                  "[,vx,vy,vz,ax,ay,az]; a path relative to the spec"));
  {
    KeyInfo k = base("scenarios[].reference.points", T::kNumberRows, "");
    k.min = -1e6;
    k.max = 1e6;
    k.unit = "s, m, m, m, rad";
    k.meaning = "waypoints given in the spec: [[t, x, y, z, yaw], ...], or [[x, y, z, yaw], ...] with speed";
    t.push_back(k);
  }
  t.push_back(num("scenarios[].reference.speed", "", 0, 1e3, true, "m/s",
                  "waypoints without times: the times are allocated so that the peak speed is this"));
  t.push_back(num("scenarios[].reference.smoothing", "0", 0, 1e12, false, "s^3",
                  "samples: lambda of the cubic smoothing spline (0: interpolate)"));
}

std::vector<KeyInfo> make_table() {
  const ControllerGains<double> g0 = default_gains<double>();
  std::vector<KeyInfo> t;
  // vehicle: Table 1 case 1, and ERRATA's defaults for the values the paper leaves out.
  t.push_back(block("vehicle", "The nominal vehicle the controller is designed for: every key marked required, or a "
                               "preset and overrides (docs/vehicles.md)"));
  t.push_back(str("vehicle.preset", "", vehicle_preset_names(),
                  "Start from a named vehicle (docs/vehicles.md, values with their sources); keys given beside it "
                  "override the preset's"));
  t.push_back(num("vehicle.mass", "", 0, 1e4, true, "kg", "m"));
  t.push_back(num("vehicle.arm_length", "", 0, 100, true, "m", "l, rotor to centre of mass"));
  t.push_back(num("vehicle.thrust_coefficient", "", 0, 1, true, "N s^2/rad^2", "kappa, lift per squared rotor speed"));
  t.push_back(num("vehicle.drag_torque_coefficient", "", 0, 1, true, "N m s^2/rad^2", "tau, yaw torque per squared rotor speed"));
  t.push_back(list("vehicle.inertia", "", 3, 0, 1e4, true, "kg m^2", "Jx, Jy, Jz"));
  t.push_back(num("vehicle.rotor_inertia", "", 0, 1e2, false, "kg m^2", "J_r of one rotor"));
  t.push_back(list("vehicle.rotational_drag", "", 3, 0, 1e3, false, "N m s/rad", "d_phi, d_theta, d_psi"));
  t.push_back(list("vehicle.translational_drag", "", 3, 0, 1e3, false, "N s/m", "d_x, d_y, d_z"));
  t.push_back(num("vehicle.gravity", "9.81", 0, 100, true, "m/s^2", "g"));
  t.push_back(num("vehicle.max_rotor_speed", "", 0, 1e6, false, "rad/s",
                  "Omega_max, the rotors' speed limit (0: none, as the paper's model)"));
  t.push_back(num("vehicle.min_rotor_speed", "0", 0, 1e6, false, "rad/s", "Omega_min, the slowest a running rotor turns"));
  t.push_back(str("vehicle.frame", "", "plus|x",
                  "Rotor layout from arm_length: plus (the paper's (10): rotor 1 at +x, 2 at -y, 3 at -x, 4 at +y) or "
                  "x (turned 45 deg clockwise seen from above: 1 front-right, 2 rear-right, 3 rear-left, 4 front-left); "
                  "rotors 1 and 3 spin counter-clockwise seen from above"));
  t.push_back(num("vehicle.motor_time_constant", "0", 0, 10, false, "s",
                  "First-order lag of each rotor's speed behind its command (0: none); the plant flies it when "
                  "plant.motor_lag is on"));
  t.push_back(num("vehicle.thrust_curve", "0", 0, 1, false, "-",
                  "Thrust curve factor a: thrust = max_thrust ((1 - a) c + a c^2) for the normalised motor command c "
                  "in [0, 1], max_thrust = kappa Omega_max^2 (PX4's THR_MDL_FAC; 0: thrust linear in c)"));
  for (KeyInfo& k : t) {
    const std::string prefix = "vehicle.";
    if (k.path.rfind(prefix, 0) != 0) continue;
    for (const std::string& r : required_vehicle_keys())
      if (k.path == prefix + r) k.required = true;
  }
  t.push_back(block("vehicle.rotors", "Four rotors given one by one (instead of frame), rotor 1 first", T::kList));
  t.push_back(list("vehicle.rotors[].position", "", 2, -100, 100, false, "m", "[x, y] in the body frame (x forward, y left)"));
  t.push_back(str("vehicle.rotors[].spin", "", "ccw|cw", "Spin seen from above: ccw (angular velocity along +z) or cw"));
  t.push_back(num("vehicle.rotors[].thrust_coefficient", "", 0, 1, true, "N s^2/rad^2", "This rotor's kappa (default vehicle.thrust_coefficient)"));
  t.push_back(num("vehicle.rotors[].drag_torque_coefficient", "", 0, 1, true, "N m s^2/rad^2", "This rotor's tau (default vehicle.drag_torque_coefficient)"));

  t.push_back(block("plant", "The simulated plant"));
  t.push_back(str("plant.model", "design", "design|rigid_body", "design: eq. (9) corrected; rigid_body: keeps (2b) and (4) exactly"));
  t.push_back(str("plant.actuators", "clipped", "ideal|clipped",
                  "clipped: the rotors get the allocation's speeds, within [Omega_min, Omega_max], as a real vehicle; "
                  "ideal: the plant gets the rotor speeds the law asks for, even a negative Omega^2 (the paper's model, "
                  "to reproduce its figures)"));

  t.push_back(str("plant.motor_lag", "auto", "auto|on|off",
                  "Fly the rotors' first-order lag (vehicle.motor_time_constant) in design, tuning and verification: "
                  "auto is on when the vehicle has a time constant and the actuators are clipped; a campaign's "
                  "verification.parameters.motor_time_constant replaces it in each draw"));

  t.push_back(block("simulation", "Integration and metric settings"));
  t.push_back(num("simulation.duration", "20.0", 0, 1e5, true, "s", "Length of a run when the scenario does not set one"));
  t.push_back(num("simulation.step", "0.001", 0, 1, true, "s", "RK4 step"));
  t.push_back(list("simulation.initial_state", "[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]", 12, -1e6, 1e6, false, "SI",
                   "Initial state of scenarios that do not set one, order of eq. (8)"));
  t.push_back(list("simulation.window", "[5.0, 20.0]", 2, 0, 1e5, false, "s", "Time window of the error metrics"));
  t.push_back(num("simulation.transient", "2.0", 0, 1e5, false, "s",
                  "Start-up transient: rotor requests beyond the limits after it count against a design"));
  t.push_back(num("simulation.divergence_bound", "50.0", 0, 1e6, true, "m", "Position error beyond which a run has diverged"));
  t.push_back(num("simulation.trace_period", "0.01", 0, 10, false, "s", "Sample period of trace.csv (0: every control step)"));
  t.push_back(integer("simulation.seed", "1", 0, 4294967295.0, "Seed of the noise of every scenario that does not set one"));

  // controller: the gains of Section III with their metadata (also the tuner's bounds).
  t.push_back(block("controller", "Gains and settings of the backstepping sliding mode controller (Section III)"));
  t.push_back(gain(list("controller.c", yaml_list(g0.c, 3), 3, 0, 1e4, true, "1/s",
                        "c1..c3, slopes of the attitude sliding surfaces s_i = de_i + c_i e_i (12), (17)"), 0.5, 40));
  t.push_back(gain(list("controller.k", yaml_list(g0.k, 3), 3, 0, 1e4, false, "rad/s^2",
                        "k1..k3, switching gains of (14), (17), (43)"), 0.01, 20));
  t.push_back(gain(list("controller.rho", yaml_list(g0.rho, 6), 6, 0, 1e4, true, "1/s",
                        "rho1..rho6, backstepping gains of the position loop (20)-(40)"), 0.1, 60));
  t.push_back(gain(list("controller.k_bs", yaml_list(g0.k_bs, 3), 3, 0, 1e4, true, "1/s",
                        "Attitude gains of the standard backstepping controller (no switching term)"), 0.5, 40));
  t.push_back(gain(list("controller.eta", yaml_list(g0.eta, 3), 3, 0, 1e4, false, "1/s",
                        "eta1..eta3, proportional reaching terms U_i += eta_i s_i of the SMC (0: the paper's law)"), 0.1, 60));
  t.push_back(gain(list("controller.integral", yaml_list(g0.integral, 3), 3, 0, 1e4, false, "1/s^2",
                        "lambda_x, lambda_y, lambda_z, integral action on the position errors (0: off, the paper)"), 0.01, 20));
  t.push_back(num("controller.integral_limit", "1.0", 0, 1e3, true, "m/s", "Anti-windup bound on lambda zeta of the integral action"));
  t.push_back(boolean("controller.thrust_scaling", "true",
                      "Scale the lateral requests by the thrust effectiveness the z integral estimates (a mass or rotor "
                      "error; no effect without z integral action)"));
  t.push_back(str("controller.desired_angle", "raw", "raw|filtered",
                  "Attitude error on the raw desired roll/pitch (only their derivatives filtered, as the paper's text) "
                  "or on the command filter's output"));
  t.push_back(str("controller.tilt_yaw", "measured", "measured|reference",
                  "Yaw used to turn the position loop's request into roll and pitch (41): the measured yaw (the exact "
                  "inverse) or psi_r (the paper's Remark 3.1)"));
  t.push_back(block("controller.yaw_governor", "Yaw target shaped to what the yaw torque can give (runtime/yaw_governor.hpp)"));
  t.push_back(boolean("controller.yaw_governor.enabled", "true", "Shape the yaw target (false: the target is psi_r, as the paper)"));
  t.push_back(num("controller.yaw_governor.acceleration", "0", 0, 1e4, false, "rad/s^2",
                  "Largest angular acceleration of the yaw target (0: a third of the yaw torque authority at hover)"));
  t.push_back(num("controller.yaw_governor.frequency", "1.0", 0, 1e4, true, "rad/s", "wn with which the target follows psi_r"));
  t.push_back(num("controller.reference_ramp", "0", 0, 1e3, false, "s",
                  "Blend from the start state to the reference over this time (0: track the reference from t = 0)"));
  t.push_back(str("controller.switching", "saturation", "sign|saturation|tanh",
                  "Switching function of the SMC: sign (as printed), sat(s/Phi) or tanh(s/Phi)"));
  t.push_back(gain(num("controller.boundary_layer", yaml_number(g0.boundary_layer), 0, 1e3, true, "rad/s", "Phi, boundary-layer width of sat and tanh"), 0.002, 2));
  t.push_back(block("controller.command_filter", "Second-order filter giving the desired angles' derivatives"));
  t.push_back(gain(num("controller.command_filter.frequency", yaml_number(g0.filter_frequency), 0, 1e5, true, "rad/s", "Natural frequency omega_n"), 5, 200));
  t.push_back(gain(num("controller.command_filter.feedforward_frequency", yaml_number(g0.feedforward_frequency), 0, 1e5,
                       false, "rad/s",
                       "omega_n of a second filter on the desired angle the reference alone asks for; the first then "
                       "filters only the rest (0: one filter, the paper; runtime/controller.hpp)"),
                   10, 500));
  t.push_back(num("controller.command_filter.damping", yaml_number(g0.filter_damping), 0, 100, true, "", "Damping ratio zeta"));
  t.push_back(block("controller.control_filter", "First-order filter on U1..U3 (the paper's 8/(s+8), Fig. 5(b))"));
  t.push_back(boolean("controller.control_filter.enabled", "false", "Filter U1..U3 in every scenario (scenarios may also turn it on)"));
  t.push_back(num("controller.control_filter.bandwidth", yaml_number(g0.control_filter_bandwidth), 0, 1e5, true, "rad/s", "Pole of the filter"));
  t.push_back(num("controller.sample_period", "0.001", 0, 1, true, "s", "Controller sample period (a multiple of simulation.step)"));
  t.push_back(num("controller.max_tilt", "1.2", 0, 1.57, true, "rad", "Limit on the desired roll and pitch"));
  t.push_back(num("controller.min_vertical_acceleration", "0.981", 0, 1e3, true, "m/s^2", "Lower bound on v6 in the attitude extraction (ERRATA 11)"));

  // scenarios: user-defined runs, added to (or replacing) the built-in ones.
  t.push_back(block("scenarios", "Additional scenarios, each a map of the keys below", T::kList));
  t.push_back(str("scenarios[].name", "", "", "Name used with --scenario (required); [A-Za-z0-9_.+-], it becomes part of file names"));
  t.push_back(str("scenarios[].base", "", "", "Built-in scenario to start from (its values are the defaults)"));
  t.push_back(str("scenarios[].description", "", "", "One line shown in reports (no control characters)"));
  t.push_back(num("scenarios[].duration", "20.0", 0, 1e5, true, "s", "Length of the run"));
  t.push_back(list("scenarios[].initial_state", "[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]", 12, -1e6, 1e6, false, "SI", "Initial state, order of eq. (8)"));
  add_reference_keys(t);
  t.push_back(list("scenarios[].inertia_scale", "[1, 1, 1]", 3, 0, 100, true, "", "Plant inertia / nominal inertia, per axis"));
  t.push_back(num("scenarios[].mass_scale", "1", 0, 100, true, "", "Plant mass / nominal mass"));
  t.push_back(num("scenarios[].drag_scale", "1", 0, 100, false, "", "Plant drag / nominal drag"));
  t.push_back(block("scenarios[].noise", "Band-limited white noise on acceleration channels"));
  t.push_back(boolean("scenarios[].noise.enabled", "false", "Add the noise"));
  t.push_back(num("scenarios[].noise.power", "0.005", 0, 1e6, false, "", "Noise power (variance = power / sample_time)"));
  t.push_back(num("scenarios[].noise.sample_time", "0.01", 0, 100, true, "s", "Hold time of each sample"));
  t.push_back(num("scenarios[].noise.clip", "0.3", 0, 1e6, false, "rad/s^2 or m/s^2", "Clip amplitude"));
  {
    KeyInfo k = base("scenarios[].noise.channels", T::kStringList, "[phi, theta, psi, x, y, z]");
    k.choices = "phi|theta|psi|x|y|z";
    k.meaning = "Acceleration channels of (9) the noise enters";
    t.push_back(k);
  }
  t.push_back(integer("scenarios[].noise.seed", "1", 0, 4294967295.0, "Seed of the noise"));
  t.push_back(block("scenarios[].fault", "Actuator fault added to the thrust channel U4"));
  t.push_back(str("scenarios[].fault.type", "none", "none|steps|sine", "steps: levels from times on; sine: amplitude sin(frequency t)"));
  t.push_back(list("scenarios[].fault.times", "[0]", 0, 0, 1e5, false, "s", "Start times of the levels (ascending)"));
  t.push_back(list("scenarios[].fault.levels", "[0]", 0, -1e3, 1e3, false, "m/s^2", "Fault levels"));
  t.push_back(num("scenarios[].fault.amplitude", "0", -1e3, 1e3, false, "m/s^2", "Sine amplitude"));
  t.push_back(num("scenarios[].fault.frequency", "1", 0, 1e4, false, "rad/s", "Sine frequency"));
  t.push_back(boolean("scenarios[].control_filter", "false", "Filter U1..U3 with the control filter"));
  t.push_back(boolean("scenarios[].fault_compensation", "false", "Subtract the observer's fault estimate in U4"));
  t.push_back(boolean("scenarios[].observer_noise", "false",
                      "The observer reads its measurements with observer.measurement_noise"));

  // tuning (the tuner reads these).
  t.push_back(block("tuning", "Gain auto-tuning by simulated tracking cost"));
  t.push_back(str("tuning.global_algorithm", "crs2", "crs2|isres|mlsl|direct|none", "NLopt global stage"));
  t.push_back(str("tuning.local_algorithm", "bobyqa", "bobyqa|sbplx|none", "NLopt local polish"));
  t.push_back(integer("tuning.budget", "1200", 1, 1e7, "Evaluations of the cost (each simulates every scenario)"));
  t.push_back(num("tuning.global_fraction", "0.6", 0, 1, false, "", "Share of the budget given to the global stage"));
  t.push_back(integer("tuning.seed", "1", 0, 4294967295.0, "Seed of the global stage and of the Monte Carlo draws"));
  t.push_back(integer("tuning.threads", "0", 0, 1024, "Threads (0: one per core)"));
  {
    KeyInfo k = base("tuning.scenarios", T::kStringList, "[paper-I, paper-II, paper-III]");
    k.meaning = "Scenarios of the cost";
    t.push_back(k);
  }
  t.push_back(integer("tuning.monte_carlo", "2", 0, 10000, "Seeded draws of plant perturbations added to the scenarios"));
  {
    KeyInfo k = base("tuning.parameters", T::kStringList, "[c, k, rho, boundary_layer]");
    k.choices = "c|k|rho|k_bs|eta|integral|boundary_layer|command_filter.frequency|command_filter.feedforward_frequency";
    k.meaning = "Gains searched";
    t.push_back(k);
  }
  t.push_back(str("tuning.start", "rule", "rule|spec",
                  "Start gains: rule (pole placement from the vehicle's torque authority and the sample period, "
                  "docs/tuning.md) or spec (the controller block's gains)"));
  t.push_back(str("tuning.tie_xy", "auto", "auto|true|false",
                  "Give the y channel the x channel's gains (pitch = roll, rho3/rho4 = rho1/rho2); auto: when the "
                  "vehicle is the same in x and y"));
  t.push_back(str("tuning.aggregate", "mean", "mean|worst|mean+worst", "How scenario costs combine"));
  t.push_back(str("tuning.cost", "ise", "ise|itae",
                  "Tracking term: int(|e_p|^2 + (l e_psi)^2) dt or ITAE int(t (|e_p| + l |e_psi|)) dt over the window, "
                  "e_psi against the yaw target the law tracks (the yaw governor's)"));
  t.push_back(num("tuning.yaw_length", "0", 0, 1e3, false, "m",
                  "l, the length that turns yaw error into the tracking term's metres (the arc at radius l); "
                  "0: the vehicle's arm length"));
  t.push_back(num("tuning.chattering_weight", "1e-3", 0, 1e6, false, "",
                  "lambda, weight of the total variation of U1..U3 per step relative to the torque authority"));
  t.push_back(num("tuning.saturation_weight", "1.0", 0, 1e6, false, "",
                  "Weight of the share of steps after simulation.transient whose rotor request left the limits"));
  t.push_back(num("tuning.tilt_limit", "0.8", 0, 1.57, true, "rad", "Attitude beyond which a penalty applies"));
  t.push_back(num("tuning.divergence_penalty", "1e4", 0, 1e12, false, "", "Cost of a diverged run"));
  t.push_back(block("tuning.bounds", "Override the table's tuning bounds, [min, max] per gain"));
  // One bounds key per tunable gain of the controller block above (the loader reads the same
  // set), so that a gain made tunable can be bounded without a second list to keep in step.
  std::vector<std::string> tunable;
  for (const KeyInfo& k : t)
    if (k.tunable && k.path.rfind("controller.", 0) == 0) tunable.push_back(k.path.substr(std::string("controller.").size()));
  for (const std::string& g : tunable)
    t.push_back(list("tuning.bounds." + g, "", 2, 0, 1e6, true, "as the gain", "Bounds of " + g));
  t.push_back(boolean("tuning.compare_laws", "true",
                      "design: also tune the other attitude law (k, eta, boundary_layer <-> k_bs) from the same start, "
                      "budget and cost, and ship the lower (design/tuning/law_choice.hpp)"));
  t.push_back(boolean("tuning.ipopt", "true", "Refine NLopt's answer with Ipopt under the peak constraints"));
  t.push_back(integer("tuning.ipopt_iterations", "8", 0, 10000, "Ipopt iteration limit"));
  t.push_back(num("tuning.peak_tilt_limit", "0.8", 0, 1.57, true, "rad", "Ipopt constraint on the peak tilt"));
  t.push_back(num("tuning.peak_rotor_speed_limit", "0", 0, 1e6, false, "rad/s", "Ipopt constraint on the peak rotor speed (0: none)"));

  t.push_back(block("codegen", "The generated header"));
  t.push_back(str("codegen.namespace", "rotorforge_generated", "", "C++ namespace (an identifier, not a keyword)"));
  t.push_back(str("codegen.scalar", "double", "double|float", "Scalar type of the header"));
  t.push_back(str("codegen.header", "", "", "File name of the header (default <namespace>.hpp)"));

  add_verification_keys(t);

  t.push_back(block("observer", "Fault-estimation observer (Section IV); its keys are listed in the observer table", T::kOpaque));
  return t;
}

const char* type_name(const KeyInfo& k) {
  switch (k.type) {
    case T::kNumber: return "number";
    case T::kInteger: return "integer";
    case T::kBool: return "bool";
    case T::kString: return k.choices.empty() ? "string" : "choice";
    case T::kNumberList: return "list of numbers";
    case T::kStringList: return "list of names";
    case T::kNumberRows: return "list of rows of numbers";
    case T::kBlock: return "block";
    case T::kList: return "list of blocks";
    case T::kOpaque: return "block";
  }
  return "?";
}

std::string bounds_text(const KeyInfo& k) {
  if (k.type != T::kNumber && k.type != T::kInteger && k.type != T::kNumberList && k.type != T::kNumberRows) {
    std::string c = k.choices;  // a bare | would split the Markdown table cell
    for (std::size_t p = c.find('|'); p != std::string::npos; p = c.find('|', p)) c.replace(p, 1, ", ");
    return c;
  }
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s%g, %g]", k.min_exclusive ? "(" : "[", k.min, k.max);
  return buf;
}

}  // namespace

std::string bounds_violation(const KeyInfo& k, double x, const std::string& shown) {
  const bool below = k.min_exclusive ? !(x > k.min) : !(x >= k.min);
  if (!below && !(x > k.max)) return "";
  std::ostringstream os;
  os << "value " << shown << " is outside " << (k.min_exclusive ? "(" : "[") << k.min << ", " << k.max << "]";
  if (!k.unit.empty()) os << " " << k.unit;
  if (k.min == 0 && k.min_exclusive) os << " (must be positive)";
  return os.str();
}

const std::vector<KeyInfo>& key_table() {
  static const std::vector<KeyInfo> table = make_table();
  return table;
}

const KeyInfo* find_key(const std::string& path) {
  for (const KeyInfo& k : key_table())
    if (k.path == path) return &k;
  return nullptr;
}

std::vector<std::string> child_keys(const std::string& block_path) {
  std::vector<std::string> out;
  const std::string prefix = block_path.empty() ? "" : block_path + ".";
  for (const KeyInfo& k : key_table()) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = k.path.substr(prefix.size());
    if (rest.empty() || rest.find('.') != std::string::npos || rest.find('[') != std::string::npos) continue;
    out.push_back(rest);
  }
  return out;
}

std::string suggest(const std::string& word, const std::vector<std::string>& candidates) {
  return closest_match(word, candidates);
}

std::string reference_markdown() {
  std::string out =
      "# Spec reference\n\n"
      "Every key `rotorforge` accepts in a spec (YAML). A missing key takes its default, except the\n"
      "vehicle's physical keys marked required: a spec gives each of them or names a preset\n"
      "(`vehicle: {preset: NAME}`, docs/vehicles.md) and overrides from it. An unknown\n"
      "key, a wrong type or a value outside its bounds is an error naming the key and its line\n"
      "(exit 2). This page is written by `rotorforge spec --reference` from the table the loader\n"
      "uses; a test checks that the two agree. The observer block's keys are in `docs/observer.md`.\n\n"
      "| key | type | default | bounds / choices | unit | meaning | tuning range |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const KeyInfo& k : key_table()) {
    char tune[64] = "";
    if (k.tunable) std::snprintf(tune, sizeof tune, "[%g, %g]", k.tune_min, k.tune_max);
    out += "| `" + k.path + "` | " + type_name(k) + " | " + (k.required ? std::string("required (or `vehicle.preset`)")
                                                              : k.default_yaml.empty() ? "" : "`" + k.default_yaml + "`") +
           " | " + bounds_text(k) + " | " + k.unit + " | " + k.meaning + " | " + tune + " |\n";
  }
  // The limits beyond the keys' own bounds (design/common/limits.hpp, text_checks.hpp); each
  // error names its constant (docs/bad-input.md, class 3).
  char buf[1600];
  std::snprintf(buf, sizeof buf,
                "\n## Limits\n\n"
                "Checked before the work they bound; the error names the constant (exit 2).\n\n"
                "| constant | limit | what it bounds |\n| --- | --- | --- |\n"
                "| `kMaxSpecBytes` | %zu bytes (%zu MiB) | a spec file; at most this + 1 bytes are read (a device or FIFO never reads forever) |\n"
                "| `kMaxDesignJsonBytes` | %zu bytes (%zu MiB) | design.json, gains.json (`--gains`), observer.json (`lmi --check`) |\n"
                "| `kMaxCsvBytes` | %zu bytes (%zu MiB) | `--inputs`, waypoint and sample CSVs |\n"
                "| `kMaxStepsPerRun` | %g | integration steps of one run: duration / `simulation.step`, every scenario |\n"
                "| `kMaxStepsPerSpec` | %g | integration steps of all scenarios of a spec together |\n"
                "| `kMaxTraceRows` | %g | rows of one trace: duration / max(`simulation.trace_period`, `controller.sample_period`) |\n"
                "| `kMaxTuningSteps` | %g | `tuning.budget` (or `--budget`) x (1 + `tuning.monte_carlo`) x the steps of the tuning scenarios |\n"
                "| `kMaxObserverStates` | %d | states of the observer's A (the LMI (51) grows like n^2 unknowns) |\n"
                "| `kMaxNameLength` | %zu | a scenario name: [A-Za-z0-9_.+-], starting with a letter or digit, no `..` (it becomes a file name) |\n"
                "| `kMaxDescriptionLength` | %zu | a scenario description: one line, no control character |\n"
                "| `tuning.budget` | %g | also the upper bound of `--budget` |\n",
                limits::kMaxSpecBytes, limits::kMaxSpecBytes >> 20, limits::kMaxDesignJsonBytes,
                limits::kMaxDesignJsonBytes >> 20, limits::kMaxCsvBytes, limits::kMaxCsvBytes >> 20, limits::kMaxStepsPerRun,
                limits::kMaxStepsPerSpec, limits::kMaxTraceRows, limits::kMaxTuningSteps, limits::kMaxObserverStates,
                kMaxNameLength, kMaxDescriptionLength, find_key("tuning.budget")->max);
  out += buf;
  return out;
}

}  // namespace rotorforge::spec
