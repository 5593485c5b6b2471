// The SISO axis of Wang 2020, §4.1, eq. (36).
#include "robosmc/model/siso_axis.hpp"

#include <stdexcept>
#include <string>

namespace robosmc {

MaybeError SisoAxisParams::validate() const {
  if (auto err = first_error(require_positive("mass", mass), require_nonnegative("damping", damping)))
    return err;
  if (!(torque_limit > 0.0))
    return Error{"torque_limit = " + format_number(torque_limit) +
                 " must be > 0 (+inf for no limit)"};
  return std::nullopt;
}

SisoAxis::SisoAxis(const SisoAxisParams& params) : params_(params) {
  if (auto err = params.validate()) throw std::invalid_argument(err->message);
  init_dof(1);
  // validate() has checked what the setters check
  MaybeError err = set_friction(Vector::Constant(1, params.damping), Vector::Zero(1));
  if (!err) err = set_torque_limit(Vector::Constant(1, params.torque_limit));
  if (err) throw std::invalid_argument(err->message);
}

std::unique_ptr<RobotModel> SisoAxis::clone() const { return std::make_unique<SisoAxis>(params_); }

}  // namespace robosmc
