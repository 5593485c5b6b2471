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

/// Section (g), NOT IN THE PAPER (beyond_the_paper.cpp): the coupling study, a campaign whose one
/// grid dimension scales the Panda's inertial coupling (scenarios/campaigns/wang2020_coupling.yaml):
/// per coupling, ||e||_RMS and the saturation of joints 1 and 3 as mean [CI], and the claims (the
/// Table 2 ordering on all rows, FFOTSMCSPO lowest, the integer presets calm) as shares of draws.
int coupling_wang2020(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                      nlohmann::json* record = nullptr);

/// Section (h), NOT IN THE PAPER (beyond_the_paper.cpp): the *_ff and *_bl presets over the
/// Table 2 draws (scenarios/campaigns/wang2020_feedforward_ensemble.yaml): their ||e||_RMS,
/// saturation and lost-arm shares, and the claims (the *_ff ordering, every *_ff below every
/// *_bl, the paper's ordering on all rows for each family) as shares of draws.
int feedforward_wang2020(const EnsembleOptions& options, std::ostream& out, std::ostream& err,
                         nlohmann::json* record = nullptr);

/// Its section (0), the identified diagonal model (identification.cpp): runs `scenario` (one sine
/// per joint, the model the presets use) and `multisine` (two sines per joint, gravity told from
/// inertia), writes the excitation logs to `out_dir` and `out_dir`/multisine (with `overrides`,
/// e.g. --log's), prints the section; returns an exit status.
int reproduce_wang2020_identification(const std::string& scenario, const std::string& multisine,
                                      const std::string& out_dir,
                                      const std::vector<std::string>& overrides, std::ostream& out,
                                      std::ostream& err);

}  // namespace robosmc::app
