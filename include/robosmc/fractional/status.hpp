#pragma once
/// \file
/// The status every fractional operator's update() leaves behind (see DESIGN.md's real-time
/// contract): read it with `status()` after each sample, or the counters for a whole run.

#include <cstdint>
#include <string_view>

namespace robosmc {

/// What the last update() of a fractional operator did. Ordered by severity.
enum class FractionalStatus : std::uint8_t {
  ok = 0,
  beyond_memory,      ///< the history is longer than the operator was sized for: the value is
                      ///< still finite and computed without allocation, but no longer the exact
                      ///< full-memory sum (see each operator for what it becomes)
  input_not_finite,   ///< the sample was NaN/inf: the last finite sample was used in its place
  output_not_finite,  ///< the sum overflowed: the last finite value is held
  not_configured,     ///< update() before a successful configure(): the value is 0
};

constexpr std::string_view to_string(FractionalStatus s) noexcept {
  switch (s) {
    case FractionalStatus::ok: return "ok";
    case FractionalStatus::beyond_memory: return "beyond_memory";
    case FractionalStatus::input_not_finite: return "input_not_finite";
    case FractionalStatus::output_not_finite: return "output_not_finite";
    case FractionalStatus::not_configured: return "not_configured";
  }
  return "unknown";
}

}  // namespace robosmc
