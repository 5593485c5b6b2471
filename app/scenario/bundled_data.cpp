#include "app/scenario/bundled_data.hpp"

#include <cstdlib>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace robosmc::app {
namespace fs = std::filesystem;

namespace {

// the install's data folder relative to the running executable (empty when it cannot be read)
fs::path installed_data_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  return (exe.parent_path() / ROBOSMC_BIN_TO_DATA_DIR / "robosmc").lexically_normal();
}

}  // namespace

fs::path bundled_data_dir() {
  std::vector<fs::path> candidates{installed_data_dir(), fs::path(ROBOSMC_SOURCE_DIR)};
  if (const char* env = std::getenv("ROBOSMC_DATA_DIR"); env && *env) candidates.emplace_back(env);
  std::string tried;
  for (const fs::path& dir : candidates) {
    if (dir.empty()) continue;
    std::error_code ec;
    if (fs::is_directory(dir / "scenarios", ec)) return dir;
    tried += (tried.empty() ? "" : ", ") + dir.string();
  }
  throw std::runtime_error(
      "cannot find robosmc's bundled scenarios (no scenarios/ in " + tried +
      "; set ROBOSMC_DATA_DIR to the folder that holds scenarios/ and robots/)");
}

std::string bundled_path(const std::string& relative) {
  return (bundled_data_dir() / relative).string();
}

}  // namespace robosmc::app
