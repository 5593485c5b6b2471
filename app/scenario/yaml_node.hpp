#pragma once
/// \file
/// A checked view of a YAML scenario node: typed reads with messages that name the file, the key
/// path and the line, scalars broadcast to per-joint vectors, and unknown keys reported as errors
/// (a typo in a gain must never be silently ignored).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc::app {

/// A bad scenario file or value: exit status 2 with this one message.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A value a `--set key=value` put into a scenario tree (apply_override); a message about it or
/// anything inside it names the assignment instead of a line of the file.
struct OverrideValue {
  std::string assignment;  ///< "key=value" as given
  YAML::Node value;        ///< the node in the tree
};

class YamlNode {
 public:
  /// `overrides`: the --set values in `node`'s tree, for the messages (none by default).
  YamlNode(YAML::Node node, std::string path, std::string file,
           std::shared_ptr<const std::vector<OverrideValue>> overrides = nullptr);

  const std::string& path() const noexcept { return path_; }
  const std::string& file() const noexcept { return file_; }
  const YAML::Node& raw() const noexcept { return node_; }
  bool is_map() const { return node_.IsMap(); }
  bool has(const std::string& key) const;

  /// The child at `key`; throws if missing.
  YamlNode child(const std::string& key) const;
  /// The elements of the sequence at `key` (empty if the key is absent and !required).
  std::vector<YamlNode> sequence(const std::string& key, bool required = true) const;
  std::vector<YamlNode> elements() const;

  double number(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  long integer(const std::string& key) const;
  long integer(const std::string& key, long fallback) const;
  /// A whole number in [min, max], e.g. one stored as an int (no wrap: 2^32 + 1 fails here).
  long integer(const std::string& key, long fallback, long min, long max) const;
  /// A whole number >= 0 read exactly (all 64 bits, e.g. a seed; integer() goes through double).
  std::uint64_t unsigned_integer(const std::string& key, std::uint64_t fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  /// A per-joint vector: a list of exactly n numbers, or one number used for every joint.
  Vector vector(const std::string& key, Eigen::Index n) const;
  Vector vector(const std::string& key, Eigen::Index n, const Vector& fallback) const;
  /// A list of numbers of any length (or one number).
  Vector list(const std::string& key) const;
  /// A list of lists of numbers, each of length n (e.g. via points).
  std::vector<Vector> rows(const std::string& key, Eigen::Index n) const;

  /// The enumerator named by the word at `key` (`fallback` when absent), `names` pairing each
  /// word with its enumerator; an unknown word fails naming the known ones.
  template <typename E>
  E enumeration(const std::string& key, E fallback,
                const std::vector<std::pair<std::string_view, E>>& names) const {
    if (!has(key)) {
      accept(key);
      return fallback;
    }
    const std::string word = string(key);
    std::vector<std::string_view> known;
    for (const auto& [name, value] : names) {
      if (word == name) return value;
      known.push_back(name);
    }
    fail_enumeration(key, word, known);
  }

  /// Throws if this map has keys that were never read (lists the known ones).
  void reject_unknown_keys() const;
  /// Marks a key as known without reading it (read elsewhere).
  void accept(const std::string& key) const;

  /// "file: line L: path.key: what" — for errors about a key of this node.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  /// Same, for a library validation error about this node's values.
  [[noreturn]] void fail(const Error& error) const;

 private:
  YAML::Node get(const std::string& key) const;  // throws when missing
  [[noreturn]] void fail_enumeration(const std::string& key, const std::string& word,
                                     const std::vector<std::string_view>& known) const;
  std::string where(const YAML::Node& n, const std::string& key) const;
  const OverrideValue* override_of(const YAML::Node& n) const;  // the --set that put n, or null
  YAML::Node node_;
  std::string path_;
  std::string file_;
  std::shared_ptr<std::set<std::string>> used_;
  std::shared_ptr<const std::vector<OverrideValue>> overrides_;
};

/// The number a YAML scalar spells (".inf" and "-.inf" included), or nullopt.
std::optional<double> number_of(const YAML::Node& node);

/// A file's text parsed as YAML whose top is a map. Throws ScenarioError "PATH: line L: not
/// valid YAML: …" or "PATH: expected a map of WHAT keys at the top" (WHAT: "scenario", …).
/// The text's UTF-8 is the caller's to check first (limits.hpp's check_utf8).
YAML::Node parse_yaml_map(const std::string& text, const std::string& path,
                          const std::string& what);

/// Applies a `--set key=value` override to a scenario tree. `key` is a dotted path; a segment
/// that addresses a list is an index or, for a list of maps, the `name` of an element
/// (`controllers.pd.kp=[50,50]`). `value` is parsed as YAML. Returns the value as placed in the
/// tree.
OverrideValue apply_override(YAML::Node& root, const std::string& assignment,
                             const std::string& file);

}  // namespace robosmc::app
