#pragma once
// A chain whose links stretch with time (a rheonomic length): link p's vectors are its model
// vectors scaled by k_p(t) = 1 + e_p(t), e_p the sample's relative stretch of the segment that
// drives it (gait_kinematics.hpp). The model stays immutable: the scales come with the sample and
// live in the workspace (ChainState), filled by stretched_kinematics.
// With the positions stretched, every pass that reads the link vectors (the mass matrix, the bias
// forces, com_accelerations, the Jacobian, root_load_torques) is the stretched chain's; what the
// lengths' rates add to the motion (the explicit time derivatives of the positions) is prescribed,
// as the links' offset accelerations (chain.hpp): for a link vector V = k R(q) V0,
//   V' = q' perp(V) + (k'/k) V,   V'' = q'' perp(V) - q'^2 V + (k''/k) V + 2 (k'/k) q' perp(V),
// the first two terms of each the chain's own, the rest the stretch's (stretch_rate_terms).
#include <array>

#include "chain.hpp"
#include "gait_kinematics.hpp"

namespace og {

struct LinkStretch {
  bool any = false;  // some link's scale differs from 1 (else the chain is the rigid one)
  std::array<double, kMaxLinks> scale{}, rate_1_s{}, acc_1_s2{};  // k_p, k_p', k_p''
};

// The scales of the chain's links at a sample: thighs and shanks with marker lengths, 1 elsewhere.
LinkStretch link_stretch(const Chain& chain, const KinematicSample& ks);

// forward_kinematics of the stretched chain: the scales applied where the link vectors are formed,
// so positions, first moments, the end point's Jacobian and J' q' (its q-part; the stretch's own
// part is in stretch_rate_terms) are the stretched chain's. Returns the stretch's part of the end
// point's velocity, the sum of (k'/k) W over the links. The rigid pass when no link stretches, so
// the rigid chain's figures stay bit for bit.
Vec2 stretched_kinematics(const Chain& chain, const LinkStretch& k, const VecN& q, const VecN& qd,
                          ChainState& s);

// What the stretch's rates add to a stretched link vector V's velocity and acceleration at the
// link's angular rate w (rad/s): (k'/k) V and (k''/k) V + 2 (k'/k) w perp(V).
struct StretchTerms {
  Vec2 vel, acc;
};
StretchTerms stretch_rate_terms(const LinkStretch& k, int link, const Vec2& V, double w);

}  // namespace og
