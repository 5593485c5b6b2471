#pragma once
/// \file
/// `robosmc bench`'s fractional section: one update of a 7-DOF law's fractional operator (D^0.7 on
/// seven channels at 2 ms after 18,750 samples) by full-memory GL, the 50-term window, seven
/// SoeOperators and one SoeBank per SIMD kernel. Targets: full memory / bank >= 200, bank / window
/// <= 1.5.

#include <nlohmann/json.hpp>

namespace robosmc::app {

/// The section's figures (ns per update, the ratios, the targets); `quick`: short batches.
/// Throws std::runtime_error if an operator cannot be configured.
nlohmann::json measure_fractional_operator(bool quick);

}  // namespace robosmc::app
