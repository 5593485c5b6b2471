#pragma once
/// \file
/// Error values for configuration and validation (never thrown from the real-time path).
///
/// A message names the value, the index and the rule, e.g.
/// `"kp[2] = -1 must be > 0"` or `"sample_time = 0 must be > 0"`.
///
/// The error policy, in three lines:
///  1. A function that can fail on its arguments returns a MaybeError (nodiscard) worded as above.
///  2. A real-time update() cannot fail that way: it returns a Status (core/status.hpp) instead.
///  3. Only constructors throw, as they cannot return (std::invalid_argument with validate()'s
///     message: call validate() first for the value), and MujocoModel::load (std::runtime_error).

#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "robosmc/core/types.hpp"

namespace robosmc {

struct Error {
  std::string message;
};

/// The result of a validation or configuration step: empty on success. A [[nodiscard]] type, so
/// every function returning one is: ignoring an error must be written out, `(void)f()`.
class [[nodiscard]] MaybeError : public std::optional<Error> {
 public:
  using std::optional<Error>::optional;
  MaybeError(std::optional<Error> error) : std::optional<Error>(std::move(error)) {}
};

/// A number as error messages print it (12 significant digits, no trailing zeros).
std::string format_number(double v);

/// Prefixes an error's message with a context such as "controller 'pd': ".
MaybeError with_context(MaybeError error, std::string_view context);

// ---- checks used by the parameter structs' validate() ------------------------------------------
// Each returns an Error whose message names `name`, the offending index and the rule.

MaybeError require_size(std::string_view name, const Vector& v, Eigen::Index n);
MaybeError require_finite(std::string_view name, const Vector& v);
MaybeError require_positive(std::string_view name, const Vector& v);      ///< every v[i] > 0
MaybeError require_nonnegative(std::string_view name, const Vector& v);   ///< every v[i] >= 0
MaybeError require_positive(std::string_view name, double v);
MaybeError require_nonnegative(std::string_view name, double v);
/// A limit: every v[i] > 0, +inf allowed (no limit); NaN is not.
MaybeError require_limit(std::string_view name, const Vector& v);
/// lo <(=) v[i] <(=) hi, with `lo_open`/`hi_open` choosing strict bounds; messages print
/// the interval as "(0.5, 1]".
MaybeError require_in(std::string_view name, const Vector& v, double lo, double hi, bool lo_open,
                      bool hi_open);
MaybeError require_in(std::string_view name, double v, double lo, double hi, bool lo_open,
                      bool hi_open);

/// Runs checks in order and returns the first failure: `first_error(require_x(..), require_y(..))`.
template <typename... E>
MaybeError first_error(E&&... errors) {
  MaybeError result;
  ((result = result ? result : std::forward<E>(errors)), ...);
  return result;
}

}  // namespace robosmc
