// rotorforge compare [SPEC] -o DIR: every scenario with both controllers (BSMC and the
// standard backstepping controller); writes DIR/compare.md (the metrics table),
// DIR/metrics.json, one trace per run and the plots of Figs. 3-8 in the paper's style.
#include <iostream>

#include "design/cli/commands.hpp"
#include "design/cli/common_options.hpp"
#include "design/common/output_dir.hpp"
#include "design/common/text_checks.hpp"
#include "design/report/gnuplot.hpp"
#include "design/report/metrics_table.hpp"
#include "design/report/trajectory_plots.hpp"
#include "design/sim/metrics_json.hpp"

namespace rotorforge::cli {

void register_compare(CLI::App& app, GlobalOptions& g) {
  struct Options { std::string spec, out, plant, gains; std::vector<std::string> scenarios; };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("compare", "Every scenario with BSMC and standard backstepping: a table and plots");
  c->add_flag("-q,--quiet", g.quiet, "Print no progress lines");
  c->add_option("SPEC", o->spec, "Spec file (default: the built-in paper spec)");
  c->add_option("-o,--output", o->out, "Output folder")->required();
  c->add_option("--plant", o->plant, "design | rigid_body (default: the spec's plant.model)");
  c->add_option("--gains", o->gains, "gains.json from `rotorforge tune`");
  c->add_option("--scenario", o->scenarios, "Only these scenarios (repeatable; default: all)");
  c->callback([o, &g]() {
    const spec::Spec s = load_spec_with_gains(o->spec, o->gains);
    std::vector<const sim::Scenario*> list;
    if (o->scenarios.empty())
      for (const auto& sc : s.scenarios) list.push_back(&sc);
    else
      for (const auto& n : o->scenarios) list.push_back(&runs::scenario_by_name(s, n));
    OutputDir out(o->out);
    const model::PlantModel plant = o->plant.empty() ? s.plant : parse_plant(o->plant);
    std::vector<sim::Metrics> rows;
    nlohmann::json all = nlohmann::json::array();
    std::string plots;
    if (!report::gnuplot_available()) std::cerr << "warning: gnuplot not found; plots skipped\n";
    for (const sim::Scenario* sc : list) {
      std::vector<report::TraceFile> traces;
      for (runs::ControllerKind k : {runs::ControllerKind::kBsmc, runs::ControllerKind::kBackstepping}) {
        runs::RunOptions ro;
        ro.controller = k;
        ro.plant = plant;
        // The scenario name passed name_problem() at load; staged_path() refuses anything
        // but a plain file name all the same. The trace streams to disk as it is recorded.
        const std::string csv = sc->name + "_" + runs::to_string(k) + ".csv";
        ro.trace_file = out.staged_path(csv).string();
        const sim::SimulationResult r = run_with_observer(s, *sc, ro, "");
        traces.push_back({k == runs::ControllerKind::kBsmc ? "BSMC" : "standard backstepping", csv});
        rows.push_back(r.metrics);
        all.push_back(sim::to_json(r.metrics));
        if (!g.quiet)
          std::cerr << "compare: " << sc->name << " / " << runs::to_string(k) << ": RMS position error "
                    << (r.metrics.not_measured.empty() ? report::table_number(r.metrics.rms_position_error, "%.6g") + " m"
                                                       : "not measured (" + r.metrics.not_measured + ")")
                    << (r.metrics.divergence.diverged ? " (diverged)" : "") << "\n";
      }
      report::PlotSettings ps;
      ps.max_rotor_speed = s.controller.max_rotor_speed;
      for (const std::string& f :
           report::plot_trajectories(out.staging().string(), sc->name, sc->name + ": " + sc->description, traces, ps))
        plots += "![" + f + "](" + f + ")\n";
    }
    std::string md = "# BSMC against standard backstepping\n\nSpec: " + markdown_text(s.file) + ", plant: " +
                     model::to_string(plant) + ".\n\n" + report::metrics_table(rows) + "\n" + plots;
    out.stage("compare.md", md);
    out.stage("metrics.json", all.dump(2) + "\n");
    out.commit();
    std::cout << report::metrics_table(rows);
  });
}

}  // namespace rotorforge::cli
