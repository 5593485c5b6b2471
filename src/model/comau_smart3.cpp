#include "robosmc/model/comau_smart3.hpp"

#include <cmath>

namespace robosmc {

PlanarArmParams comau_smart3_params(const ComauSmart3Params& p) {
  PlanarArmParams arm;
  arm.lengths = p.lengths;
  arm.masses = p.masses;
  arm.armature = p.armature;
  arm.viscous_friction = p.viscous_friction;
  arm.coulomb_friction = p.coulomb_friction;
  arm.gravity = p.gravity;
  arm.payload = p.payload;
  // arm frame x' = y, y' = −x: the paper's −y (down) is −x'
  arm.gravity_direction = Eigen::Vector2d(-1.0, 0.0);
  arm.model_name = "comau_smart3";
  return arm;
}

Eigen::Vector3d comau_smart3_pose(const Vector& lengths, const Vector& q) noexcept {
  // Ferrara 2015, eq. (29)
  const double q12 = q[0] + q[1];
  const double phi = q12 + q[2];
  return {-lengths[0] * std::sin(q[0]) - lengths[1] * std::sin(q12) - lengths[2] * std::sin(phi),
          lengths[0] * std::cos(q[0]) + lengths[1] * std::cos(q12) + lengths[2] * std::cos(phi),
          phi};
}

}  // namespace robosmc
