#pragma once
/// \file
/// Wang et al. 2020: the FFOTSMC family with the sliding perturbation observer.

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "app/papers/ensemble.hpp"
#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// Adds the paper's types to `registry`: plant siso_axis, controller ffotsmc_spo
/// (registration.cpp).
void register_wang2020(Registry& registry);

/// `robosmc reproduce wang2020` into `options.out_dir` (reproduce.cpp): the single-run sections,
/// then ensemble_wang2020 on the bundled campaign into `out_dir`/ensemble/; returns an exit status.
int reproduce_wang2020(const ReproduceOptions& options, std::ostream& out, std::ostream& err);

/// The ensemble section alone (reproduce.cpp): runs the campaign of `options` and prints the
/// table as mean [CI] and each claim as "holds in x % [CI] of n draws". With `record`, stores the
/// verdicts there (the "ensemble" key the reproduction adds to its single-run summary.json).
/// Returns an exit status.
int ensemble_wang2020(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                      nlohmann::json* record = nullptr);

/// Its section (0), the identified diagonal model (identification.cpp): runs `scenario`, writes
/// the excitation log to `out_dir` (with `overrides`, e.g. --log's), prints the section; returns an
/// exit status.
int reproduce_wang2020_identification(const std::string& scenario, const std::string& out_dir,
                                      const std::vector<std::string>& overrides, std::ostream& out,
                                      std::ostream& err);

}  // namespace robosmc::app
