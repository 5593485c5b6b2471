#pragma once
/// \file
/// Wang et al. 2020: the FFOTSMC family with the sliding perturbation observer.

#include <iosfwd>
#include <string>

#include "app/scenario/registry.hpp"

namespace robosmc::app {

/// Adds the paper's types to `registry`: plant siso_axis, controller ffotsmc_spo
/// (registration.cpp).
void register_wang2020(Registry& registry);

/// `robosmc reproduce wang2020` into `out_dir` (reproduce.cpp); returns an exit status.
int reproduce_wang2020(const std::string& out_dir, std::ostream& out, std::ostream& err);

/// Its section (0), the identified diagonal model (identification.cpp): runs `scenario`, writes
/// the excitation log to `out_dir`, prints the section; returns an exit status.
int reproduce_wang2020_identification(const std::string& scenario, const std::string& out_dir,
                                      std::ostream& out, std::ostream& err);

}  // namespace robosmc::app
