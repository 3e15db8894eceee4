// The files of a campaign: draws.csv (one row per draw: index, pass, failed criteria, drawn
// parameters, each scenario's metrics) and summary.json (pass rate with its 95 % Wilson
// interval, percentiles of the worst-over-scenarios metrics, the worst draws by each
// criterion). Both are functions of the results alone (no times, no host names), so equal
// results give equal bytes, whatever the threads or ranks that computed them.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "design/spec/verification_settings.hpp"
#include "design/verify/campaign.hpp"

namespace rotorforge::verify {

std::string draws_csv(const std::vector<DrawResult>& results, const spec::VerificationSettings& v);

// seed: the campaign's seed (the spec's or --seed).
nlohmann::ordered_json summary_json(const std::vector<DrawResult>& results, const spec::VerificationSettings& v,
                                    std::uint64_t seed, const std::string& spec_file);

// One draw's parameters and per-scenario metrics, for `verify --draw K` (draw.json).
nlohmann::ordered_json draw_json(const DrawResult& r, const spec::VerificationSettings& v, std::uint64_t seed);

}  // namespace rotorforge::verify
