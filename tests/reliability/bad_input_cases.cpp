#include "tests/reliability/bad_input_cases.hpp"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_runner.hpp"

namespace rotorforge::testing {

namespace {

namespace fs = std::filesystem;

// A valid design.json, generated from a spec without an observer block by the tool itself.
std::string generated_design_json() {
  TempDir tmp;
  tmp.write("plain.yaml", "vehicle: {preset: paper}\ncodegen:\n  namespace: bad_input_check\n");
  const CliResult r = run_cli("-q generate " + tmp.str() + "/plain.yaml -o " + tmp.str() + "/gen");
  if (r.code != 0) throw std::runtime_error("rotorforge generate failed: " + r.err);
  return read_file(tmp.path() / "gen/design.json");
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

void truncated_design(const fs::path& dir) {
  const std::string full = generated_design_json();
  write(dir / "design.json", full.substr(0, full.size() / 2));
}

void edited_design_mass(const fs::path& dir) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(generated_design_json());
  j["vehicle"]["mass"] = -2.0;
  write(dir / "design.json", j.dump(2));
}

void edited_design_unknown_field(const fs::path& dir) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(generated_design_json());
  j["controller"]["gains"]["c"]["valeu"] = 1.0;
  write(dir / "design.json", j.dump(2));
}

void edited_design_gain_size(const fs::path& dir) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(generated_design_json());
  j["controller"]["gains"]["rho"]["value"] = {1.0, 2.0};
  write(dir / "design.json", j.dump(2));
}

void spec_folder(const fs::path& dir) { fs::create_directories(dir / "specdir"); }

// Files one byte beyond the size limits (sparse: no disk is used).
void sparse_file(const fs::path& p, std::uintmax_t bytes) {
  std::ofstream(p) << "";
  fs::resize_file(p, bytes);
}
void big_spec(const fs::path& dir) { sparse_file(dir / "big.yaml", (1u << 20) + 1); }
void big_csv(const fs::path& dir) { sparse_file(dir / "big.csv", (64u << 20) + 1); }

// A custom observer of n states (A = -I, C = I), beyond kMaxObserverStates for n > 16.
std::string large_observer(int n) {
  auto m = [&](int rows, int cols) {
    std::string s = "[";
    for (int i = 0; i < rows; ++i) {
      s += i ? ", [" : "[";
      for (int j = 0; j < cols; ++j) s += std::string(j ? ", " : "") + (i == j ? "-1" : "0");
      s += "]";
    }
    return s + "]";
  };
  return "observer:\n  model: custom\n  A: " + m(n, n) + "\n  B: " + m(n, 1) + "\n  C: " + m(n, n) + "\n  E: " + m(n, 1) + "\n";
}

// A spec whose only tuning scenario diverges for every gain in the bounds, quickly.
const char* kUnstableTuning = R"(simulation:
  duration: 2.0
  window: [0.5, 2.0]
scenarios:
  - name: short-I
    base: paper-I
    duration: 2.0
tuning:
  scenarios: [short-I]
  monte_carlo: 0
  budget: 4
  threads: 1
  ipopt: false
  bounds:
    c: [3000, 5000]
    k: [500, 1000]
    rho: [2000, 3000]
    boundary_layer: [0.002, 0.003]
)";

// A tuning block cheap enough that a case which wrongly starts tuning ends quickly.
const char* kCheapTuning = R"(scenarios:
  - name: short-I
    base: paper-I
    duration: 1.0
simulation:
  window: [0.2, 1.0]
tuning:
  scenarios: [short-I]
  monte_carlo: 0
  budget: 2
  threads: 1
  ipopt: false
)";

std::vector<BadInputCase> make_cases() {
  const std::string sim = "simulate {dir}/bad.yaml -o {out}";
  const std::string tune = "-q tune {dir}/bad.yaml -o {out}";
  const std::string verify = "-q verify {dir}/bad.yaml -o {out}";
  const std::string openloop = "simulate --controller openloop --inputs {dir}/U.csv -o {out}";
  // Every spec names its vehicle (docs/vehicles.md): a case about something else gets the
  // paper's vehicle after its own lines (with_paper_vehicle), so that their numbers stay.
  auto with_vehicle = [](const std::string& text) { return with_paper_vehicle(text); };
  auto spec = [&](const std::string& text) {
    return std::vector<std::pair<std::string, std::string>>{{"bad.yaml", with_vehicle(text)}};
  };
  auto csv = [](const std::string& text) { return std::vector<std::pair<std::string, std::string>>{{"U.csv", text}}; };
  auto gains = [](const std::string& text) {
    return std::vector<std::pair<std::string, std::string>>{{"gains.json", text}};
  };
  std::vector<BadInputCase> c = {
      // --- the spec: syntax, types, keys ----------------------------------------------------
      {"MalformedYamlFlow", sim, spec("vehicle:\n  mass: [1\n"), 2, {"bad.yaml:3: (syntax)", "malformed YAML"}},
      // yaml-cpp 0.7's LoadAll loops (and allocates) forever on a stray `,` at the top level.
      {"StrayFlowIndicator", sim, spec(",a]\n"), 2, {"bad.yaml:1: (syntax)", "outside any [ ] or { } list"}},
      {"MalformedYamlIndentation", sim, spec("vehicle:\n  mass: 2\n mass: 3\n"), 2, {"bad.yaml:3: (syntax)"}},
      {"WrongTypeNumber", sim, spec("vehicle:\n  mass: heavy\n"), 2, {"bad.yaml:2: vehicle.mass", "expected a number"}},
      {"WrongTypeBlock", sim, spec("vehicle: 3\n"), 2, {"bad.yaml:1: vehicle", "expected a block of keys"}},
      {"WrongTypeList", sim, spec("vehicle:\n  inertia: 1.25\n"), 2, {"bad.yaml:2: vehicle.inertia", "expected a list"}},
      {"WrongTypeBool", sim, spec("controller:\n  control_filter:\n    enabled: maybe\n"), 2,
       {"bad.yaml:3: controller.control_filter.enabled", "expected true or false"}},
      {"UnknownKeyTypo", sim, spec("vehicle:\n  inertia: [1, 1, 1]\n  mas: 2\n"), 2,
       {"bad.yaml:3: vehicle.mas", "unknown key", "did you mean `mass`"}},
      {"UnknownTopLevelKey", sim, spec("colour: red\n"), 2, {"bad.yaml:1: colour", "unknown key"}},
      {"DottedKeyAtTopLevel", sim, spec("vehicle.mass: 3\n"), 2, {"bad.yaml:1: vehicle.mass", "unknown key"}},
      {"DottedKeyInScenario", sim, spec("scenarios:\n  - name: s\n    noise.power: 7\n"), 2,
       {"bad.yaml:3: scenarios[].noise.power", "unknown key"}},
      // --- non-finite, negative, zero physical values ------------------------------------------
      {"NaNMass", sim, spec("vehicle:\n  mass: .nan\n"), 2, {"bad.yaml:2: vehicle.mass", "finite"}},
      {"InfiniteInertia", sim, spec("vehicle:\n  inertia: [1.25, .inf, 2.5]\n"), 2,
       {"bad.yaml:2: vehicle.inertia", "finite"}},
      {"NegativeMass", sim, spec("vehicle:\n  mass: -2\n"), 2, {"bad.yaml:2: vehicle.mass", "must be positive"}},
      {"ZeroMass", sim, spec("vehicle:\n  mass: 0\n"), 2, {"bad.yaml:2: vehicle.mass", "must be positive"}},
      {"VehicleMissing", sim, {{"bad.yaml", "simulation:\n  duration: 3\n"}}, 2,
       {"bad.yaml:1: vehicle", "missing", "preset"}},
      {"VehiclePartial", sim, spec("vehicle:\n  mass: 1.5\n  inertia: [0.02, 0.02, 0.04]\n"), 2,
       {"bad.yaml:2: vehicle.arm_length", "missing", "thrust_coefficient", "max_rotor_speed"}},
      {"VehicleUnknownPreset", sim, spec("vehicle: {preset: crazyflie-21}\n"), 2,
       {"bad.yaml:1: vehicle.preset", "did you mean `crazyflie-2.1`"}},
      {"MassInGrams", sim, spec("vehicle:\n  preset: crazyflie-2.1\n  mass: 27\n"), 2,
       {"bad.yaml:3: vehicle.mass", "thrust-to-weight", "grams"}},
      {"ThrustToWeightBelowOne", sim, spec("vehicle:\n  preset: paper\n  mass: 4.8\n"), 2,
       {"bad.yaml:3: vehicle.mass", "cannot take off"}},
      {"RotorSpeedInRpm", sim, spec("vehicle:\n  preset: crazyflie-2.1\n  max_rotor_speed: 22000\n"), 2,
       {"bad.yaml:3: vehicle.max_rotor_speed", "rpm", "2303.8 rad/s"}},
      {"ArmLengthInMillimetres", sim, spec("vehicle:\n  preset: crazyflie-2.1\n  arm_length: 46\n"), 2,
       {"bad.yaml:3: vehicle.arm_length", "in mm"}},
      {"MotorLagWithoutTimeConstant", sim, spec("vehicle: {preset: paper}\nplant: {motor_lag: on}\n"), 2,
       {"bad.yaml:2: plant.motor_lag", "vehicle.motor_time_constant"}},
      {"CampaignMotorLagWithIdealActuators", verify,
       spec("plant: {actuators: ideal}\nverification:\n  parameters:\n"
            "    motor_time_constant: {distribution: uniform, min: 0, max: 0.02}\n"),
       2, {"bad.yaml:4: verification.parameters.motor_time_constant", "needs plant.actuators: clipped"}},
      {"ZeroInertia", sim, spec("vehicle:\n  inertia: [1.25, 0, 2.5]\n"), 2,
       {"bad.yaml:2: vehicle.inertia", "must be positive"}},
      {"NegativeInertia", sim, spec("vehicle:\n  inertia: [1.25, 1.25, -2.5]\n"), 2,
       {"bad.yaml:2: vehicle.inertia", "must be positive"}},
      {"ZeroStep", sim, spec("simulation:\n  step: 0\n"), 2, {"bad.yaml:2: simulation.step", "must be positive"}},
      {"NaNStep", sim, spec("simulation:\n  step: .nan\n"), 2, {"bad.yaml:2: simulation.step", "finite"}},
      // 20 s / 1e-300 s does not fit the step counter: a bad spec, not an internal error
      {"StepTooSmallForTheDuration", sim, spec("simulation:\n  step: 1e-300\n"), 2, {"bad.yaml:2: simulation.step"}},
      {"NegativeDuration", sim, spec("simulation:\n  duration: -1\n"), 2,
       {"bad.yaml:2: simulation.duration", "must be positive"}},
      {"ZeroScenarioDuration", sim, spec("scenarios:\n  - name: s\n    duration: 0\n"), 2,
       {"bad.yaml:3: scenarios[].duration", "must be positive"}},
      {"ZeroSamplePeriod", sim, spec("controller:\n  sample_period: 0\n"), 2,
       {"bad.yaml:2: controller.sample_period", "must be positive"}},
      // --- sizes and consistency ---------------------------------------------------------------
      {"InertiaWrongSize", sim, spec("vehicle:\n  inertia: [1.25, 1.25]\n"), 2,
       {"bad.yaml:2: vehicle.inertia", "expected 3 numbers, got 2"}},
      {"InitialStateWrongSize", sim, spec("simulation:\n  initial_state: [0, 0, 0]\n"), 2,
       {"bad.yaml:2: simulation.initial_state", "expected 12 numbers, got 3"}},
      {"FaultTimesLevelsMismatch", sim,
       spec("scenarios:\n  - name: f\n    fault:\n      type: steps\n      times: [0, 1]\n      levels: [1]\n"), 2,
       {"bad.yaml:4: scenarios[].fault.levels", "same, non-zero length"}},
      {"SamplePeriodNotAMultiple", sim, spec("controller:\n  sample_period: 0.0015\n"), 2,
       {"bad.yaml:2: controller.sample_period", "whole multiple of simulation.step"}},
      {"InvertedWindow", sim, spec("simulation:\n  window: [20, 5]\n"), 2,
       {"bad.yaml:2: simulation.window", "end must be after its start"}},
      {"ScenarioWithoutName", sim, spec("scenarios:\n  - description: nameless\n"), 2,
       {"bad.yaml:2: scenarios[].name", "needs a `name`"}},
      // --- unknown names -----------------------------------------------------------------------
      {"UnknownScenario", "simulate {dir}/bad.yaml --scenario paper-IV -o {out}", spec("{}\n"), 2,
       {"bad.yaml: --scenario", "unknown scenario `paper-IV`"}},
      {"UnknownBaseScenario", sim, spec("scenarios:\n  - name: x\n    base: paper-IX\n"), 2,
       {"bad.yaml:3: scenarios[].base", "paper-IX"}},
      {"UnknownTuningScenario", tune, spec("tuning:\n  scenarios: [paper-IV]\n"), 2,
       {"bad.yaml:2: tuning.scenarios", "paper-IV"}},
      {"UnknownController", "simulate --controller pid -o {out}", {}, 2, {"--controller", "unknown controller `pid`"}},
      {"UnknownSwitching", sim, spec("controller:\n  switching: signum\n"), 2,
       {"bad.yaml:2: controller.switching", "did you mean `sign`"}},
      {"UnknownPlant", "simulate --plant flat -o {out}", {}, 2, {"--plant", "unknown plant `flat`"}},
      {"CompareUnknownScenario", "compare {dir}/bad.yaml --scenario paper-IV -o {out}", spec("{}\n"), 2,
       {"bad.yaml: --scenario", "paper-IV"}},
      // --- tuning settings ---------------------------------------------------------------------
      {"InvertedTuningBounds", tune, spec("tuning:\n  bounds:\n    c: [5, 1]\n"), 2,
       {"bad.yaml:3: tuning.bounds.c", "inverted bounds"}},
      {"InvertedFilterFrequencyBounds", tune,
       spec(std::string(kCheapTuning) + "  bounds:\n    command_filter.frequency: [200, 5]\n"), 2,
       {"bad.yaml:14: tuning.bounds.command_filter.frequency", "inverted bounds"}},
      {"ZeroBudgetInSpec", tune, spec("tuning:\n  budget: 0\n"), 2, {"bad.yaml:2: tuning.budget"}},
      {"ZeroBudgetOption", "-q tune --budget 0 -o {out}", {}, 2, {"--budget"}},
      {"TooManyThreads", "-q tune --threads 5000 -o {out}", {}, 2, {"--threads"}},
      {"TuneDivergesForEveryGain", tune, spec(kUnstableTuning), 1, {"tuning", "diverge"}},
      // --- files and folders -------------------------------------------------------------------
      {"MissingSpecFile", "simulate {dir}/missing.yaml -o {out}", {}, 2, {"missing.yaml: SPEC", "cannot open"}},
      {"SpecIsAFolder", "simulate {dir}/specdir -o {out}", {}, 2, {"specdir: SPEC", "folder"}, "", spec_folder},
      {"OutputUnderARegularFile", "simulate -o {dir}/keep.txt/out", {}, 2,
       {"keep.txt/out: -o", "cannot create the output folder"}},
      {"OutputInProc", "simulate -o /proc/rotorforge-out", {}, 2, {"/proc/rotorforge-out: -o"}},
      {"OutputIsAFile", "simulate -o {dir}/keep.txt", {}, 2, {"keep.txt: -o", "not a folder"}},
      {"CompareOutputUnderARegularFile", "compare --scenario paper-I -o {dir}/keep.txt/out", {}, 2,
       {"keep.txt/out: -o"}},
      {"TuneOutputUnderARegularFile", "-q tune {dir}/bad.yaml -o {dir}/keep.txt/out", spec(kCheapTuning), 2,
       {"keep.txt/out: -o"}},
      // --- the --inputs CSV --------------------------------------------------------------------
      {"InputsCsvBadNumber", openloop, csv("t,U1,U2,U3,U4\n0,0,0,0,9.81\n1,0,x,0,1\n"), 2,
       {"U.csv:3: U2", "expected a number"}},
      {"InputsCsvShortRow", openloop, csv("t,U1,U2,U3,U4\n0,0,0,0\n"), 2, {"U.csv:2: row", "expected 5 values"}},
      {"InputsCsvBadHeader", openloop, csv("time,U1,U2,U3,U4\n0,0,0,0,9.81\n"), 2, {"U.csv:1: header", "unknown column `time`"}},
      {"InputsCsvTimeNotIncreasing", openloop, csv("t,U1,U2,U3,U4\n0,0,0,0,9.81\n0,0,0,0,9.81\n"), 2,
       {"U.csv:3: t", "increase strictly"}},
      {"InputsCsvNaN", openloop, csv("t,U1,U2,U3,U4\n0,0,0,0,nan\n"), 2, {"U.csv:2: U4", "finite"}},
      {"InputsCsvOverflow", openloop, csv("t,U1,U2,U3,U4\n0,0,0,0,1e999\n"), 2, {"U.csv:2: U4", "finite"}},
      {"InputsCsvNegativeStart", openloop, csv("t,U1,U2,U3,U4\n-1,0,0,0,9.81\n"), 2, {"U.csv:2: t", ">= 0"}},
      {"InputsCsvEmpty", openloop, csv(""), 2, {"U.csv: header", "empty"}},
      {"InputsCsvHeaderOnly", openloop, csv("t,U1,U2,U3,U4\n"), 2, {"U.csv: rows", "no input rows"}},
      // --- waypoint and sample references (docs/missions.md) -----------------------------------
      {"WaypointCsvBadNumber", "simulate {dir}/m.yaml --scenario m -o {out}",
       {{"m.yaml", with_vehicle("scenarios:\n  - name: m\n    reference: {type: waypoints, file: wp.csv}\n")},
        {"wp.csv", "t,x,y,z,yaw\n0,0,0,0,0\n2,1,one,1,0\n"}},
       2, {"wp.csv:3: y", "expected a number"}},
      {"WaypointCsvMissing", "simulate {dir}/m.yaml --scenario m -o {out}",
       {{"m.yaml", with_vehicle("scenarios:\n  - name: m\n    reference: {type: waypoints, file: none.csv}\n")}}, 2,
       {"none.csv: reference.file", "cannot open"}},
      {"WaypointPointsRowLength", "simulate {dir}/m.yaml --scenario m -o {out}",
       {{"m.yaml", with_vehicle("scenarios:\n  - name: m\n    reference:\n      type: waypoints\n      points: [[0, 0, 0, 0, 0], [1, 1, 1, 0]]\n")}},
       2, {"m.yaml:5: scenarios[].reference.points", "(5 numbers), got 4"}},
      {"SampleCsvPartialDerivatives", "simulate {dir}/m.yaml --scenario m -o {out}",
       {{"m.yaml", with_vehicle("scenarios:\n  - name: m\n    reference: {type: samples, file: s.csv}\n")},
        {"s.csv", "t,x,y,z,vx\n0,0,0,0,0\n1,1,0,0,1\n"}},
       2, {"s.csv:1: header", "all six or none"}},
      {"OpenLoopWithoutInputs", "simulate --controller openloop -o {out}", {}, 2, {"--inputs"}},
      {"InputsWithClosedLoop", "simulate --inputs {dir}/U.csv -o {out}", csv("t,U1,U2,U3,U4\n0,0,0,0,9.81\n"), 2,
       {"--inputs", "only used with --controller openloop"}},
      // --- gains.json (--gains) ----------------------------------------------------------------
      {"GainsJsonTruncated", "simulate --gains {dir}/gains.json -o {out}", gains("{\"controller\": {\"c\": [1, 2"), 2,
       {"gains.json: (syntax)", "malformed JSON"}},
      {"GainsJsonOutOfBounds", "simulate --gains {dir}/gains.json -o {out}",
       gains("{\"controller\": {\"c\": [1, 2, -3]}}"), 2, {"gains.json: controller.c", "value -3 is outside (0, 10000] 1/s"}},
      {"GainsJsonWrongSize", "simulate --gains {dir}/gains.json -o {out}", gains("{\"controller\": {\"rho\": [1, 2]}}"),
       2, {"gains.json: controller.rho", "6 numbers"}},
      {"GainsJsonNumberOverflow", "simulate --gains {dir}/gains.json -o {out}",
       gains("{\"controller\": {\"c\": [1e400, 2, 2]}}"), 2, {"gains.json: (syntax)", "number overflow"}},
      // --- the observer block and the LMI (pending lmi) ----------------------------------------
      {"ObserverCustomWithoutMatrices", "lmi {dir}/bad.yaml -o {out}", spec("observer:\n  model: custom\n"), 2,
       {"bad.yaml:2: observer.A", "required"}, "lmi"},
      {"ObserverMatrixSizesInconsistent", "lmi {dir}/bad.yaml -o {out}",
       spec("observer:\n  model: custom\n  A: [[0, 1], [0, 0]]\n  B: [[0], [1], [0]]\n  C: [[1, 0]]\n"
            "  E: [[0], [1]]\n"),
       2, {"bad.yaml:4: observer.B", "rows"}, "lmi"},
      {"ObserverUnknownKey", "lmi {dir}/bad.yaml -o {out}", spec("observer:\n  model: takeoff\n  gama: 3\n"), 2,
       {"bad.yaml:3: observer.gama", "did you mean"}, "lmi"},
      {"ObserverNonScalarKey", "lmi {dir}/bad.yaml -o {out}", spec("observer:\n  ? [A]\n  : 1\n"), 2,
       {"bad.yaml:2: observer", "plain word"}, "lmi"},
      {"ObserverNoiseWrongLength", "lmi {dir}/bad.yaml -o {out}", spec("observer:\n  measurement_noise: [0.01]\n"), 2,
       {"bad.yaml:2: observer.measurement_noise", "must be a list of 2 standard deviations"}, "lmi"},
      {"ObserverNoiseNegative", "lmi {dir}/bad.yaml -o {out}",
       spec("observer:\n  measurement_noise:\n    - 0.01\n    - -0.5\n"), 2,
       {"bad.yaml:4: observer.measurement_noise", "entry 2 must be a finite number >= 0"}, "lmi"},
      {"ObserverSelectionUnknown", "lmi {dir}/bad.yaml -o {out}", spec("observer:\n  selection: grid\n"), 2,
       {"bad.yaml:2: observer.selection", "is not simulated or none"}, "lmi"},
      {"LmiInfeasible", "lmi {dir}/bad.yaml -o {out}",
       spec("observer:\n  model: takeoff\n  objective: decay_rate\n  decay_rate: 1000\n"), 1,
       {"lmi", "has no solution", "dual infeasible"}, "lmi"},
      {"LmiUndetectable", "lmi {dir}/bad.yaml -o {out}",
       spec("observer:\n  model: custom\n  A: [[1, 0], [0, 1]]\n  B: [[0], [1]]\n  C: [[1, 1]]\n  E: [[0], [1]]\n"), 1,
       {"lmi", "detectable"}, "lmi"},
      {"LmiCheckNumberOverflow", "lmi --check {dir}/observer.json", {{"observer.json", "{\"A\": [[1e400]]}\n"}}, 2,
       {"observer.json: is not valid JSON", "number overflow"}, "lmi"},
      {"DesignOutputUnderARegularFile", "-q design {dir}/bad.yaml -o {dir}/keep.txt/out", spec(kCheapTuning), 2,
       {"keep.txt/out: -o"}, "design"},
      {"DesignInfeasibleObserver", "-q design {dir}/bad.yaml -o {out}",
       spec(std::string(kCheapTuning) + "observer:\n  model: takeoff\n  objective: decay_rate\n  decay_rate: 1000\n"),
       1, {"lmi", "no solution"}, "design"},
      // --- design.json and the generated header (generate) -------------------------------------
      {"DesignJsonTruncated", "generate {dir}/design.json -o {out}", {}, 2, {"design.json:", "(syntax)"}, "generate",
       truncated_design},
      {"DesignJsonNegativeMass", "generate {dir}/design.json -o {out}", {}, 2, {"design.json: vehicle.mass"},
       "generate", edited_design_mass},
      {"DesignJsonUnknownField", "generate {dir}/design.json -o {out}", {}, 2,
       {"design.json: controller.gains.c.valeu"}, "generate", edited_design_unknown_field},
      {"DesignJsonGainWrongSize", "generate {dir}/design.json -o {out}", {}, 2,
       {"design.json: controller.gains.rho.value"}, "generate", edited_design_gain_size},
      {"DesignJsonNumberOverflow", "generate {dir}/design.json -o {out}",
       {{"design.json", "{\"format\": \"rotorforge-design\", \"format_version\": 1e400}\n"}}, 2,
       {"design.json: (syntax)", "number overflow"}, "generate"},
      {"NamespaceIsAKeyword", "generate {dir}/bad.yaml -o {out}", spec("codegen:\n  namespace: class\n"), 2,
       {"bad.yaml: codegen.namespace", "keyword"}, "generate"},
      {"HeaderNameWithPath", "generate {dir}/bad.yaml -o {out}", spec("codegen:\n  header: ../escape.hpp\n"), 2,
       {"bad.yaml: codegen.header", "path separator"}, "generate"},
      {"NamespaceOptionInvalid", "generate --namespace 9lives -o {out}", {}, 2, {"--namespace", "not a C++ identifier"}, "generate"},
      // --- hardening: generated text, paths, limits, generated code, silent acceptance --------
      {"ScenarioNameWithNewline", sim, spec("scenarios:\n  - name: \"a\\nsystem \\\"touch x\\\"\"\n    base: paper-I\n"), 2,
       {"bad.yaml:2: scenarios[].name", "outside [A-Za-z0-9_.+-]"}},
      {"DescriptionWithControlCharacter", sim,
       spec("scenarios:\n  - name: s\n    base: paper-I\n    description: \"one\\rtwo\"\n"), 2,
       {"bad.yaml:4: scenarios[].description", "control character"}},
      {"ScenarioNameIsAPath", "compare {dir}/bad.yaml --scenario paper-I -o {out}",
       spec("scenarios:\n  - name: ../../victim\n    base: paper-I\n"), 2, {"bad.yaml:2: scenarios[].name", "`../../victim`"}},
      {"ScenarioTooManySteps", sim,
       spec("simulation:\n  step: 0.0001\nscenarios:\n  - name: long\n    base: paper-I\n    duration: 100000\n"), 2,
       {"bad.yaml:6: scenarios[].duration", "kMaxStepsPerRun"}},
      {"SpecTooManyStepsInAll", sim,
       spec("simulation:\n  trace_period: 0.1\nscenarios:\n" + [] {
         std::string y;
         for (int i = 0; i < 5; ++i) y += "  - name: s" + std::to_string(i) + "\n    base: paper-I\n    duration: 90000\n";
         return y;
       }()),
       2, {"bad.yaml:4: scenarios", "kMaxStepsPerSpec"}},
      {"TraceTooManyRows", sim,
       spec("simulation:\n  trace_period: 0.001\nscenarios:\n  - name: long\n    base: paper-I\n    duration: 99000\n"), 2,
       {"bad.yaml:2: simulation.trace_period", "kMaxTraceRows"}},
      {"TuningWorkTooLarge", tune, spec("tuning:\n  budget: 10000000\n  monte_carlo: 100\n"), 2,
       {"bad.yaml:2: tuning.budget", "kMaxTuningSteps"}},
      {"BudgetOptionTooLarge", "-q tune --budget 20000000 -o {out}", {}, 2, {"--budget", "limit of tuning.budget"}},
      {"SpecTooLarge", "simulate {dir}/big.yaml -o {out}", {}, 2, {"big.yaml: SPEC", "kMaxSpecBytes"}, "", big_spec},
      {"SpecIsDevZero", "simulate /dev/zero -o {out}", {}, 2, {"/dev/zero: SPEC", "kMaxSpecBytes"}},
      {"InputsCsvTooLarge", "simulate --controller openloop --inputs {dir}/big.csv -o {out}", {}, 2,
       {"big.csv: --inputs", "kMaxCsvBytes"}, "", big_csv},
      {"ObserverTooManyStates", "lmi {dir}/bad.yaml -o {out}", spec(large_observer(17)), 2,
       {"bad.yaml:3: observer.A", "kMaxObserverStates"}, "lmi"},
      {"NamespaceIsAMacro", "generate {dir}/bad.yaml -o {out}", spec("codegen:\n  namespace: M_PI\n"), 2,
       {"bad.yaml: codegen.namespace", "`M_PI` is a macro"}, "generate"},
      {"NamespaceReserved", "generate {dir}/bad.yaml -o {out}", spec("codegen:\n  namespace: _Upper\n"), 2,
       {"bad.yaml: codegen.namespace", "reserved"}, "generate"},
      {"FloatUnderflow", "generate {dir}/bad.yaml -o {out}",
       spec("vehicle:\n  preset: paper\n  max_rotor_speed: 0\n  thrust_coefficient: 1e-50\ncodegen:\n  scalar: float\n"), 2,
       {"bad.yaml: vehicle.thrust_coefficient", "1e-50 underflows float"}, "generate"},
      {"DuplicateYamlKey", sim, spec("vehicle:\n  mass: 2\n  mass: 3\n"), 2,
       {"bad.yaml:3: vehicle.mass", "duplicate key `mass` (first given at line 2)"}},
      {"SecondYamlDocument", sim, spec("vehicle:\n  mass: 2\n---\nvehicle:\n  mass: 3\n"), 2,
       {"bad.yaml:3: (syntax)", "second YAML document"}},
      {"GainsJsonUnknownKey", "simulate --gains {dir}/gains.json -o {out}",
       gains("{\"controller\": {\"rh0\": [1, 1, 1, 1, 1, 1]}}"), 2, {"gains.json: controller.rh0", "did you mean `rho`"}},
      {"GainsJsonIsADesign", "simulate --gains {dir}/gains.json -o {out}",
       gains("{\"format\": \"rotorforge-design\", \"controller\": {\"gains\": {}}}"), 2,
       {"gains.json: format", "would go unused"}},
      {"WindowAfterTheRun", "simulate {dir}/bad.yaml --scenario s -o {out}",
       spec("scenarios:\n  - name: s\n    base: paper-I\n    duration: 1\n"), 2,
       {"bad.yaml: simulation.window", "nothing would be measured"}},
  };
  return c;
}

}  // namespace

const std::vector<BadInputCase>& bad_input_cases() {
  static const std::vector<BadInputCase> cases = make_cases();
  return cases;
}

}  // namespace rotorforge::testing
