#pragma once
/// \file
/// The report of a campaign folder (campaign.sqlite + summary.json, docs/campaigns.md), drawn
/// from its records by gnuplot:
///   - `fig_campaign_boxes`: box plots per controller of ‖e‖_RMS and of max |e| over the runs
///     that finished (log axes: controllers decades apart stay visible);
///   - `fig_campaign_failures_<j>`: per value of dimension j (grid values, choices), the share of
///     runs each controller failed — for a fault campaign, the failure rate per fault;
///   - `fig_campaign_vs_<j>`: ‖e‖_RMS of each finished run against the number dimension j drew
///     (one point per run and controller).
/// (report.cpp writes the campaign's tables beside them).

#include <string>
#include <vector>

#include "app/report/figures.hpp"

namespace robosmc::app {

/// True when `dir` is a campaign folder (has campaign.sqlite).
bool is_campaign_folder(const std::string& dir);

/// Draws the figures of a campaign folder next to its database and returns them. Throws
/// FigureError.
std::vector<Figure> write_campaign_figures(const std::string& dir,
                                           const FigureOptions& options = {});

}  // namespace robosmc::app
