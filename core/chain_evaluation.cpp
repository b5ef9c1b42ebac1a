#include "chain_evaluation.hpp"

namespace og {

SegmentId foot_of(Side s) { return s == Side::kRight ? kFootR : kFootL; }

namespace {

int hat_link(const Chain& c) {
  int h = 0;
  while (c.links[h].segment != kTrunk) ++h;
  return h;
}

}  // namespace

LinkOffsets link_offsets(const Chain& c, const KinematicSample& ks, const Vec2& root_acc) {
  LinkOffsets o{};
  o.fill(Vec2(0, 0));
  if (!ks.has_hip) return o;
  const auto root = static_cast<int>(c.root);
  const Vec2& root_hip = ks.hip_acc_m_s2[root];
  const int h = hat_link(c);
  o[h] = ks.hip_acc_m_s2[static_cast<int>(Side::kRight)] - root_hip;
  for (int i = h + 1; i < c.size(); ++i) o[i] = ks.hip_acc_m_s2[1 - root] - root_hip;
  if (c.links[0].joint == JointKind::kGround) o[0] = -root_acc;  // foot7's foot on the floor
  return o;
}

Vec2 root_acceleration(const Chain& c, const KinematicSample& ks, ChainState& s) {
  if (!ks.has_hip) return Vec2(0, 0);
  const VecN q = link_values(c, ks.q.data()), qd = link_values(c, ks.qd.data()),
             qdd = link_values(c, ks.qdd.data());
  compute_eom(c, q, qd, s);
  // The hip is the HAT link's root joint: its acceleration relative to the pinned root.
  Vec2 hip_rel(0, 0);
  for (int p = 0; p < hat_link(c); ++p) hip_rel += perp(s.W[p]) * qdd[p] - s.W[p] * qd[p] * qd[p];
  return ks.hip_acc_m_s2[static_cast<int>(c.root)] - hip_rel;
}

Vec2 end_frame_velocity(const Chain& c, const KinematicSample& ks, ChainState& s) {
  if (!ks.has_hip) return Vec2(0, 0);
  const VecN q = link_values(c, ks.q.data()), qd = link_values(c, ks.qd.data());
  compute_eom(c, q, qd, s);
  Vec2 hip_rel(0, 0);
  for (int p = 0; p < hat_link(c); ++p) hip_rel += perp(s.W[p]) * qd[p];
  return ks.hip_vel_m_s[1 - static_cast<int>(c.root)] - hip_rel;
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
