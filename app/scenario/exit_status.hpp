#pragma once
/// \file
/// The exit statuses of every robosmc command (DESIGN.md's command-line contract). Every room
/// returns them, so they live in the lowest one.

namespace robosmc::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   ///< a run failed (e.g. a controller diverged in a check)
inline constexpr int kExitBadInput = 2;  ///< bad scenario file, value or argument

}  // namespace robosmc::app
