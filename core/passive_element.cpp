#include "passive_element.hpp"

#include "joints.hpp"

namespace og {

std::array<double, 6> clinical_joint_angles(const std::array<double, kSegmentCount>& q) {
  std::array<double, 6> out{};
  for (Side side : {Side::kRight, Side::kLeft})
    for (JointKind joint : {JointKind::kAnkle, JointKind::kKnee, JointKind::kHip}) {
      const JointAngleSegments s = joint_angle_segments(joint, side);
      out[joint_index(joint, side)] = q[s.plus] - q[s.minus];
    }
  return out;
}

}  // namespace og
