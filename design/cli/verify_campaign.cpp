#include "design/cli/verify_campaign.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "design/cli/common_options.hpp"
#include "design/common/errors.hpp"
#include "design/verify/campaign_output.hpp"
#include "design/verify/progress_meter.hpp"

namespace rotorforge::cli {

namespace {

bool needs_observer(const spec::Spec& s) {
  for (const std::string& name : s.verification.scenarios) {
    const sim::Scenario* sc = sim::find_scenario(s.scenarios, name);
    if (sc && sc->fault.kind != sim::FaultSpec::Kind::kNone) return true;
  }
  return false;
}

}  // namespace

CampaignObserver campaign_observer(const spec::Spec& s) {
  if (!needs_observer(s) || !s.observer.IsDefined() || s.observer.IsNull()) return nullptr;
  return std::make_unique<runs::TakeoffObserverGains>(takeoff_observer(s, ""));
}

CampaignObserver campaign_observer(const VerifyInput& in) {
  if (!needs_observer(in.spec)) return nullptr;
  if (in.from_design)
    return in.design_observer ? std::make_unique<runs::TakeoffObserverGains>(*in.design_observer) : nullptr;
  return campaign_observer(in.spec);
}

CampaignRun run_campaign(const verify::CampaignSetup& setup, const verify::ProcessGroup& group,
                         const CampaignRunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const long total = setup.spec->verification.draws;
  long first = 0, count = 0;
  group.block(total, first, count);
  verify::ProgressMeter meter(std::cerr, o.interactive, total, count > 0 ? static_cast<double>(total) / count : 1.0);
  std::vector<verify::DrawResult> local;
  try {
    local = verify::run_draws(setup, first, count, o.threads, [&](long done, long) { meter.update(done); });
  } catch (...) {
    meter.finish(0, true);
    if (group.size() > 1) {
      std::cerr << "verify: rank " << group.rank() << " failed; stopping every rank\n";
      group.abort(3);
    }
    throw;
  }
  const std::size_t n_sc = setup.spec->verification.scenarios.size();
  const std::size_t width = verify::DrawResult::flat_size(n_sc);
  std::vector<double> flat(local.size() * width);
  for (std::size_t i = 0; i < local.size(); ++i) local[i].flatten(flat.data() + i * width);
  const std::vector<double> all = group.gather(flat);
  CampaignRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!group.root()) return run;
  meter.finish(total, o.quiet);
  if (group.size() == 1) {
    run.results = std::move(local);
  } else {
    for (std::size_t at = 0; at + width <= all.size(); at += width)
      run.results.push_back(verify::DrawResult::unflatten(all.data() + at, n_sc));
  }
  run.draws_csv = verify::draws_csv(run.results, setup.spec->verification);
  run.summary = verify::summary_json(run.results, setup.spec->verification, setup.seed, setup.spec->file);
  return run;
}

std::string campaign_summary_line(const CampaignRun& run) {
  const auto& s = run.summary;
  const double lo = s["pass_rate_wilson_95"][0].get<double>(), hi = s["pass_rate_wilson_95"][1].get<double>();
  char buf[200];
  std::snprintf(buf, sizeof buf, "%ld draws, %ld passed: %.1f %% (95 %% Wilson interval %.1f .. %.1f %%), %.1f s",
                s["draws"].get<long>(), s["passed"].get<long>(), 100 * s["pass_rate"].get<double>(), 100 * lo, 100 * hi,
                run.seconds);
  return buf;
}

void refuse_launch_without_mpi(const verify::ProcessGroup& group, const std::string& work) {
  if (!group.launched_without_mpi()) return;
  if (group.launcher().rank != 0) group.abort(2);
  throw InputError("", 0, "mpirun",
                   "started by an MPI launcher with " + std::to_string(group.launcher().size) +
                       " processes, but this rotorforge was built without MPI (ROTORFORGE_MPI=OFF or MPI not found), so "
                       "every process would run the whole " + work + "; run it as one process, or build with Open MPI "
                       "(scripts/setup.sh installs it)");
}

namespace {

// main()'s exit code for a failure: CLI11's own usage errors carry theirs.
int cli_exit_code_of(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const CLI::RuntimeError& x) {
    return x.get_exit_code();
  } catch (...) {
    return exit_code_of(e);
  }
}

}  // namespace

void on_first_rank(const verify::ProcessGroup& group, const std::function<void()>& step) {
  if (group.size() == 1) {
    step();
    return;
  }
  std::exception_ptr failed;
  if (group.root()) {
    try {
      step();
    } catch (...) {
      failed = std::current_exception();
    }
  }
  const std::vector<double> codes = group.all_gather({failed ? static_cast<double>(cli_exit_code_of(failed)) : 0.0});
  if (failed) std::rethrow_exception(failed);
  if (codes.front() != 0) throw CLI::RuntimeError(static_cast<int>(codes.front()));
}

}  // namespace rotorforge::cli
