#pragma once
/// \file
/// The scenario keys of one plant or controller type as a table: each key's name, how it is read
/// into the type's parameter struct, its unit and rule. The same table reads a YAML node
/// (`read_keys`) and documents the type (`describe_keys`, printed by `robosmc list TYPE`), so a
/// default lives only in the parameter struct: a key absent from the file keeps the struct's value.
///
/// \code
///   const std::vector<Key<PdParams>> kPdKeys = {
///       joint_key("kp", &PdParams::kp, "N m/rad", "> 0"),
///       bool_key("gravity_compensation", &PdParams::gravity_compensation, "", "")};
///   PdParams p = PdParams::defaults(n);
///   read_keys(node, kPdKeys, p, n);
/// \endcode

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "app/scenario/yaml_node.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc::app {

/// One key as `robosmc list TYPE` prints it.
struct KeyDoc {
  std::string name;
  std::string value;       ///< the default, as YAML would spell it ("required" when there is none)
  std::string unit;        ///< empty for a dimensionless number or a word
  std::string rule;        ///< e.g. "> 0", "in (0.5, 1]", "one of exact, explicit_euler"
  bool per_joint = false;  ///< a list of one value per joint, or one number for every joint
};

template <typename P>
struct Key {
  std::string name;
  std::string unit;
  std::string rule;
  /// Reads the key from `node` into `p` (for `n` joints); absent: leaves `p`'s value.
  std::function<void(const YamlNode& node, P& p, Eigen::Index n)> read;
  /// `p`'s value of the key as text.
  std::function<std::string(const P& p)> show;
  bool per_joint = false;
};

/// A YAML spelling of a number (shortest round-trip form) and of a per-joint vector: one number
/// when every joint has the same value, else the list; an empty vector as `empty`.
std::string key_text(double v);
std::string key_text(const Vector& v, const std::string& empty);

/// A number; `nan` says what a NaN default means (e.g. "from the nominal model").
template <typename P>
Key<P> number_key(std::string name, double P::*member, std::string unit, std::string rule,
                  std::string nan = ".nan") {
  return {name, std::move(unit), std::move(rule),
          [name, member](const YamlNode& node, P& p, Eigen::Index) {
            p.*member = node.number(name, p.*member);
          },
          [member, nan](const P& p) { return std::isnan(p.*member) ? nan : key_text(p.*member); }};
}

/// A whole number stored as `T` (int, long, std::size_t); with `min`, one below it fails here
/// (for an unsigned `T`, before it could wrap).
template <typename P, typename T>
Key<P> integer_key(std::string name, T P::*member, std::string unit, std::string rule,
                   std::optional<long> min = std::nullopt) {
  return {name, std::move(unit), std::move(rule),
          [name, member, min](const YamlNode& node, P& p, Eigen::Index) {
            // in T's range, so that the cast cannot wrap (2^32 + 1 into an int)
            constexpr long lowest =
                std::is_signed_v<T> ? static_cast<long>(std::numeric_limits<T>::min()) : 0L;
            constexpr long highest = sizeof(T) < sizeof(long)
                                         ? static_cast<long>(std::numeric_limits<T>::max())
                                         : std::numeric_limits<long>::max();
            const long v = node.integer(name, static_cast<long>(p.*member), lowest, highest);
            if (min && v < *min) node.fail(name, "must be >= " + std::to_string(*min));
            p.*member = static_cast<T>(v);
          },
          [member](const P& p) { return std::to_string(p.*member); }};
}

template <typename P>
Key<P> string_key(std::string name, std::string P::*member, std::string rule) {
  return {name, "", std::move(rule),
          [name, member](const YamlNode& node, P& p, Eigen::Index) {
            p.*member = node.string(name, p.*member);
          },
          [member](const P& p) { return (p.*member).empty() ? std::string("\"\"") : p.*member; }};
}

template <typename P>
Key<P> bool_key(std::string name, bool P::*member, std::string rule) {
  return {name, "", std::move(rule),
          [name, member](const YamlNode& node, P& p, Eigen::Index) {
            p.*member = node.boolean(name, p.*member);
          },
          [member](const P& p) { return std::string(p.*member ? "true" : "false"); }};
}

/// A per-joint vector: a list of n numbers, or one number for every joint. `empty` says what an
/// empty default means (e.g. "none", "stand-in", "l/2").
template <typename P>
Key<P> joint_key(std::string name, Vector P::*member, std::string unit, std::string rule,
                 std::string empty = "none") {
  return {name,
          std::move(unit),
          std::move(rule),
          [name, member](const YamlNode& node, P& p, Eigen::Index n) {
            p.*member = node.vector(name, n, p.*member);
          },
          [member, empty](const P& p) { return key_text(p.*member, empty); },
          true};
}

/// A word naming one enumerator.
template <typename P, typename E>
Key<P> enum_key(std::string name, E P::*member, std::vector<std::pair<std::string_view, E>> words,
                std::string rule = "") {
  std::string known;
  for (std::size_t i = 0; i < words.size(); ++i)
    known += std::string(i ? ", " : "") + std::string(words[i].first);
  return {name, "", rule.empty() ? "one of " + known : rule + "; one of " + known,
          [name, member, words](const YamlNode& node, P& p, Eigen::Index) {
            p.*member = node.enumeration(name, p.*member, words);
          },
          [member, words](const P& p) {
            for (const auto& [word, value] : words)
              if (value == p.*member) return std::string(word);
            return std::string("?");
          }};
}

/// The same key, required: absent, it fails ("missing key"); its default shows as "required".
template <typename P>
Key<P> required(Key<P> key) {
  auto read = key.read;
  key.read = [name = key.name, read](const YamlNode& node, P& p, Eigen::Index n) {
    if (!node.has(name)) node.fail("", "missing key '" + name + "'");
    read(node, p, n);
  };
  key.show = [](const P&) { return std::string("required"); };
  return key;
}

/// Reads every key of `keys` present in `node` into `p`.
template <typename P>
void read_keys(const YamlNode& node, const std::vector<Key<P>>& keys, P& p, Eigen::Index n) {
  for (const Key<P>& k : keys) k.read(node, p, n);
}

/// The table with `defaults`' values.
template <typename P>
std::vector<KeyDoc> describe_keys(const std::vector<Key<P>>& keys, const P& defaults) {
  std::vector<KeyDoc> docs;
  for (const Key<P>& k : keys)
    docs.push_back({k.name, k.show(defaults), k.unit, k.rule, k.per_joint});
  return docs;
}

}  // namespace robosmc::app
