// rotorforge verify [SPEC|DESIGN.json] -o DIR [--draws N] [--seed S] [--threads T] [--draw K]
// A Monte Carlo campaign over the spec's `verification:` block (docs/verification.md):
// DIR/draws.csv, DIR/summary.json and the campaign's plots; with --draw K, draw K alone with
// its traces, metrics and figures. A campaign whose draws fail is still a success (exit 0):
// summary.json says how many.
#include <unistd.h>

#include <iostream>

#include "design/cli/commands.hpp"
#include "design/cli/common_options.hpp"
#include "design/cli/verify_campaign.hpp"
#include "design/cli/verify_input.hpp"
#include "design/common/errors.hpp"
#include "design/common/output_dir.hpp"
#include "design/report/trajectory_plots.hpp"
#include "design/sim/metrics_json.hpp"
#include "design/verify/campaign_output.hpp"

namespace rotorforge::cli {

namespace {

// --draw K: the draw's parameters and outcome (draw.json), each scenario's trace and metrics,
// and the trajectory figures.
void replay_draw(const verify::CampaignSetup& setup, long k, OutputDir& out, bool quiet) {
  std::vector<sim::SimulationResult> runs;
  const verify::DrawResult r = verify::run_draw(setup, k, &runs);
  const spec::VerificationSettings& v = setup.spec->verification;
  out.stage("draw.json", verify::draw_json(r, v, setup.seed).dump(2) + "\n");
  report::PlotSettings ps;
  ps.max_rotor_speed = setup.spec->controller.max_rotor_speed;
  ps.min_rotor_speed = setup.spec->controller.min_rotor_speed;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string& name = v.scenarios[i];
    out.stage(name + "_trace.csv", runs[i].trace.to_csv());
    out.stage(name + "_metrics.json", sim::to_json(runs[i].metrics).dump(2) + "\n");
  }
  // The figures read the traces from the staging folder, where stage() put them.
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string& name = v.scenarios[i];
    report::plot_trajectories(out.staging().string(), name,
                              name + ", draw " + std::to_string(k) + " (" +
                                  (r.passed() ? std::string("passed") : "failed: " + verify::failure_text(r.failures)) + ")",
                              {{"BSMC", name + "_trace.csv"}}, ps);
  }
  out.commit();
  if (!quiet)
    std::cerr << "verify: draw " << k << " " << (r.passed() ? "passed" : "failed (" + verify::failure_text(r.failures) + ")")
              << "; traces and figures in " << out.path().string() << "\n";
}

}  // namespace

void register_verify(CLI::App& app, GlobalOptions& g) {
  struct Options {
    std::string input, out, gains, spec, plant;
    long long draws = 0, seed = 0, draw = 0;
    int threads = 0;
    CLI::Option *draws_opt = nullptr, *seed_opt = nullptr, *draw_opt = nullptr, *threads_opt = nullptr;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("verify",
                                   "Monte Carlo campaign over the spec's verification block: DIR/draws.csv, "
                                   "DIR/summary.json, plots; --draw K replays one draw with its traces");
  c->add_flag("-q,--quiet", g.quiet, "Print no progress lines");
  c->add_option("INPUT", o->input, "Spec file or design.json (default: the built-in paper spec)");
  c->add_option("-o,--output", o->out, "Output folder")->required();
  o->draws_opt = c->add_option("--draws", o->draws, "Number of draws (default: verification.draws)");
  o->seed_opt = c->add_option("--seed", o->seed, "Seed of the draws' streams (default: verification.seed)");
  o->threads_opt = c->add_option("--threads", o->threads, "Threads (0: one per core)");
  o->draw_opt = c->add_option("--draw", o->draw, "Replay draw K alone (0-based) with its traces and figures");
  c->add_option("--gains", o->gains, "gains.json from `rotorforge tune` to fly instead of the spec's gains");
  c->add_option("--spec", o->spec, "With a design.json: the spec whose scenarios and verification block to use");
  c->add_option("--plant", o->plant, "design | rigid_body (default: the spec's plant.model)");
  c->callback([o, &g]() {
    const verify::ProcessGroup& group = verify::ProcessGroup::world();
    refuse_launch_without_mpi(group);
    if (o->draws_opt->count() && o->draws < 1)
      throw InputError("", 0, "--draws", "expected a whole number of at least 1, got " + std::to_string(o->draws));
    if (o->seed_opt->count() && (o->seed < 0 || o->seed > 4294967295LL))
      throw InputError("", 0, "--seed", "expected a whole number in [0, 4294967295], got " + std::to_string(o->seed));
    if (o->threads_opt->count() && o->threads < 0)
      throw InputError("", 0, "--threads", "expected 0 (one per core) or more, got " + std::to_string(o->threads));
    if (o->draw_opt->count() && o->draw < 0)
      throw InputError("", 0, "--draw", "expected a draw index of 0 or more, got " + std::to_string(o->draw));
    VerifyInput in = load_verify_input(o->input, o->spec, o->gains);
    spec::Spec& s = in.spec;
    if (o->draws_opt->count()) s.verification.draws = static_cast<long>(o->draws);
    const std::uint64_t seed = o->seed_opt->count() ? static_cast<std::uint64_t>(o->seed) : s.verification.seed;
    const model::PlantModel plant = o->plant.empty() ? s.plant : parse_plant(o->plant);
    const CampaignObserver obs = campaign_observer(in);
    verify::CampaignSetup setup;
    setup.spec = &s;
    setup.observer = obs.get();
    setup.rotor_observer = in.design_rotor_observer ? &*in.design_rotor_observer : nullptr;
    setup.plant = plant;
    setup.seed = seed;
    const bool quiet = g.quiet || !group.root();

    if (o->draw_opt->count()) {
      if (!group.root()) return;  // one draw: the first rank flies it
      OutputDir out(o->out);
      replay_draw(setup, static_cast<long>(o->draw), out, quiet);
      return;
    }
    CampaignRunOptions ro;
    ro.threads = o->threads;
    ro.interactive = !quiet && ::isatty(STDERR_FILENO);
    ro.quiet = quiet;
    // Only the first rank writes; the others compute their share and hand it over.
    std::optional<OutputDir> out;
    if (group.root()) out.emplace(o->out);
    const CampaignRun run = run_campaign(setup, group, ro);
    if (!group.root()) return;
    out->stage("draws.csv", run.draws_csv);
    out->stage("summary.json", run.summary.dump(2) + "\n");
    verify::plot_campaign(out->staging().string(), run.results, s.verification);
    out->commit();
    if (!quiet) std::cerr << "verify: " << campaign_summary_line(run) << "; " << out->path().string() << "/summary.json\n";
  });
}

}  // namespace rotorforge::cli
