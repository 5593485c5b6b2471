#include "app/scenario/payload_keys.hpp"

namespace robosmc::app {

void read_payload_offset(const YamlNode& node, Eigen::Vector3d& offset) {
  node.accept("payload_offset");
  if (!node.has("payload_offset")) return;
  const Vector v = node.list("payload_offset");
  if (v.size() != 3)
    node.fail("payload_offset", "expected 3 numbers (x, y, z in the end-effector frame), got " +
                                    std::to_string(v.size()));
  offset = v;
}

void read_payload_inertia(const YamlNode& node, Eigen::Matrix3d& inertia) {
  node.accept("payload_inertia");
  if (!node.has("payload_inertia")) return;
  const Vector v = node.list("payload_inertia");
  if (v.size() == 1) {
    inertia = v[0] * Eigen::Matrix3d::Identity();
  } else if (v.size() == 3) {
    inertia = Eigen::Vector3d(v).asDiagonal();
  } else if (v.size() == 6) {
    inertia << v[0], v[3], v[4],  //
        v[3], v[1], v[5],         //
        v[4], v[5], v[2];
  } else {
    node.fail("payload_inertia",
              "expected 1, 3 (the diagonal) or 6 numbers (ixx iyy izz ixy ixz iyz), got " +
                  std::to_string(v.size()));
  }
}

std::string payload_offset_rule(PayloadFrame frame) {
  if (frame == PayloadFrame::planar)
    return "3 numbers: its centre in the frame at the tip of the last link (x along the link, z "
           "along the joint axes); y must be 0, z has no effect";
  return "3 numbers: its centre in the frame of ee_site (else of ee_body); the mass joins that "
         "body";
}

std::string payload_inertia_rule(PayloadFrame frame) {
  return std::string(
             "about its centre, in that frame: 1 number (times the identity), 3 (the "
             "diagonal) or 6 (ixx iyy izz ixy ixz iyz); 0 = a point mass") +
         (frame == PayloadFrame::planar ? "; only izz has an effect" : "");
}

std::string payload_offset_text(const Eigen::Vector3d& offset) {
  return "[" + key_text(offset.x()) + ", " + key_text(offset.y()) + ", " + key_text(offset.z()) +
         "]";
}

std::string payload_inertia_text(const Eigen::Matrix3d& inertia) {
  const Eigen::Vector3d d = inertia.diagonal();
  const bool diagonal = inertia.isDiagonal(0.0);
  if (diagonal && d.x() == d.y() && d.y() == d.z()) return key_text(d.x());
  if (diagonal) return key_text(Vector(d), "");
  return "[" + key_text(d.x()) + ", " + key_text(d.y()) + ", " + key_text(d.z()) + ", " +
         key_text(inertia(0, 1)) + ", " + key_text(inertia(0, 2)) + ", " + key_text(inertia(1, 2)) +
         "]";
}

}  // namespace robosmc::app
