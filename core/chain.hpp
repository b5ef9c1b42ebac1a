#pragma once
// A planar serial chain of rigid links rooted at a ground pivot, with absolute link angles as
// generalised coordinates, and its Lagrange equations of motion (docs/model.md §2, paper eq. 4-14):
//   B(q) q'' = c(q, q') + Q,   Q_p = M_p - M_{p+1}   (torque M_j acts on link j, -M_j on link j-1)
// In double support the end of the chain is held: J q'' = -J' q', and the ground force on the end
// point (the Lagrange multipliers) enters as J^T lambda.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "anthropometry.hpp"
#include "gait_cycle.hpp"
#include "vec2.hpp"

namespace og {

inline constexpr int kMaxLinks = 7;
using VecN = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxLinks, 1>;
using MatN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxLinks, kMaxLinks>;
using Mat2N = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kMaxLinks>;

// One planar vector per link.
using LinkVectors = std::array<Vec2, kMaxLinks>;

enum class Preset { kPaper6, kFoot7 };
enum class Pivot { kAnkle, kHeel, kToe };  // where the root foot touches: paper6 pins the ankle
enum class JointKind { kGround, kAnkle, kKnee, kHip };

struct Link {
  SegmentId segment;  // the angle series that drives this link
  Segment body;       // mass, inertia (length unused here)
  Vec2 next_m{0, 0};  // root-side joint -> outward joint, body frame
  Vec2 com_m{0, 0};   // root-side joint -> centre of mass, body frame
  JointKind joint;    // the joint at the root side of the link
  Side joint_side;    // whose joint it is (the hip of the HAT link is the root leg's)
  int clinical_sign;  // clinical moment = clinical_sign * M_j (docs/model.md §1)
};

struct Chain {
  Preset preset;
  Side root;
  Pivot pivot;
  std::vector<Link> links;  // root first; the end point is the last link's next_m (swing toe)
  // Derived from the links by build_chain, so that no caller walks them per sample.
  std::array<double, kMaxLinks> mass_outward_kg{};  // links p+1 .. n-1
  std::array<int, kSegmentCount> segment_link{};    // link driven by a segment, -1: none
  std::array<std::array<int, 2>, 4> joint_link{};   // [JointKind][Side]: link rooted there, -1
  int size() const { return static_cast<int>(links.size()); }
  // The link a segment's angle drives, -1 where the segment is not a link (paper6's root foot).
  int link_of(SegmentId segment) const { return segment_link[segment]; }
  // The link whose root-side joint is this one (paper6's root ankle: the stance shank's, at the
  // pinned origin), -1 where the chain has none (the ground pivot of the swing side, or of
  // paper6). Both hips sit at one point: the HAT link's root joint is the root leg's hip, the
  // swing thigh's is the other's.
  int link_of(JointKind joint, Side side) const {
    return joint_link[static_cast<int>(joint)][static_cast<int>(side)];
  }
};

// paper6: stance shank, stance thigh, HAT, swing thigh, swing shank, swing foot (ankle pinned).
// foot7: the stance foot first, on its heel or toe pivot.
Chain build_chain(const Body& body, Preset preset, Side root, Pivot pivot);

// Link angles from the seven segment angles (rad).
VecN link_values(const Chain& chain, const double* segment_values);

// Per-thread workspace for one state of one chain, filled in passes (as Pinocchio's
// forwardKinematics fills what crba and rnea then read): each pass says what it needs.
struct ChainState {
  // forward_kinematics (q, q'):
  LinkVectors W, C;  // world vectors: link p next_m and com_m rotated by q_p
  LinkVectors E;     // first moment of all that link p carries (docs/model.md §2)
  std::array<Vec2, kMaxLinks + 1> joint_pos;  // root-side joints, then the end point; from the
  LinkVectors com_pos;                        // root pivot
  Mat2N J;                                    // Jacobian of the end point
  Vec2 Jdot_qd;                               // J' q'
  // mass_matrix (kinematics):
  MatN B;
  // bias_forces (kinematics, q'): the right-hand side with Q = 0, Coriolis/centrifugal + gravity
  VecN c;
};

// Prescribed accelerations of links relative to the rigid chain, one per link (m/s^2): with both
// hips measured, the HAT and the other leg follow their own hips' paths while the chain keeps one
// hip point, foot7's stance foot stays on the floor, and stretching thighs and shanks carry what
// lies outward of them (chain_evaluation.hpp). Positions are the chain's (its stretched link
// vectors where its links stretch: chain_stretch.hpp); only accelerations are offset.
using LinkOffsets = LinkVectors;

// Positions, link vectors, first moments and the end point's Jacobian (and J' q') at (q, q').
void forward_kinematics(const Chain& chain, const VecN& q, const VecN& qd, ChainState& s);
// The same with link p's vectors scaled by link_scale[p] (a stretching chain: chain_stretch.hpp);
// returns the end point's velocity from the scales' rates, the sum of (k_p'/k_p) W_p.
Vec2 forward_kinematics(const Chain& chain, const VecN& q, const VecN& qd, ChainState& s,
                        const double* link_scale, const double* link_scale_rate_1_s);

// The mass matrix B; needs forward_kinematics.
void mass_matrix(const Chain& chain, ChainState& s);

// c, the right-hand side with Q = 0; needs forward_kinematics at the same q'. gravity_m_s2: the
// field acting on the masses; a root accelerating at a0 is the same as a pinned root in the
// field g - a0 (so the moving-root case needs no other term), and a link with an offset
// acceleration o feels g - a0 - o.
void bias_forces(const Chain& chain, const VecN& qd, ChainState& s,
                 const Vec2& gravity_m_s2 = Vec2(0, -kGravity),
                 const LinkOffsets* offsets = nullptr);

// All three passes.
void compute_eom(const Chain& chain, const VecN& q, const VecN& qd, ChainState& s,
                 const Vec2& gravity_m_s2 = Vec2(0, -kGravity),
                 const LinkOffsets* offsets = nullptr);

// Centre-of-mass accelerations of the links relative to the root pivot; needs
// forward_kinematics at the same q, q'.
LinkVectors com_accelerations(const Chain& chain, const ChainState& s, const VecN& qd,
                              const VecN& qdd);

// Q -> M (back-substitution M_n = Q_n, M_p = Q_p + M_{p+1}) and M -> Q.
VecN moments_from_generalised(const VecN& Q);
VecN generalised_from_moments(const VecN& M);

}  // namespace og
