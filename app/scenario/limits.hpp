#pragma once
/// \file
/// What robosmc accepts as input, in one place (docs/scenarios.md, "Limits"): the sizes a
/// scenario may imply, checked when it is loaded, before anything is allocated or run; the size
/// of any file robosmc reads; the names that become file or folder names. A bad input fails with
/// one message that names the file, the key, the limit and how to raise it.

#include <cstddef>
#include <string>
#include <string_view>

#include "robosmc/core/error.hpp"

namespace robosmc::app {

/// The sizes one run of a scenario may have. A scenario raises them with its own key
/// `limits: {max_samples: N, ...}` (or `--set limits.max_samples=N`), each a whole number >= 1.
/// The defaults keep one run within about 0.5 GB of memory and minutes of one core.
struct Limits {
  long max_samples = 10'000'000;     ///< samples per run, duration / sample_time (the log's rows)
  long max_steps = 100'000'000;      ///< integrator steps per run, samples × substeps
  long max_delay = 100'000;          ///< [samples] sensors.delay and actuation_delay, each
  long max_log_values = 50'000'000;  ///< log rows × columns per run (8 bytes each in memory)
};

/// The largest file robosmc reads: a scenario, a campaign file, a summary.json read back. Fixed
/// (the largest bundled scenario is 13 kB; YAML takes about 100 times a file's size in memory).
inline constexpr std::size_t kMaxInputBytes = std::size_t{4} << 20;

/// The longest name that becomes a file or folder name (a scenario's `name`, a controller's).
inline constexpr std::size_t kMaxNameLength = 100;

/// The bytes of the file at `path`, of at most kMaxInputBytes (reading stops there, so a device
/// or a pipe that never ends is refused too). Throws ScenarioError "PATH: cannot open the WHAT"
/// or "PATH: the WHAT is larger than the limit of 4 MiB ...".
std::string read_input_file(const std::string& path, std::string_view what);

/// Whether `text` is UTF-8 (YAML's encoding, and the only one summary.json can carry): strict,
/// as JSON writers check it (no overlong form, no surrogate, nothing above U+10FFFF). The error
/// names the line and column of the first bad byte: "line 3, column 9: byte 0xFF is not UTF-8".
/// `yaml`: also none of the control characters YAML 1.2 refuses in a stream ("control character
/// U+001C is not allowed in YAML text").
MaybeError check_utf8(std::string_view text, bool yaml = false);

/// Whether `name` may name a file or folder: not empty, at most kMaxNameLength bytes, no '/',
/// '\\' or control character, not "." or "..". The error says the rule, e.g. "'a/b' must not
/// contain '/' (it names a folder)"; `names` is what it names ("a file", "a folder").
MaybeError check_file_name(const std::string& name, std::string_view names);

/// The end of a message about a size over its limit: "over the limit of 10000000
/// (limits.max_samples; raise it with the scenario key limits: {max_samples: N} or --set
/// limits.max_samples=N)"; `key` is the Limits member's name.
std::string over_the_limit(long limit, std::string_view key);

}  // namespace robosmc::app
