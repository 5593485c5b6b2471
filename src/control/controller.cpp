#include "robosmc/control/controller.hpp"

namespace robosmc {

MaybeError InputGuards::validate(Eigen::Index dof) const {
  if (!(late_factor > 1.0))
    return Error{"late_factor = " + format_number(late_factor) + " must be > 1"};
  auto optional_size = [dof](std::string_view name, const Vector& v) -> MaybeError {
    if (v.size() == 0) return std::nullopt;
    return require_size(name, v, dof);
  };
  if (auto err = first_error(optional_size("q_min", q_min), optional_size("q_max", q_max),
                             optional_size("qdot_max", qdot_max)))
    return err;
  for (Eigen::Index i = 0; i < q_min.size(); ++i)
    if (std::isnan(q_min[i])) return Error{"q_min[" + std::to_string(i) + "] must not be NaN"};
  for (Eigen::Index i = 0; i < q_max.size(); ++i) {
    if (std::isnan(q_max[i])) return Error{"q_max[" + std::to_string(i) + "] must not be NaN"};
    if (q_min.size() && !(q_max[i] > q_min[i]))
      return Error{"q_max[" + std::to_string(i) + "] = " + format_number(q_max[i]) +
                   " must be > q_min[" + std::to_string(i) + "] = " + format_number(q_min[i])};
  }
  if (qdot_max.size())
    if (auto err = require_limit("qdot_max", qdot_max)) return err;
  return std::nullopt;
}

MaybeError Controller::set_guards(double h, const InputGuards& guards) {
  if (!configured()) return Error{"set_guards before configure"};
  if (!(h >= 0.0) || !std::isfinite(h))
    return Error{"sample period = " + format_number(h) + " must be >= 0 and finite"};
  if (auto err = guards.validate(dof())) return err;
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Index n = dof();
  // assigned in place: no allocation once sized
  q_min_.resize(n);
  q_max_.resize(n);
  qdot_max_.resize(n);
  if (guards.q_min.size()) q_min_ = guards.q_min; else q_min_.setConstant(-inf);
  if (guards.q_max.size()) q_max_ = guards.q_max; else q_max_.setConstant(inf);
  if (guards.qdot_max.size()) qdot_max_ = guards.qdot_max; else qdot_max_.setConstant(inf);
  period_ = h;
  late_factor_ = guards.late_factor;
  return std::nullopt;
}

}  // namespace robosmc
