#include "robosmc/core/error.hpp"

#include <cmath>
#include <sstream>

namespace robosmc {
namespace {

std::string element(std::string_view name, Eigen::Index i) {
  std::ostringstream os;
  os << name << '[' << i << ']';
  return os.str();
}

std::string interval(double lo, double hi, bool lo_open, bool hi_open) {
  std::ostringstream os;
  os.precision(12);
  os << (lo_open ? '(' : '[') << lo << ", " << hi << (hi_open ? ')' : ']');
  return os.str();
}

bool inside(double v, double lo, double hi, bool lo_open, bool hi_open) {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

}  // namespace

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

MaybeError with_context(MaybeError error, std::string_view context) {
  if (error) error->message = std::string(context) + error->message;
  return error;
}

MaybeError require_size(std::string_view name, const Vector& v, Eigen::Index n) {
  if (v.size() == n) return std::nullopt;
  return Error{std::string(name) + " has " + std::to_string(v.size()) + " values, expected " +
               std::to_string(n)};
}

MaybeError require_finite(std::string_view name, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return Error{element(name, i) + " = " + format_number(v[i]) + " must be finite"};
  return std::nullopt;
}

MaybeError require_positive(std::string_view name, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(v[i] > 0.0) || !std::isfinite(v[i]))
      return Error{element(name, i) + " = " + format_number(v[i]) + " must be > 0 and finite"};
  return std::nullopt;
}

MaybeError require_nonnegative(std::string_view name, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(v[i] >= 0.0) || !std::isfinite(v[i]))
      return Error{element(name, i) + " = " + format_number(v[i]) + " must be >= 0 and finite"};
  return std::nullopt;
}

MaybeError require_positive(std::string_view name, double v) {
  if (v > 0.0 && std::isfinite(v)) return std::nullopt;
  return Error{std::string(name) + " = " + format_number(v) + " must be > 0 and finite"};
}

MaybeError require_nonnegative(std::string_view name, double v) {
  if (v >= 0.0 && std::isfinite(v)) return std::nullopt;
  return Error{std::string(name) + " = " + format_number(v) + " must be >= 0 and finite"};
}

MaybeError require_limit(std::string_view name, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(v[i] > 0.0))
      return Error{element(name, i) + " = " + format_number(v[i]) +
                   " must be > 0 (+inf for no limit)"};
  return std::nullopt;
}

MaybeError require_in(std::string_view name, const Vector& v, double lo, double hi, bool lo_open,
                      bool hi_open) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!inside(v[i], lo, hi, lo_open, hi_open))
      return Error{element(name, i) + " = " + format_number(v[i]) + " must be in " +
                   interval(lo, hi, lo_open, hi_open)};
  return std::nullopt;
}

MaybeError require_in(std::string_view name, double v, double lo, double hi, bool lo_open,
                      bool hi_open) {
  if (inside(v, lo, hi, lo_open, hi_open)) return std::nullopt;
  return Error{std::string(name) + " = " + format_number(v) + " must be in " +
               interval(lo, hi, lo_open, hi_open)};
}

}  // namespace robosmc
