#pragma once
/// \file
/// Where robosmc's bundled data (scenarios/, robots/) is: the one lookup every command uses.
///
/// The first of these folders that holds `scenarios/`:
///  1. the install's data folder, found from the running executable: `<exe dir>/<bindir→datadir>/
///     robosmc` (e.g. /usr/local/bin/robosmc → /usr/local/share/robosmc), so a moved or copied
///     install keeps working;
///  2. the source tree the binary was built from (a build-tree binary, or tests);
///  3. `$ROBOSMC_DATA_DIR`, for a binary that is neither installed nor next to its sources.

#include <filesystem>
#include <string>

namespace robosmc::app {

/// The data folder (see the file comment); throws std::runtime_error naming every folder tried
/// when none holds scenarios/.
std::filesystem::path bundled_data_dir();

/// `bundled_data_dir() / relative`, e.g. bundled_path("scenarios/compare").
std::string bundled_path(const std::string& relative);

}  // namespace robosmc::app
