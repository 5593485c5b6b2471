#pragma once
/// \file
/// The payload keys of a robot model with an end effector (`mujoco`, `planar_arm`,
/// `comau_smart3`): `payload_mass`, `payload_offset`, `payload_inertia`, read into a Payload
/// (robosmc/model/payload.hpp). Flat keys rather than a `payload:` map: each is one row of the
/// type's key table, and a campaign or `--set` can set `plant.payload_mass` on a scenario that
/// does not name a payload (an edit creates a missing last key, not a missing map). The same keys
/// work in a controller's `model:`, so the plant can carry a payload its controller does not know.
///
/// \code
///   const std::vector<Key<PlanarArmParams>> keys = {
///       ..., payload_mass_key(&PlanarArmParams::payload),
///       payload_offset_key(&PlanarArmParams::payload, PayloadFrame::planar), ...};
/// \endcode

#include <string>
#include <vector>

#include "app/scenario/keys.hpp"
#include "robosmc/model/payload.hpp"

namespace robosmc::app {

/// `payload_offset`: exactly 3 numbers [m]; absent: leaves `offset`.
void read_payload_offset(const YamlNode& node, Eigen::Vector3d& offset);
/// `payload_inertia`: 1 number (that times the identity), 3 (the diagonal) or 6 (ixx, iyy, izz,
/// ixy, ixz, iyz, MuJoCo's `fullinertia` order) [kg·m²]; absent: leaves `inertia`.
void read_payload_inertia(const YamlNode& node, Eigen::Matrix3d& inertia);
std::string payload_offset_text(const Eigen::Vector3d& offset);
std::string payload_inertia_text(const Eigen::Matrix3d& inertia);

/// Which end-effector frame the rules printed by `robosmc list` describe.
enum class PayloadFrame {
  mujoco,  ///< the frame of `ee_site`, else of `ee_body`
  planar   ///< the tip of a planar arm's last link
};
std::string payload_offset_rule(PayloadFrame frame);
std::string payload_inertia_rule(PayloadFrame frame);

/// The three keys, each reading into the Payload `p.*member`.
template <typename P>
Key<P> payload_mass_key(Payload P::*member) {
  return {"payload_mass", "kg",
          ">= 0, a rigid body fixed to the end effector (0 = none: the model unchanged)",
          [member](const YamlNode& node, P& p, Eigen::Index) {
            (p.*member).mass = node.number("payload_mass", (p.*member).mass);
          },
          [member](const P& p) { return key_text((p.*member).mass); }};
}

template <typename P>
Key<P> payload_offset_key(Payload P::*member, PayloadFrame frame) {
  return {"payload_offset", "m", payload_offset_rule(frame),
          [member](const YamlNode& node, P& p, Eigen::Index) {
            read_payload_offset(node, (p.*member).offset);
          },
          [member](const P& p) { return payload_offset_text((p.*member).offset); }};
}

template <typename P>
Key<P> payload_inertia_key(Payload P::*member, PayloadFrame frame) {
  return {"payload_inertia", "kg m^2", payload_inertia_rule(frame),
          [member](const YamlNode& node, P& p, Eigen::Index) {
            read_payload_inertia(node, (p.*member).inertia);
          },
          [member](const P& p) { return payload_inertia_text((p.*member).inertia); }};
}

}  // namespace robosmc::app
