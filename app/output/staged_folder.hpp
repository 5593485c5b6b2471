#pragma once
/// \file
/// Output folders written whole or not at all (docs/scenarios.md, "Output folders"). A command
/// writes into a staging folder beside its target and renames it into place when everything is
/// written; on bad input or failure the staging folder goes and the target is as it was.
///
/// The target (`--out DIR`, or `out/<scenario name>/`) must be absent, an empty folder, or a
/// folder robosmc wrote before: one holding the marker file `.robosmc`, which every staged folder
/// gets. Such a folder is replaced whole, so no file of an earlier run stays beside new results.

#include <string>

namespace robosmc::app {

/// The marker file in every output folder robosmc writes (its content says what it is).
inline constexpr const char* kOutputMarker = ".robosmc";

/// Throws ScenarioError (bad input: exit 2) unless `dir` may receive a new output folder: absent,
/// an empty folder, or one holding kOutputMarker. Not the file system's root. Creates nothing.
void check_output_target(const std::string& dir);

class StagedFolder {
 public:
  /// Checks `target` (check_output_target), creates its parent folders and the staging folder
  /// `.<name>.partial-<pid>-<n>` beside it, with the marker. Throws ScenarioError (exit 2) when
  /// any of it fails, e.g. an --out that cannot be written, before anything is simulated.
  explicit StagedFolder(std::string target);
  /// Removes the staging folder unless commit() moved it into place.
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// The folder to write into (the staging folder until commit()).
  const std::string& path() const noexcept { return staging_; }
  /// The folder as the user named it.
  const std::string& target() const noexcept { return target_; }

  /// Moves the staging folder into place, replacing the target's earlier content, if any.
  /// Throws ScenarioError if the target has meanwhile become a folder robosmc may not replace,
  /// std::runtime_error if a rename fails.
  void commit();

 private:
  std::string target_;    // as given
  std::string absolute_;  // the target, absolute and normal
  std::string staging_;
  bool committed_ = false;
};

}  // namespace robosmc::app
