#include "app/scenario/keys.hpp"

#include <charconv>
#include <cmath>

namespace robosmc::app {

std::string key_text(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  if (std::isnan(v)) return ".nan";
  char buffer[32];  // the shortest spelling that reads back as v
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

std::string key_text(const Vector& v, const std::string& empty) {
  if (v.size() == 0) return empty;
  if ((v.array() == v[0]).all()) return key_text(v[0]);
  std::string text = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) text += (i ? ", " : "") + key_text(v[i]);
  return text + "]";
}

}  // namespace robosmc::app
