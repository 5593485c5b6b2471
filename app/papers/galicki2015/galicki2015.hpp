#pragma once
/// \file
/// Galicki 2015: finite-time continuous TSM with the uniform robust exact differentiator.

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "app/papers/ensemble.hpp"
#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// Adds the paper's types to `registry`: plant edda, controllers galicki_tsm and first_order_smc
/// (registration.cpp).
void register_galicki2015(Registry& registry);

/// `robosmc reproduce galicki2015` into `options.out_dir` (reproduce.cpp): the single-run sections,
/// then ensemble_galicki2015 on the bundled campaign into `out_dir`/ensemble/; returns an exit
/// status.
int reproduce_galicki2015(const ReproduceOptions& options, std::ostream& out, std::ostream& err);

/// The ensemble section alone (reproduce.cpp): runs the campaign of `options` and prints the
/// table as mean [CI] and each claim as "holds in x % [CI] of n draws". With `record`, stores the
/// verdicts there (the "ensemble" key the reproduction adds to its single-run summary.json).
/// Returns an exit status.
int ensemble_galicki2015(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                         nlohmann::json* record = nullptr);

}  // namespace robosmc::app
