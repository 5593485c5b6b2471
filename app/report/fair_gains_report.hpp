#pragma once
/// \file
/// The report of a fair-gains study (`robosmc reproduce PAPER --tuned`, `robosmc compare --tuned`;
/// app/papers/fair_gains.hpp): its held-out campaign folder `fair_gains/ensemble/` gets, beside
/// the campaign's own tables, the study's (read from `../fair_gains.json` and each controller's
/// `../tune/<controller>/tune.json`): the scenario's gains against the tuned ones, the training
/// and held-out scores at both (over-fitting shows as a held-out score far above the training
/// one), the claims at both sets of gains, and the search's convergence per controller.

#include <iosfwd>
#include <string>

namespace robosmc::app {

/// `text` with &, <, >, " as HTML character references.
std::string escape_html(const std::string& text);

/// The study's fair_gains.json for the campaign folder `folder`, or "" when it is no study's.
std::string fair_gains_file(const std::string& folder);

/// Writes the study's tables (HTML) when `folder` is a study's held-out campaign; else nothing.
void fair_gains_tables(const std::string& folder, std::ostream& os);

/// The gnuplot datablocks and plot commands of the convergence figure (the best training score
/// after each evaluation, per controller; log y), or "" when `folder` is no study's. `data`
/// receives the datablocks.
std::string fair_gains_convergence_plot(const std::string& folder, std::string& data);

}  // namespace robosmc::app
