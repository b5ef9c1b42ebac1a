#pragma once
// The six clinical joints, in the order every per-joint array uses.
#include <array>

#include "chain.hpp"
#include "gait_cycle.hpp"

namespace og {

inline constexpr int kJointCount = 6;
inline constexpr std::array<const char*, kJointCount> kJointNames = {"ankle_r", "knee_r", "hip_r",
                                                                     "ankle_l", "knee_l", "hip_l"};
// The index of a joint in kJointNames order (-1 for the ground pivot). Inline: the dynamics
// passes map every link's moment through it per sample.
constexpr int joint_index(JointKind kind, Side side) {
  const int base = side == Side::kRight ? 0 : 3;
  switch (kind) {
    case JointKind::kAnkle:
      return base;
    case JointKind::kKnee:
      return base + 1;
    case JointKind::kHip:
      return base + 2;
    case JointKind::kGround:
      break;
  }
  return -1;
}

// Chain-order joint torques as clinical moments: out(clinical index) = clinical_sign * M_j for
// every link whose root-side joint is a muscle joint; joints the chain lacks (paper6's root
// ankle) are left untouched. out(i) returns a reference to the clinical slot i.
template <class Out>
void clinical_moments(const Chain& chain, const VecN& chain_moments, Out&& out) {
  for (int j = 0; j < chain.size(); ++j) {
    const Link& L = chain.links[j];
    if (L.joint != JointKind::kGround)
      out(joint_index(L.joint, L.joint_side)) = L.clinical_sign * chain_moments[j];
  }
}

// The inverse: clinical moments (kJointNames order) as chain-order torques, 0 at the ground pivot.
inline VecN chain_moments(const Chain& chain, const std::array<double, kJointCount>& clinical) {
  VecN M = VecN::Zero(chain.size());
  for (int j = 0; j < chain.size(); ++j) {
    const Link& L = chain.links[j];
    if (L.joint != JointKind::kGround)
      M[j] = L.clinical_sign * clinical[joint_index(L.joint, L.joint_side)];
  }
  return M;
}

}  // namespace og
