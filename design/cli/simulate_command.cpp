// rotorforge simulate [SPEC] --scenario NAME --controller bsmc|backstepping|openloop
//                            [--inputs U.csv] [--plant design|rigid_body]
//                            [--gains gains.json | --design design.json] -o DIR
// writes DIR/trace.csv and DIR/metrics.json. A run that diverged is still a success
// (exit 0): metrics.json says so.
#include <cstdio>
#include <iostream>

#include "design/cli/commands.hpp"
#include "design/cli/common_options.hpp"
#include "design/common/errors.hpp"
#include "design/common/output_dir.hpp"
#include "design/report/metrics_table.hpp"
#include "design/runs/run_scenario.hpp"
#include "design/sim/metrics_json.hpp"

namespace rotorforge::cli {

void register_simulate(CLI::App& app, GlobalOptions& g) {
  struct Options {
    std::string spec, scenario = "paper-I", controller = "bsmc", inputs, out, plant, gains, observer_law, design;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("simulate", "Fly one scenario; writes DIR/trace.csv and DIR/metrics.json");
  c->add_flag("-q,--quiet", g.quiet, "Print no progress lines");
  c->add_option("SPEC", o->spec, "Spec file (default: the built-in paper spec)");
  c->add_option("--scenario", o->scenario, "Scenario name")->capture_default_str();
  c->add_option("--controller", o->controller, "bsmc | backstepping | openloop")->capture_default_str();
  c->add_option("--inputs", o->inputs, "CSV t,U1,U2,U3,U4 replayed with zero-order hold (openloop)");
  c->add_option("--plant", o->plant, "design | rigid_body (default: the spec's plant.model)");
  c->add_option("--gains", o->gains, "gains.json from `rotorforge tune` to use instead of the spec's gains");
  c->add_option("--observer-law", o->observer_law, "adaptive | fast: overrides the spec's observer.law");
  c->add_option("--design", o->design,
                "design.json from `rotorforge design`: fly its gains and its observer as shipped");
  c->add_option("-o,--output", o->out, "Output folder")->required();
  c->add_flag("--json", o->json, "Print metrics.json on stdout");
  c->callback([o, &g]() {
    if (!o->design.empty() && !o->gains.empty())
      throw InputError("", 0, "--design", "--design carries its own gains; give --design or --gains, not both");
    if (!o->design.empty() && !o->observer_law.empty())
      throw InputError("", 0, "--design", "--design carries its own observer; --observer-law cannot change it");
    spec::Spec s = load_spec_with_gains(o->spec, o->gains);
    std::optional<runs::TakeoffObserverGains> shipped;
    std::optional<runs::RotorObserverGains> shipped_rotors;
    if (!o->design.empty()) shipped = apply_design_json(s, o->design, &shipped_rotors);
    runs::RunOptions ro;
    // The rotor-loss scenarios fly the design's all-rotor observer as shipped.
    if (shipped_rotors) ro.rotor_observer = &*shipped_rotors;
    ro.controller = runs::parse_controller_kind(o->controller, "--controller");
    ro.plant = o->plant.empty() ? s.plant : parse_plant(o->plant);
    std::vector<sim::InputSample> inputs;
    if (ro.controller == runs::ControllerKind::kOpenLoop) {
      if (o->inputs.empty()) throw InputError("", 0, "--inputs", "--controller openloop needs --inputs U.csv");
      inputs = sim::load_input_csv(o->inputs);
      ro.inputs = &inputs;
    } else if (!o->inputs.empty()) {
      throw InputError("", 0, "--inputs", "--inputs is only used with --controller openloop");
    }
    const sim::Scenario& sc = runs::scenario_by_name(s, o->scenario);
    // A window no control step reaches would give no errors at all: bad input here, where
    // the one run is the whole answer (tables of many runs say "not measured" instead).
    if (!(s.simulation.window[0] < sc.duration))
    {
      char why[240];
      std::snprintf(why, sizeof why, "the window [%g, %g] s starts after the end of scenario `%s` (%g s): nothing "
                    "would be measured", s.simulation.window[0], s.simulation.window[1], sc.name.c_str(), sc.duration);
      throw InputError(s.file, 0, "simulation.window", why);
    }
    OutputDir out(o->out);
    ro.trace_file = out.staged_path("trace.csv").string();  // streamed, never held whole
    const sim::SimulationResult r = run_with_observer(s, sc, ro, o->observer_law, shipped ? &*shipped : nullptr);
    const nlohmann::json m = sim::to_json(r.metrics);
    out.stage("metrics.json", m.dump(2) + "\n");
    out.commit();
    if (o->json) std::cout << m.dump(2) << "\n";
    if (!g.quiet) {
      std::cerr << "simulate: " << sc.name << " with " << o->controller << " on the "
                << model::to_string(ro.plant) << " plant: RMS position error "
                << (r.metrics.not_measured.empty() ? report::table_number(r.metrics.rms_position_error, "%.6g") + " m"
                                                   : "not measured (" + r.metrics.not_measured + ")")
                << " over [" << r.metrics.window[0] << ", " << r.metrics.window[1] << "] s";
      if (r.metrics.divergence.diverged)
        std::cerr << "; DIVERGED at t = " << r.metrics.divergence.time << " s (" << r.metrics.divergence.reason << ")";
      std::cerr << "\n";
    }
  });
}

}  // namespace rotorforge::cli
