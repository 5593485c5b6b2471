#pragma once
/// \file
/// Ferrara & Incremona 2015: integral suboptimal second-order sliding mode.

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "app/papers/ensemble.hpp"
#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// Adds the paper's types to `registry`: plant comau_smart3, controllers inner_loop_pd, ssosm and
/// issosm (registration.cpp).
void register_ferrara2015(Registry& registry);

/// `robosmc reproduce ferrara2015` into `options.out_dir` (reproduce.cpp): the single-run sections,
/// then ensemble_ferrara2015 on the bundled campaign into `out_dir`/ensemble/; returns an exit
/// status.
int reproduce_ferrara2015(const ReproduceOptions& options, std::ostream& out, std::ostream& err);

/// The ensemble section alone (reproduce.cpp): runs the campaign of `options` and prints the
/// table as mean [CI] and each claim as "holds in x % [CI] of n draws". With `record`, stores the
/// verdicts there (the "ensemble" key the reproduction adds to its single-run summary.json).
/// Returns an exit status.
int ensemble_ferrara2015(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                         nlohmann::json* record = nullptr);

}  // namespace robosmc::app
