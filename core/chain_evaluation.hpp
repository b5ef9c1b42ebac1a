#pragma once
// The chain a kinematic sample needs (root foot, pivot) and its equations of motion at that
// sample. With measured hip paths the root is not pinned: it accelerates so that the root leg's
// hip follows its path, which enters the EOM as the effective gravity g - a_root (chain.hpp).
#include <vector>

#include "chain_stretch.hpp"
#include "gait_kinematics.hpp"
#include "model.hpp"

namespace og {

// One sample on one chain: its kinematics and EOM (ChainState, every pass), the prescribed motion
// and the links' absolute accelerations.
struct ChainEvaluation {
  const Chain* chain = nullptr;
  ChainState s;
  VecN q, qd, qdd;
  LinkVectors acc;  // absolute COM accelerations (root acceleration and offsets included)
  Vec2 root_acc{0, 0};
  LinkOffsets offsets{};
  Vec2 total{0, 0};  // whole-body ground reaction, sum m_i (a_i + g) (eq. 18-19)
};

void evaluate_chain(const Model& model, const KinematicSample& ks, Side root, ChainEvaluation& e);
// The same with the chain given (e.g. kept across an interval whose pivot would flip).
void evaluate_chain(const Chain& chain, const KinematicSample& ks, ChainEvaluation& e);

// What a sample prescribes beyond the chain's own coordinates, from one kinematics pass, which it
// leaves in `s` (forward_kinematics at the sample; B and c untouched). A forward simulation
// reads it at each stage time.
//
// Each part moves with the markers that define it. The chain has one hip point, which follows the
// root leg's hip; the other leg hangs from its own hip, and the HAT rides on the right hip, the
// path its angle is measured from (Winter's trunk line runs from the right trochanter to the rib
// cage), fore-aft and, by default, on the pelvis centre vertically (HatPath in
// gait_kinematics.hpp). The differences enter as offset accelerations of those links (chain.hpp). A
// trochanter marker moves with its thigh, so the two differ by several m/s^2 at push-off: mixing
// one hip's path with another's angles breaks the balance (docs/validation.md). Zero offsets
// when one path stands for both hips. The stance foot (foot7's root link) rolls on the floor: it
// does not take the root's acceleration (root_acc), which only carries the hip path's mismatch with
// the chain. Thighs and shanks with marker lengths stretch as the markers do (gait_kinematics.hpp):
// the chain's own link vectors are the stretched ones at the sample (chain_stretch.hpp), so its
// positions, Jacobian, mass matrix and bias forces are the stretched chain's; the lengths' rates
// add offsets (everything outward of a stretching link moves with it), and the root accelerates
// so that the stretched chain's hip follows the path.
struct PrescribedMotion {
  // The root pivot's acceleration that makes the chain's hip follow the root leg's hip path (zero
  // without a hip path).
  Vec2 root_acc{0, 0};
  LinkOffsets offsets{};
  // The end point's absolute acceleration on the reference: a0 + o_end + J q'' + J' q'.
  Vec2 end_acc{0, 0};
  Vec2 end_frame_vel{0, 0};  // end_frame_velocity
  // The links' stretch at the sample (the scales a simulation applies to its kinematics), and the
  // part of offsets' end link that is the stretch's, not the frame's (its hip path's).
  LinkStretch stretch;
  Vec2 end_stretch_acc{0, 0};
};
PrescribedMotion prescribed_motion(const Chain& chain, const KinematicSample& ks, ChainState& s);

// The velocity of the frame the chain's end link moves in: the root's plus the end link's offset,
// that is the other leg's hip path plus the stretch's rates (the end link's root-side joint's
// velocity less the stretched chain's own J q'; zero for rigid links and no hip path).
// `scratch` is overwritten.
Vec2 end_frame_velocity(const Chain& chain, const KinematicSample& ks, ChainState& scratch);

SegmentId foot_of(Side s);

}  // namespace og
