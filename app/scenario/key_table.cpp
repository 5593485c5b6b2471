#include "app/scenario/key_table.hpp"

#include <algorithm>
#include <iomanip>
#include <ostream>

namespace robosmc::app {

void print_key_table(std::ostream& out, const std::string& what, const std::string& description,
                     const std::vector<KeyDoc>& keys) {
  out << what << ": " << description << '\n';
  if (keys.empty()) {
    out << "  (no keys)\n";
    return;
  }
  std::size_t w_name = 3, w_value = 7, w_unit = 4;
  for (const auto& k : keys) {
    w_name = std::max(w_name, k.name.size());
    w_value = std::max(w_value, k.value.size());
    w_unit = std::max(w_unit, k.unit.size());
  }
  auto row = [&](const std::string& a, const std::string& b, const std::string& c,
                 const std::string& d) {
    out << "  " << std::left << std::setw(static_cast<int>(w_name + 2)) << a
        << std::setw(static_cast<int>(w_value + 2)) << b
        << std::setw(static_cast<int>(w_unit + 2)) << c << d << '\n';
  };
  row("key", "default", "unit", "rule");
  for (const auto& k : keys) row(k.name, k.value, k.unit.empty() ? "-" : k.unit, k.rule);
  if (std::any_of(keys.begin(), keys.end(), [](const KeyDoc& k) { return k.per_joint; }))
    out << "  (a per-joint value is a list with one number per joint, or one number for all)\n";
}

}  // namespace robosmc::app
