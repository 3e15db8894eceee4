// A campaign run end to end, shared by `rotorforge verify` and `design --verify-draws`: the
// observer the fault scenarios need, the draws split over the process group's ranks and each
// rank's threads, the blocks merged on the first rank, and the files' contents.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "design/cli/verify_input.hpp"
#include "design/verify/campaign.hpp"
#include "design/verify/campaign_plots.hpp"
#include "design/verify/process_group.hpp"

namespace rotorforge::cli {

// The observer for the campaign's fault scenarios: the design.json's, else the spec's
// observer block designed (LMI), else none (null). Only made when a scenario has a fault.
using CampaignObserver = std::unique_ptr<runs::TakeoffObserverGains>;
CampaignObserver campaign_observer(const VerifyInput& in);
CampaignObserver campaign_observer(const spec::Spec& s);

struct CampaignRunOptions {
  int threads = 0;
  bool interactive = false;  // progress line on a terminal
  bool quiet = false;
};

struct CampaignRun {
  std::vector<verify::DrawResult> results;  // all draws on the first rank; empty elsewhere
  std::string draws_csv;
  nlohmann::ordered_json summary;
  double seconds = 0;
};

// Flies the spec's verification.draws draws; on ranks other than the first, returns after
// handing its block over (results empty).
CampaignRun run_campaign(const verify::CampaignSetup& setup, const verify::ProcessGroup& group,
                         const CampaignRunOptions& o);

// "1000 draws, 987 passed: 98.7 % (95 % Wilson interval 97.8 .. 99.3 %), 2.1 s".
std::string campaign_summary_line(const CampaignRun& run);

// Throws InputError on the first rank (exit 2, once) when a build without MPI runs under a
// launcher; the other ranks exit 2 quietly. `work` names what every process would run in
// full ("campaign", "tuning").
void refuse_launch_without_mpi(const verify::ProcessGroup& group, const std::string& work = "campaign");

// Runs `step` on the first rank only (creating the output folder, say) and tells every rank
// whether it succeeded (a collective), so that a failure there stops the other ranks at once
// instead of leaving them waiting in the tuning's collectives. The first rank rethrows the
// failure; the others end quietly with its exit code (CLI::RuntimeError).
void on_first_rank(const verify::ProcessGroup& group, const std::function<void()>& step);

}  // namespace rotorforge::cli
