#pragma once
/// \file
/// Replay files (`<controller>.replay`, docs/replay.md): what one controller saw and did at every
/// update of one run, with what it takes to build the same controller again (the scenario's YAML
/// text and the --set overrides). Written by `robosmc run --record` and by a campaign's failed
/// runs; read by `robosmc replay`.
///
/// Format, version 1 (every number in the writing machine's byte order, which the endianness
/// marker states; a reader on a machine of the other order refuses the file):
///
///   magic        8 bytes  "RSMCRPL\0"
///   version      u32      1
///   endianness   u32      0x01020304
///   header       path (str), YAML text (str), its sha256 (str, 64 hex digits), overrides
///                (u32 count, then each a str), controller name (str), type (str), dof (u32),
///                sample time h (f64) [s], initial q and q̇ (dof f64 each), signal names (u32
///                count, then each a str); a str is a u32 byte count and the bytes
///   samples      u64 count, then per sample: t [s], measured q, q̇, reference q, q̇, q̈, q⃛, and
///                the command tau the controller wrote (each dof f64), then its Status (u8):
///                8 (1 + 7 dof) + 1 bytes
///
/// Limits (checked before anything is allocated; every size also against the bytes left):
/// file at most kMaxReplayBytes, YAML text at most kMaxInputBytes, any other string at most
/// 4096 bytes, at most 1024 overrides and 4096 signal names, dof in 1..kMaxReplayDof, and the
/// samples exactly fill the rest of the file.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "robosmc/sim/simulator.hpp"

namespace robosmc::app {

inline constexpr char kReplayMagic[8] = {'R', 'S', 'M', 'C', 'R', 'P', 'L', '\0'};
inline constexpr std::uint32_t kReplayVersion = 1;
inline constexpr std::uint32_t kReplayEndianness = 0x01020304;
inline constexpr std::uint64_t kMaxReplayBytes = std::uint64_t{1} << 30;  ///< 1 GiB
inline constexpr std::uint32_t kMaxReplayDof = 1000;
inline constexpr std::uint32_t kMaxReplayString = 4096;
inline constexpr std::uint32_t kMaxReplayOverrides = 1024;
inline constexpr std::uint32_t kMaxReplaySignals = 4096;

/// What a replay file says about its run.
struct ReplayHeader {
  std::string scenario_path;  ///< the scenario as it was named (anchors relative paths)
  std::string scenario_text;  ///< the YAML text the run was built from
  std::string scenario_sha256;
  std::vector<std::string> overrides;  ///< the --set assignments applied to the text
  std::string controller;              ///< its name in the scenario
  std::string type;                    ///< its type, e.g. "ffotsmc_spo"
  std::uint32_t dof = 0;
  double sample_time = 0.0;  ///< [s]
  Vector q0, qdot0;          ///< the state the controller was reset with
  std::vector<std::string> signal_names;
};

/// One recorded update.
struct ReplaySample {
  double t = 0.0;
  JointState measured;
  Reference reference;
  Vector tau;
  Status status = Status::ok;
};

/// Bytes of one sample of `dof` joints.
constexpr std::uint64_t replay_sample_bytes(std::uint64_t dof) noexcept { return 8 * (1 + 7 * dof) + 1; }

/// The header's bytes, as the file holds them after the endianness marker.
std::string encode_replay_header(const ReplayHeader& header);

/// Records every update of a run (Simulator::UpdateObserver) into a buffer sized in begin(), so
/// on_update() only copies bytes.
class ReplayRecorder final : public Simulator::UpdateObserver {
 public:
  explicit ReplayRecorder(ReplayHeader header) : header_(std::move(header)) {}
  /// Sizes the buffer; throws ScenarioError when the file would be over kMaxReplayBytes.
  void begin(const Controller& controller, Eigen::Index samples) override;
  void on_update(const ControlInput& in, const Vector& tau, Status status) noexcept override;
  std::uint64_t samples() const noexcept { return samples_; }
  /// The whole file's bytes.
  std::string file_bytes() const;

 private:
  ReplayHeader header_;
  std::vector<char> body_;
  std::size_t used_ = 0;
  std::uint64_t samples_ = 0;
};

/// A replay file read whole and checked: the header and the samples' bytes.
class ReplayFile {
 public:
  /// Checks `bytes` (the file's content; `name` names it in messages) and parses its header.
  /// Throws ScenarioError "NAME: what is wrong" (bad input: exit 2).
  ReplayFile(std::string bytes, std::string name);
  /// Reads the file at `path` (at most kMaxReplayBytes) and checks it.
  static ReplayFile read(const std::string& path);

  const ReplayHeader& header() const noexcept { return header_; }
  std::uint64_t samples() const noexcept { return samples_; }
  /// Sample `k` (< samples()) into `out`, whose vectors are sized dof().
  void sample(std::uint64_t k, ReplaySample& out) const;
  /// A sample with every vector sized dof().
  ReplaySample make_sample() const;

 private:
  std::string bytes_;
  ReplayHeader header_;
  std::size_t body_ = 0;  // offset of sample 0
  std::uint64_t samples_ = 0;
};

}  // namespace robosmc::app
