// rotorforge design [SPEC] -o DIR [--no-tune] [--budget N] [--seed S] [--threads T]
// The end-to-end workflow: observer LMI (when the spec has an observer block) -> tuning (or
// the spec's fixed gains with --no-tune) -> design.json -> generated header -> verification
// (every scenario re-simulated with the final gains on the design and the rigid-body
// plants; the certificate re-checked from design.json's own matrices) -> report.md and its
// figures. Each stage prints one progress line; a failing stage stops the run with its
// reason and leaves DIR as it was (everything is staged and moved into place at the end).
// Under mpirun -np R the ranks tune in lockstep, each evaluation's simulations split over
// them (design/tuning/evaluator.hpp); everything else (the LMI, which every rank solves for
// the fault scenarios it flies, excepted) runs on the first rank alone, which also alone
// prints and writes. The other ranks end after the tuning.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "codegen/design_file.hpp"
#include "codegen/design_from_spec.hpp"
#include "codegen/generate.hpp"
#include "codegen/observer_from_spec.hpp"
#include "design/cli/commands.hpp"
#include "design/cli/common_options.hpp"
#include "design/cli/campaign_report.hpp"
#include "design/cli/design_verification.hpp"
#include "design/cli/lmi_heartbeat.hpp"
#include "design/cli/verify_campaign.hpp"
#include "design/common/errors.hpp"
#include "design/common/output_dir.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/lmi/observer_json.hpp"
#include "design/lmi/observer_yaml.hpp"
#include "design/cli/observer_selection_report.hpp"
#include "design/observer/estimation_cost.hpp"
#include "design/observer/observer_selection.hpp"
#include "design/observer/selection_json.hpp"
#include "design/runs/plausibility.hpp"
#include "design/runs/rotor_observer_design.hpp"
#include "design/cli/design_report.hpp"
#include "design/report/html_report.hpp"
#include "design/tuning/progress_line.hpp"
#include "design/tuning/tuner.hpp"
#include "design/tuning/tuning_output.hpp"

namespace rotorforge::cli {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void register_design(CLI::App& app, GlobalOptions& g) {
  struct Options {
    std::string spec, out;
    bool no_tune = false;
    bool allow_unflyable = false;
    long verify_draws = 0;
    TuningOverrides overrides;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "design", "LMI + tuning + code generation + verification: DIR/design.json, the header, DIR/report.md and report.html, plots");
  c->add_flag("-q,--quiet", g.quiet, "Print no progress lines");
  c->add_option("SPEC", o->spec, "Spec file (default: the built-in paper spec)");
  c->add_option("-o,--output", o->out, "Output folder")->required();
  c->add_flag("--no-tune", o->no_tune, "Keep the spec's gains (skip tuning)");
  c->add_flag("--allow-unflyable", o->allow_unflyable,
              "Write the design even when a verification run diverges or asks beyond the rotor limits after the transient");
  c->add_option("--verify-draws", o->verify_draws,
                "Also run a Monte Carlo campaign of N draws (the spec's verification block) and report its pass rate");
  add_tuning_overrides(c, o->overrides);
  c->callback([o, &g]() {
    const verify::ProcessGroup& group = verify::ProcessGroup::world();
    refuse_launch_without_mpi(group, "tuning");
    if (o->verify_draws < 0)
      throw InputError("", 0, "--verify-draws", "expected 0 (none) or more draws, got " + std::to_string(o->verify_draws));
    const auto t0 = std::chrono::steady_clock::now();
    auto say = [&](const std::string& line) {
      if (!g.quiet && group.root()) std::cerr << "design: " << line << "\n";
    };
    spec::Spec s = spec::load_spec(o->spec);
    apply_tuning_overrides(o->overrides, s);
    // On the first rank, which alone writes, before the work: a bad -o fails now.
    std::optional<OutputDir> out;
    on_first_rank(group, [&] { out.emplace(o->out); });
    if (o->no_tune && !group.root()) return;  // nothing to split over the ranks
    DesignReport rep;
    rep.spec = &s;

    // 0. Can the vehicle fly the scenarios at all? (design/runs/plausibility.hpp)
    const runs::Plausibility plaus = runs::plausibility(s, s.tuning.scenarios);
    rep.plausibility = plaus.text();
    if (!plaus.problems.empty()) {
      std::string why;
      for (const std::string& q : plaus.problems) why += (why.empty() ? "" : "; ") + q;
      throw NoSolution("plausibility", "this vehicle cannot fly the tuning scenarios: " + why);
    }
    {
      std::string lines = plaus.text();
      for (std::size_t at = 0; (at = lines.find('\n')) != std::string::npos;) {
        say("[0/5] check: " + lines.substr(0, at));
        lines.erase(0, at + 1);
      }
    }

    // 1. Observer LMI (51), certified.
    std::optional<observer::ObserverDesign> obs;
    std::optional<runs::TakeoffObserverGains> takeoff;
    std::optional<observer::ObserverSelection> selection;
    if (s.observer.IsDefined() && !s.observer.IsNull()) {
      const observer::ObserverProblem problem = codegen::observer_problem_of(s);
      if (problem.select_by_simulation && observer::takeoff_sized(problem)) {
        // Gamma and the decay rate by simulated estimation cost, every candidate certified.
        selection = observer::select_observer(problem);
        obs = selection->design;
        takeoff = takeoff_gains(*obs);
        rep.selection = &*selection;
        char buf[240];
        std::snprintf(buf, sizeof buf,
                      "[1/5] lmi: observer selection, %zu candidates in %.2f s: Gamma %.4g, decay rate %.4g 1/s, "
                      "RMS error %.3g noise-free, %.3g with the spec's noise",
                      selection->candidates.size(), selection->seconds, selection->best().gamma,
                      selection->best().decay_rate, selection->best().noise_free_error, selection->best().noisy_error);
        say(buf);
        if (!selection->requirements_met)
          // Not an error: the design is certified and the least cost; but it does not do what
          // the spec asked of it, which the user must hear (report.md says it too).
          std::fprintf(stderr,
                       "rotorforge design: warning: no certified observer candidate meets observer.requirements; "
                       "the least-cost one was chosen (slowest step %.3g s, sine RMS error %.3g): see report.md\n",
                       selection->best().step_settling_time, selection->best().sine_error);
      } else {
        LmiHeartbeat beat("design", static_cast<long>(problem.A.rows()), !g.quiet && group.root());
        obs = observer::design_observer(problem, beat.options());
        takeoff = takeoff_observer(s, "");
      }
      rep.observer = &*obs;
      char buf[200];
      std::snprintf(buf, sizeof buf, "[1/5] lmi: %s observer, certified, poles max Re %.4g, %.1f ms",
                    observer::law_name(obs->problem.law).c_str(), obs->certificate.spectral_abscissa,
                    1e3 * obs->solve_seconds);
      say(buf);
    } else {
      say("[1/5] lmi: the spec has no observer block; skipped");
    }

    // 2. Tuning.
    std::optional<tuning::LawChoice> laws;
    const tuning::TuningResult* tuned = nullptr;
    ControllerGains<double> gains = s.controller.gains;
    if (o->no_tune) {
      say("[2/5] tune: skipped (--no-tune), the spec's gains are used");
    } else {
      tuning::ProgressLine line(std::cerr, !g.quiet && group.root() && ::isatty(STDERR_FILENO));
      try {
        laws = tuning::tune_laws(s, [&](const std::string& law, const tuning::TuningProgress& p) {
          tuning::TuningProgress q = p;
          q.stage = law + " " + p.stage;
          line.update(q);
        }, takeoff ? &*takeoff : nullptr, group);
      } catch (...) {
        line.finish();
        throw;
      }
      line.finish();
      // The other ranks' part ends here: what follows runs on the first rank alone.
      if (!group.root()) return;
      tuned = &laws->shipped();
      gains = tuned->gains;
      rep.tuning = tuned;
      rep.laws = &*laws;
      out->stage("gains.json", tuning::gains_json(*tuned, s).dump(2) + "\n");
      out->stage("history.csv", tuning::history_csv(*tuned));
      if (tuning::plot_convergence(out->staging().string())) rep.convergence_plot = "convergence.png";
      char buf[200];
      for (const tuning::TuningResult& t : laws->results) {
        std::snprintf(buf, sizeof buf, "[2/5] tune %s: cost %.5g -> %.5g in %ld evaluations, %.1f s%s",
                      runs::to_string(t.controller), t.start.cost, t.final.cost, t.evaluations, t.wall_time_s,
                      &t == tuned ? " (shipped)" : "");
        say(buf);
      }
    }

    // The first stage's files, written once the work shared with the other ranks is done.
    if (obs) out->stage("observer.json", observer::design_to_json(*obs).dump(2) + "\n");
    if (selection) rep.selection_plot = plot_observer_selection(out->staging().string(), *selection);

    // 3. design.json and the header.
    const runs::ControllerKind shipped = tuned ? tuned->controller : runs::ControllerKind::kBsmc;
    codegen::Design d = codegen::design_from_spec(
        s, gains, shipped == runs::ControllerKind::kBackstepping ? AttitudeLaw::kBackstepping : AttitudeLaw::kSlidingMode);
    if (obs) d.observer = codegen::observer_design_block(*obs, s.controller.sample_period);
    if (selection) d.observer->selection = observer::selection_to_json(*selection);
    // The all-rotor fault observer of the vehicle and sample period (the one the rotor-loss
    // scenarios fly), shipped so that the header can fly fault-tolerant.
    try {
      const runs::RotorObserverDesign& rotors = runs::rotor_observer_for(s, s.controller.sample_period);
      d.rotor_observer = rotor_observer_block(rotors, s.controller.sample_period);
      rep.rotor_selection = &rotors.selection;
      char buf[300];
      std::snprintf(buf, sizeof buf, "[3/5] generate: all-rotor observer certified, Gamma per channel %.4g, %.4g, %.4g, "
                    "%.4g (%zu candidates in %.2f s), decay rate %.4g 1/s, sampled spectral radius %.6g",
                    rotors.gamma[0], rotors.gamma[1], rotors.gamma[2], rotors.gamma[3],
                    rotors.selection.candidates.size(), rotors.selection.seconds, rotors.decay_rate,
                    rotors.spectral_radius);
      say(buf);
    } catch (const NoSolution& e) {
      say(std::string("[3/5] generate: no all-rotor observer for this vehicle (") + e.what() +
          "); the header has no FaultTolerantController");
    }
    const codegen::OutputFiles files = codegen::generated_files(d, s.file, true);
    for (const auto& [name, content] : files) out->stage(name, content);
    rep.design_files = files;
    say("[3/5] generate: design.json and " + d.codegen.header + " (namespace " + d.codegen.name_space + ", " +
        d.codegen.scalar + ")");

    // 4. Verification.
    spec::Spec final_spec = s;
    final_spec.controller.gains = gains;
    const std::string design_json = files.front().first == "design.json" ? files.front().second : files.back().second;
    const tuning::TuningResult* other = nullptr;
    if (laws)
      for (const tuning::TuningResult& t : laws->results)
        if (&t != tuned) other = &t;
    rep.verification = verify_design(final_spec, design_json, takeoff ? &*takeoff : nullptr, out->staging().string(),
                                     shipped, other ? &other->gains : nullptr);
    {
      char buf[200];
      std::snprintf(buf, sizeof buf, "[4/5] verify: %zu runs on the design and rigid-body plants, %d diverged; "
                    "certificate from design.json: %s",
                    rep.verification.rows.size(), rep.verification.diverged_runs,
                    rep.verification.certificate_checked ? (rep.verification.certificate_passed ? "passed" : "FAILED")
                                                        : "no observer");
      say(buf);
    }
    // Flyable by construction: no run of the tuning set may diverge, and no noise-free one may
    // ask the rotors for the impossible after the start-up transient (a noise scenario's
    // requests answer the noise, which no authority bounds; it is judged on divergence).
    rep.unflyable = unflyable_runs(rep.verification, s, shipped);
    if (!rep.unflyable.empty()) {
      say("[4/5] verify: " + std::to_string(rep.unflyable.size()) + " runs are not flyable: " + rep.unflyable.front());
    }
    if (o->verify_draws > 0) {
      // The campaign of `rotorforge verify` on the final gains, its files beside report.md.
      spec::Spec campaign = final_spec;
      campaign.verification.draws = o->verify_draws;
      verify::CampaignSetup setup;
      setup.spec = &campaign;
      setup.observer = takeoff ? &*takeoff : nullptr;
      setup.plant = s.plant;
      setup.seed = campaign.verification.seed;
      CampaignRunOptions ro;
      ro.threads = s.tuning.threads;
      ro.interactive = !g.quiet && ::isatty(STDERR_FILENO);
      ro.quiet = true;
      const CampaignRun run = run_campaign(setup, verify::ProcessGroup::single(), ro);
      out->stage("campaign_draws.csv", run.draws_csv);
      out->stage("campaign_summary.json", run.summary.dump(2) + "\n");
      const std::vector<std::string> plots =
          verify::plot_campaign(out->staging().string(), run.results, campaign.verification, "campaign_");
      rep.campaign = campaign_report_markdown(run, campaign.verification, plots, "campaign_");
      say("[4/5] verify: Monte Carlo campaign, " + campaign_summary_line(run));
    }
    if (rep.verification.certificate_checked && !rep.verification.certificate_passed)
      throw NoSolution("certificate", "the observer read back from design.json fails its certificate: " +
                                          rep.verification.certificate_reason);

    // 5. The report.
    rep.wall_time_s = seconds_since(t0);
    const std::string report_md = design_report_markdown(rep);
    out->stage("report.md", report_md);
    // The same content as one self-contained page, the figures embedded.
    out->stage("report.html", report::markdown_to_html(report_md, out->staging().string(), "rotorforge design report"));
    if (!rep.unflyable.empty() && !o->allow_unflyable)
      throw NoSolution("verification", std::to_string(rep.unflyable.size()) + " verification runs are not flyable (" +
                                           rep.unflyable.front() + "); see the report for all of them, or pass "
                                           "--allow-unflyable to write the design anyway");
    out->commit();
    char buf[200];
    std::snprintf(buf, sizeof buf, "[5/5] report: %s/report.md and report.html (%.1f s in all)", o->out.c_str(), seconds_since(t0));
    say(buf);
  });
}

}  // namespace rotorforge::cli
