// The Monte Carlo section of report.md (`design --verify-draws N`): the campaign's
// distributions, pass rate with its 95 % Wilson interval, the percentiles of the errors,
// the worst draws and the figures.
#pragma once

#include <string>
#include <vector>

#include "design/cli/verify_campaign.hpp"

namespace rotorforge::cli {

// files_prefix: what the campaign's files are called beside report.md ("campaign_").
std::string campaign_report_markdown(const CampaignRun& run, const spec::VerificationSettings& v,
                                     const std::vector<std::string>& plots, const std::string& files_prefix);

}  // namespace rotorforge::cli
