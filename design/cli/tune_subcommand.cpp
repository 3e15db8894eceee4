// rotorforge tune [SPEC] -o DIR [--budget N] [--seed S] [--threads T] [--quiet] [--json]
// Tunes the controller gains by simulated tracking cost (design/tuning/tuner.hpp); writes
// DIR/gains.json (readable by --gains and apply_gains_json), DIR/history.csv and
// DIR/convergence.png. Exit 1 when no evaluated gains kept every scenario bounded.
// Under mpirun -np R every rank tunes in lockstep, each evaluation's simulations split over
// the ranks (design/tuning/evaluator.hpp); the first rank alone prints and writes, the same
// bytes as one process (docs/tuning.md).
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <optional>

#include "design/cli/commands.hpp"
#include "design/cli/common_options.hpp"
#include "design/cli/verify_campaign.hpp"
#include "design/common/errors.hpp"
#include "design/common/output_dir.hpp"
#include "design/spec/spec.hpp"
#include "design/tuning/progress_line.hpp"
#include "design/tuning/tuner.hpp"
#include "design/tuning/tuning_output.hpp"

namespace rotorforge::cli {

void register_tune(CLI::App& app, GlobalOptions& g) {
  struct Options {
    std::string spec, out;
    TuningOverrides overrides;
    bool quiet = false, json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand("tune", "Tune the controller gains by simulated tracking cost; writes DIR/gains.json");
  c->add_option("SPEC", o->spec, "Spec file (default: the built-in paper spec)");
  c->add_option("-o,--output", o->out, "Output folder")->required();
  add_tuning_overrides(c, o->overrides);
  c->add_flag("-q,--quiet", o->quiet, "No progress line and no summary");
  c->add_flag("--json", o->json, "Print gains.json on stdout");
  c->callback([o, &g]() {
    const verify::ProcessGroup& group = verify::ProcessGroup::world();
    refuse_launch_without_mpi(group, "tuning");
    spec::Spec s = spec::load_spec(o->spec);
    apply_tuning_overrides(o->overrides, s);
    // Only the first rank prints and writes; the others tune in lockstep with it.
    const bool quiet = g.quiet || o->quiet || !group.root();
    // Fault scenarios fly with the spec's fault observer, as `simulate` flies them.
    std::optional<runs::TakeoffObserverGains> observer;
    if (tuning::needs_observer(s)) observer = takeoff_observer(s, "");
    std::optional<OutputDir> out;  // before the work: a bad -o fails now, not after the tuning
    on_first_rank(group, [&] { out.emplace(o->out); });

    tuning::ProgressLine line(std::cerr, !quiet && ::isatty(STDERR_FILENO));
    tuning::TuningResult r;
    try {
      r = tuning::tune(s, [&](const tuning::TuningProgress& p) { line.update(p); }, observer ? &*observer : nullptr,
                       group);
    } catch (...) {
      line.finish();
      throw;
    }
    line.finish();
    if (!group.root()) return;

    const nlohmann::json j = tuning::gains_json(r, s);
    out->stage("gains.json", j.dump(2) + "\n");
    out->stage("history.csv", tuning::history_csv(r));
    tuning::plot_convergence(out->staging().string());
    out->commit();
    if (o->json) std::cout << j.dump(2) << "\n";
    if (!quiet) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "tune: cost %.6g -> %.6g (%ld evaluations, %ld simulations, %s%d threads, %.1f s); Ipopt: %s\n",
                    r.start.cost, r.final.cost, r.evaluations, r.simulations,
                    r.ranks > 1 ? (std::to_string(r.ranks) + " ranks x ").c_str() : "", r.threads, r.wall_time_s,
                    r.ipopt.ran ? (r.ipopt.status + (r.ipopt.accepted ? ", kept" : ", not kept")).c_str()
                                : ("skipped, " + r.ipopt.skipped_because).c_str());
      std::cerr << buf;
    }
  });
}

}  // namespace rotorforge::cli
