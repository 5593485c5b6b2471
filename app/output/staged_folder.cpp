#include "app/output/staged_folder.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "app/scenario/yaml_node.hpp"  // ScenarioError
#include "robosmc/version.hpp"

namespace robosmc::app {
namespace {

namespace fs = std::filesystem;

// the target as an absolute normal path without a trailing '/' ("" for the root)
fs::path absolute_target(const std::string& dir) {
  if (dir.empty()) throw ScenarioError("output folder: expected a folder name, got \"\"");
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir), ec);
  if (ec) throw ScenarioError("output folder " + dir + ": " + ec.message());
  if (!p.has_filename()) p = p.parent_path();
  if (p == p.root_path())
    throw ScenarioError("output folder " + dir +
                        ": is the root folder; name a new or an empty folder");
  return p;
}

void check_absolute(const fs::path& p, const std::string& dir) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!fs::exists(st)) return;
  if (!fs::is_directory(fs::status(p, ec)))
    throw ScenarioError("output folder " + dir + ": exists and is not a folder");
  if (fs::is_empty(p, ec) && !ec) return;
  if (fs::exists(p / kOutputMarker, ec)) return;
  throw ScenarioError("output folder " + dir + ": is not empty and was not written by robosmc " +
                      "(no " + kOutputMarker + " file in it); name a new or an empty folder (one " +
                      "written by a robosmc older than the marker: remove it once)");
}

}  // namespace

void check_output_target(const std::string& dir) { check_absolute(absolute_target(dir), dir); }

StagedFolder::StagedFolder(std::string target) : target_(std::move(target)) {
  const fs::path abs = absolute_target(target_);
  check_absolute(abs, target_);
  absolute_ = abs.string();
  std::error_code ec;
  fs::create_directories(abs.parent_path(), ec);
  if (ec)
    throw ScenarioError("output folder " + target_ + ": cannot create " +
                        abs.parent_path().string() + ": " + ec.message());
  // one name per process and folder: threads of one process stage folders at once
  static std::atomic<unsigned> count{0};
  const fs::path staging = abs.parent_path() / ("." + abs.filename().string() + ".partial-" +
                                                std::to_string(getpid()) + "-" +
                                                std::to_string(count++));
  if (!fs::create_directory(staging, ec) || ec)
    throw ScenarioError("output folder " + target_ + ": cannot write in " +
                        abs.parent_path().string() + ": " +
                        (ec ? ec.message() : std::string("the staging folder exists")));
  staging_ = staging.string();
  std::ofstream marker(staging / kOutputMarker);
  marker << "robosmc " << kVersion << " wrote this folder; robosmc replaces it whole when it "
         << "writes here again\n";
  if (!marker.flush()) {
    fs::remove_all(staging, ec);
    throw ScenarioError("output folder " + target_ + ": cannot write in " + staging_);
  }
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedFolder::commit() {
  const fs::path abs(absolute_);
  check_absolute(abs, target_);  // it may have changed while the runs ran
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(abs, ec))) {
    fs::rename(staging_, abs);  // throws filesystem_error
  } else {
    // the earlier content aside, the new in place, the earlier removed
    const fs::path old = fs::path(staging_).string() + ".old";
    fs::rename(abs, old);
    fs::rename(staging_, abs, ec);
    if (ec) {
      fs::rename(old, abs, ec);
      throw std::runtime_error("cannot move " + staging_ + " to " + absolute_);
    }
    fs::remove_all(old, ec);
  }
  committed_ = true;
  staging_ = target_;
}

}  // namespace robosmc::app
