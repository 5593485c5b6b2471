#pragma once
/// \file
/// Wang 2020's Table 2 as the reproduction's sections read it: the five presets in the paper's
/// order, its rows (joints 1–7 in degrees, the end effector's X, Y, Z in mm) and the paper's
/// values; shared by reproduce.cpp and beyond_the_paper.cpp.

#include <string>
#include <vector>

#include "app/papers/ensemble.hpp"

namespace robosmc::app::wang2020 {

inline constexpr double kPi = 3.14159265358979323846;

/// The presets in the paper's order (FFOTSMCSPO best, SMCSPO worst) and their short names.
inline const std::vector<std::string> kOrder = {"FFOTSMCSPO", "FOTSMCSPO", "TSMCSPO", "FOSMCSPO",
                                                "SMCSPO"};
inline const char* const kShort[5] = {"FFOT", "FOT", "TSMC", "FOSMC", "SMC"};
inline const char* const kRowNames[10] = {"1", "2", "3", "4", "5", "6", "7",
                                          "X-axis", "Y-axis", "Z-axis"};

/// Wang 2020, Table 2: MAE, joints in degrees, X/Y/Z in mm, columns in kOrder.
inline const double kTable2[10][5] = {
    {0.02211, 0.02430, 0.02697, 0.04297, 0.04837}, {0.01668, 0.02025, 0.02178, 0.04141, 0.04412},
    {0.02347, 0.02650, 0.02838, 0.05033, 0.05427}, {0.03689, 0.04238, 0.04600, 0.08465, 0.09360},
    {0.06975, 0.07661, 0.08230, 0.11177, 0.12822}, {0.04323, 0.04652, 0.04934, 0.08188, 0.08902},
    {0.03573, 0.03634, 0.04380, 0.05619, 0.06348}, {0.14354, 0.16122, 0.17215, 0.26177, 0.29921},
    {0.31273, 0.36022, 0.39767, 0.77066, 0.86858}, {0.26544, 0.31577, 0.34160, 0.60392, 0.66034}};

/// Table 2 row `row` (0–9) of the presets kOrder[c] + `suffix` per run of `e`, in run order:
/// values[c][run] (deg / mm; NaN where a run failed).
inline std::vector<std::vector<double>> row_values(const Ensemble& e, int row,
                                                   const std::string& suffix = "") {
  std::vector<std::vector<double>> v;
  for (const auto& c : kOrder)
    v.push_back(row < 7 ? e.values(c + suffix, "mae", row + 1, 180.0 / kPi)
                        : e.values(c + suffix, "mae_task", row - 6, 1e3));
  return v;
}

}  // namespace robosmc::app::wang2020
