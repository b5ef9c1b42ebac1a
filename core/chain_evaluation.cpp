#include "chain_evaluation.hpp"

namespace og {

SegmentId foot_of(Side s) { return s == Side::kRight ? kFootR : kFootL; }

namespace {

int hat_link(const Chain& c) {
  int h = 0;
  while (c.links[h].segment != kTrunk) ++h;
  return h;
}

// The motion the segments' stretch adds to the rigid chain (gait_kinematics.hpp): link p's
// vectors scale by 1 + e_p, so its root-side joint moves by D_p = sum_{k<p} e_k W_k and its COM by
// D_p + e_p C_p, with V' = q' perp(V) and V'' = q'' perp(V) - q'^2 V for a link vector V.
struct StretchMotion {
  std::array<Vec2, kMaxLinks + 1> joint_vel, joint_acc;  // D_p' and D_p''
  LinkOffsets com_acc;
};

StretchMotion stretch_motion(const Chain& c, const KinematicSample& ks) {
  StretchMotion m;
  m.com_acc.fill(Vec2(0, 0));
  Vec2 v(0, 0), a(0, 0);
  for (int p = 0; p < c.size(); ++p) {
    m.joint_vel[p] = v;
    m.joint_acc[p] = a;
    const int seg = c.links[p].segment;
    const double e = ks.stretch[seg], ed = ks.stretch_rate_1_s[seg], edd = ks.stretch_acc_1_s2[seg];
    const double w = ks.qd[seg], al = ks.qdd[seg];
    const auto acc = [&](const Vec2& body) {
      const Vec2 V = rotate(ks.q[seg], body);
      return Vec2(edd * V + 2 * ed * w * perp(V) + e * (al * perp(V) - w * w * V));
    };
    m.com_acc[p] = a + acc(c.links[p].com_m);
    const Vec2 W = rotate(ks.q[seg], c.links[p].next_m);
    v += ed * W + e * w * perp(W);
    a += acc(c.links[p].next_m);
  }
  m.joint_vel[c.size()] = v;
  m.joint_acc[c.size()] = a;
  return m;
}

}  // namespace

LinkOffsets link_offsets(const Chain& c, const KinematicSample& ks, const Vec2& root_acc) {
  LinkOffsets o = stretch_motion(c, ks).com_acc;
  o[hat_link(c)] += ks.hat_correction_m_s2;
  if (ks.has_hip) {
    const auto root = static_cast<int>(c.root);
    const Vec2& root_hip = ks.hip_acc_m_s2[root];
    const int h = hat_link(c);
    o[h] += ks.hat_acc_m_s2 - root_hip;
    for (int i = h + 1; i < c.size(); ++i) o[i] += ks.hip_acc_m_s2[1 - root] - root_hip;
  }
  if (c.links[0].joint == JointKind::kGround) o[0] = -root_acc;  // foot7's foot on the floor
  return o;
}

Vec2 root_acceleration(const Chain& c, const KinematicSample& ks, ChainState& s) {
  if (!ks.has_hip) return Vec2(0, 0);
  const VecN q = link_values(c, ks.q.data()), qd = link_values(c, ks.qd.data()),
             qdd = link_values(c, ks.qdd.data());
  compute_eom(c, q, qd, s);
  // The hip is the HAT link's root joint: its acceleration relative to the pinned root.
  const int h = hat_link(c);
  Vec2 hip_rel = stretch_motion(c, ks).joint_acc[h];
  for (int p = 0; p < h; ++p) hip_rel += perp(s.W[p]) * qdd[p] - s.W[p] * qd[p] * qd[p];
  return ks.hip_acc_m_s2[static_cast<int>(c.root)] - hip_rel;
}

Vec2 end_frame_velocity(const Chain& c, const KinematicSample& ks, ChainState& s) {
  const StretchMotion m = stretch_motion(c, ks);
  const Vec2 end_stretch = m.joint_vel[c.size() - 1];  // the end link's root-side joint
  if (!ks.has_hip) return end_stretch;
  const VecN q = link_values(c, ks.q.data()), qd = link_values(c, ks.qd.data());
  compute_eom(c, q, qd, s);
  const int h = hat_link(c);
  Vec2 hip_rel = m.joint_vel[h];
  for (int p = 0; p < h; ++p) hip_rel += perp(s.W[p]) * qd[p];
  return ks.hip_vel_m_s[1 - static_cast<int>(c.root)] - hip_rel + end_stretch;
}

void evaluate_chain(const Model& model, const KinematicSample& ks, Side root, ChainEvaluation& e) {
  evaluate_chain(model.chain(root, root_pivot(model.preset, ks.q[foot_of(root)])), ks, e);
}

void evaluate_chain(const Chain& chain, const KinematicSample& ks, ChainEvaluation& e) {
  e.chain = &chain;
  e.root_acc = root_acceleration(*e.chain, ks, e.s);
  e.q = link_values(*e.chain, ks.q.data());
  e.qd = link_values(*e.chain, ks.qd.data());
  e.qdd = link_values(*e.chain, ks.qdd.data());
  e.offsets = link_offsets(*e.chain, ks, e.root_acc);
  compute_eom(*e.chain, e.q, e.qd, e.s, Vec2(0, -kGravity) - e.root_acc, &e.offsets);
  e.acc = com_accelerations(*e.chain, e.s, e.qd, e.qdd);
  e.total.setZero();
  for (int i = 0; i < e.chain->size(); ++i) {
    e.acc[i] += e.root_acc + e.offsets[i];
    e.total += e.chain->links[i].body.mass_kg * (e.acc[i] + Vec2(0, kGravity));
  }
}

}  // namespace og
