#include "chain_evaluation.hpp"

#include "chain_stretch.hpp"

namespace og {

SegmentId foot_of(Side s) { return s == Side::kRight ? kFootR : kFootL; }

namespace {

// The motion the segments' stretch adds beyond the stretched chain's own (chain_stretch.hpp):
// link p's root-side joint moves by D_p, the sum over k < p of link k's stretch terms, its COM by
// D_p and its own link's term for C_p.
struct StretchMotion {
  std::array<Vec2, kMaxLinks + 1> joint_vel, joint_acc;  // D_p' and D_p''
  LinkOffsets com_acc;
};

// Needs the stretched kinematics at the sample (the link vectors W and C).
StretchMotion stretch_motion(const Chain& c, const KinematicSample& ks, const LinkStretch& k,
                             const ChainState& s) {
  StretchMotion m;
  m.com_acc.fill(Vec2(0, 0));
  Vec2 v(0, 0), a(0, 0);
  for (int p = 0; p < c.size(); ++p) {
    m.joint_vel[p] = v;
    m.joint_acc[p] = a;
    if (k.any) {
      const double w = ks.qd[c.links[p].segment];
      m.com_acc[p] = a + stretch_rate_terms(k, p, s.C[p], w).acc;
      const StretchTerms t = stretch_rate_terms(k, p, s.W[p], w);
      v += t.vel;
      a += t.acc;
    }
  }
  m.joint_vel[c.size()] = v;
  m.joint_acc[c.size()] = a;
  return m;
}

// The sample's link coordinates and one kinematics pass of the chain stretched at the sample.
struct LinkState {
  VecN q, qd, qdd;
  LinkStretch stretch;
};

LinkState sample_kinematics(const Chain& c, const KinematicSample& ks, ChainState& s) {
  LinkState l{link_values(c, ks.q.data()), link_values(c, ks.qd.data()),
              link_values(c, ks.qdd.data()), link_stretch(c, ks)};
  stretched_kinematics(c, l.stretch, l.q, l.qd, s);
  return l;
}

// The hip is the HAT link's root joint: its motion relative to the pinned root.
Vec2 root_acc_of(const Chain& c, const KinematicSample& ks, const ChainState& s,
                 const StretchMotion& m, const VecN& qd, const VecN& qdd) {
  if (!ks.has_hip) return Vec2(0, 0);
  const int h = c.link_of(kTrunk);
  Vec2 hip_rel = m.joint_acc[h];
  for (int p = 0; p < h; ++p) hip_rel += perp(s.W[p]) * qdd[p] - s.W[p] * qd[p] * qd[p];
  return ks.hip_acc_m_s2[static_cast<int>(c.root)] - hip_rel;
}

LinkOffsets offsets_of(const Chain& c, const KinematicSample& ks, const StretchMotion& m,
                       const Vec2& root_acc) {
  LinkOffsets o = m.com_acc;
  const int h = c.link_of(kTrunk);
  o[h] += ks.hat_correction_m_s2;
  if (ks.has_hip) {
    const auto root = static_cast<int>(c.root);
    const Vec2& root_hip = ks.hip_acc_m_s2[root];
    o[h] += ks.hat_acc_m_s2 - root_hip;
    for (int i = h + 1; i < c.size(); ++i) o[i] += ks.hip_acc_m_s2[1 - root] - root_hip;
  }
  if (c.links[0].joint == JointKind::kGround) o[0] = -root_acc;  // foot7's foot on the floor
  return o;
}

Vec2 end_frame_vel_of(const Chain& c, const KinematicSample& ks, const ChainState& s,
                      const StretchMotion& m, const VecN& qd) {
  const Vec2 end_stretch = m.joint_vel[c.size() - 1];  // the end link's root-side joint
  if (!ks.has_hip) return end_stretch;
  const int h = c.link_of(kTrunk);
  Vec2 hip_rel = m.joint_vel[h];
  for (int p = 0; p < h; ++p) hip_rel += perp(s.W[p]) * qd[p];
  return ks.hip_vel_m_s[1 - static_cast<int>(c.root)] - hip_rel + end_stretch;
}

}  // namespace

PrescribedMotion prescribed_motion(const Chain& c, const KinematicSample& ks, ChainState& s) {
  const LinkState l = sample_kinematics(c, ks, s);
  const StretchMotion m = stretch_motion(c, ks, l.stretch, s);
  PrescribedMotion out;
  out.root_acc = root_acc_of(c, ks, s, m, l.qd, l.qdd);
  out.offsets = offsets_of(c, ks, m, out.root_acc);
  out.end_acc = out.root_acc + out.offsets[c.size() - 1] + s.J * l.qdd + s.Jdot_qd;
  out.end_frame_vel = end_frame_vel_of(c, ks, s, m, l.qd);
  out.stretch = l.stretch;
  out.end_stretch_acc = m.joint_acc[c.size() - 1];
  return out;
}

Vec2 end_frame_velocity(const Chain& c, const KinematicSample& ks, ChainState& s) {
  const LinkState l = sample_kinematics(c, ks, s);
  return end_frame_vel_of(c, ks, s, stretch_motion(c, ks, l.stretch, s), l.qd);
}

void evaluate_chain(const Model& model, const KinematicSample& ks, Side root, ChainEvaluation& e) {
  evaluate_chain(model.chain(root, root_pivot(model.preset, ks.q[foot_of(root)])), ks, e);
}

void evaluate_chain(const Chain& chain, const KinematicSample& ks, ChainEvaluation& e) {
  e.chain = &chain;
  LinkState l = sample_kinematics(chain, ks, e.s);
  const StretchMotion m = stretch_motion(chain, ks, l.stretch, e.s);
  e.root_acc = root_acc_of(chain, ks, e.s, m, l.qd, l.qdd);
  e.offsets = offsets_of(chain, ks, m, e.root_acc);
  mass_matrix(chain, e.s);
  bias_forces(chain, l.qd, e.s, Vec2(0, -kGravity) - e.root_acc, &e.offsets);
  e.q = l.q;
  e.qd = l.qd;
  e.qdd = l.qdd;
  e.acc = com_accelerations(chain, e.s, e.qd, e.qdd);
  e.total.setZero();
  for (int i = 0; i < chain.size(); ++i) {
    e.acc[i] += e.root_acc + e.offsets[i];
    e.total += chain.links[i].body.mass_kg * (e.acc[i] + Vec2(0, kGravity));
  }
}

}  // namespace og
