#pragma once
/// \file
/// The key table of one plant or controller type as `robosmc list TYPE` prints it (also the
/// docstrings of the Python package's controller classes, python/robosmc/__init__.py).

#include <iosfwd>
#include <string>
#include <vector>

#include "app/scenario/keys.hpp"

namespace robosmc::app {

/// The table `robosmc list TYPE` prints for one type, `what` being e.g. "controller pd": a line
/// "what: description", then a row per key (name, default, unit, rule) and, when a key is per
/// joint, a line saying how such a value is written. The Python package's docstrings print the same.
void print_key_table(std::ostream& out, const std::string& what, const std::string& description,
                     const std::vector<KeyDoc>& keys);

}  // namespace robosmc::app
