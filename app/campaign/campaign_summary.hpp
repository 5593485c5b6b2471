#pragma once
/// \file
/// A campaign's statistics, computed from its records alone (so `robosmc report` and `campaign
/// merge` get the same numbers as the campaign itself): per controller the failure counts and
/// share with its Wilson CI, and for each key metric mean, sd, median, 5th/95th percentile and the
/// bootstrap CI of the mean over the finite runs; the same per value of each varied dimension
/// (grid values and choices by value, drawn numbers in five quantile bins); and for each pair of
/// controllers the share of draws in which the first beats the second on a metric, paired by run.
/// docs/campaigns.md has the document's layout.

#include <iosfwd>

#include <nlohmann/json.hpp>

#include "app/campaign/records.hpp"

namespace robosmc::app {

/// summary.json's document. Deterministic: the same records give the same bytes.
nlohmann::ordered_json campaign_statistics(const CampaignRecords& records);

/// The tables `robosmc campaign` prints: per controller, the comparisons, per dimension value.
void print_campaign_table(const nlohmann::ordered_json& statistics, std::ostream& out);

}  // namespace robosmc::app
