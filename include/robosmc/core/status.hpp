#pragma once
/// \file
/// The one status every real-time update() in robosmc reports (see DESIGN.md's real-time
/// contract): controllers return it from Controller::update(); observers and differentiators
/// return it from their update() and keep it in status(); fractional operators keep it in
/// status() after each update(). The values are ordered by severity, so the worst of several is
/// std::max of them.
///
/// Which kinds report which value:
///
/// | value                  | controller | SPO | differentiator | fractional operator |
/// |------------------------|:----------:|:---:|:--------------:|:-------------------:|
/// | ok                     |     x      |  x  |       x        |          x          |
/// | outside_layer          |            |  x  |                |                     |
/// | saturated              |     x      |     |                |                     |
/// | late_sample            |     x      |     |                |                     |
/// | beyond_memory          |            |     |                |          x          |
/// | lipschitz_invalid      |            |     |       x        |                     |
/// | input_out_of_range     |     x      |     |                |                     |
/// | input_not_finite       |     x      |  x  |       x        |          x          |
/// | output_not_finite      |     x      |  x  |       x        |          x          |
/// | sample_time_repeated   |     x      |     |                |                     |
/// | sample_time_backwards  |     x      |     |                |                     |
/// | sample_time_not_finite |     x      |     |                |                     |
/// | size_mismatch          |     x      |     |       x        |                     |
/// | not_configured         |     x      |  x  |       x        |          x          |

#include <cstdint>
#include <string_view>

namespace robosmc {

/// What the last update() did. Ordered by severity (ok is the least severe).
enum class Status : std::uint8_t {
  ok = 0,             ///< the sample was processed normally
  outside_layer,      ///< observer: |x̃1| >= ε0 at the sample, so the estimate is switching, not
                      ///< tracking (the state is finite and advanced normally)
  saturated,          ///< controller: it clipped its own command to a limit it knows
  late_sample,        ///< controller: t − t_last exceeded late_factor times the expected sample
                      ///< period (Controller::set_sample_period); the command is computed as usual
  beyond_memory,      ///< fractional operator: the history is longer than the operator was sized
                      ///< for; the value is still finite and computed without allocation, but no
                      ///< longer the exact full-memory sum (see each operator for what it becomes)
  lipschitz_invalid,  ///< differentiator: the per-step L was <= 0 or infinite; the configured L
                      ///< was used
  input_out_of_range, ///< controller: a measured q or q̇ lies outside the plausibility bounds
                      ///< given to Controller::set_input_bounds (a sensor glitch, not a joint
                      ///< limit); the last finite command is held and the law is not advanced
  input_not_finite,   ///< a measurement, reference or sample was NaN/inf. Controller: the last
                      ///< finite command is held. Observer, differentiator: the state is held.
                      ///< Fractional operator: the last finite sample is used in its place
  output_not_finite,  ///< the computation produced NaN/inf. Controller: the law did, the last
                      ///< finite command is held. Observer, differentiator: the step overflowed,
                      ///< the last finite state is held. Fractional operator: the sum overflowed,
                      ///< the last finite value is held
  sample_time_repeated,   ///< controller: t equals the previous sample's t (dt = 0); the last
                          ///< command is held and the law is not advanced
  sample_time_backwards,  ///< controller: t is before the previous sample's t (dt < 0); held
                          ///< likewise, until t passes the last accepted sample time
  sample_time_not_finite, ///< controller: t is NaN/inf; held likewise
  size_mismatch,      ///< a vector argument's size is not dof(): nothing is read from the inputs.
                      ///< Controller: a tau of size dof() is held at the last finite command,
                      ///< another size is left untouched. Differentiators: the state is held
  not_configured,     ///< update() before a successful configure(): the output is zero (a
                      ///< controller's tau of size dof(); an estimator's estimates) and nothing
                      ///< else happens
};

/// Number of Status values (for tables and tests).
inline constexpr int kStatusCount = static_cast<int>(Status::not_configured) + 1;

/// The value's name as written above, e.g. "input_not_finite".
constexpr std::string_view to_string(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::outside_layer: return "outside_layer";
    case Status::saturated: return "saturated";
    case Status::late_sample: return "late_sample";
    case Status::beyond_memory: return "beyond_memory";
    case Status::lipschitz_invalid: return "lipschitz_invalid";
    case Status::input_out_of_range: return "input_out_of_range";
    case Status::input_not_finite: return "input_not_finite";
    case Status::output_not_finite: return "output_not_finite";
    case Status::sample_time_repeated: return "sample_time_repeated";
    case Status::sample_time_backwards: return "sample_time_backwards";
    case Status::sample_time_not_finite: return "sample_time_not_finite";
    case Status::size_mismatch: return "size_mismatch";
    case Status::not_configured: return "not_configured";
  }
  return "unknown";
}

/// The more severe of two statuses.
constexpr Status worst(Status a, Status b) noexcept { return a < b ? b : a; }

}  // namespace robosmc
