#include "chain_stretch.hpp"

#include "link_count.hpp"

namespace og {

LinkStretch link_stretch(const Chain& c, const KinematicSample& ks) {
  LinkStretch k;
  k.scale.fill(1.0);
  for (int p = 0; p < c.size(); ++p) {
    const int seg = c.links[p].segment;
    if (ks.stretch[seg] == 0 && ks.stretch_rate_1_s[seg] == 0 && ks.stretch_acc_1_s2[seg] == 0)
      continue;
    k.any = true;
    k.scale[p] = 1 + ks.stretch[seg];
    k.rate_1_s[p] = ks.stretch_rate_1_s[seg];
    k.acc_1_s2[p] = ks.stretch_acc_1_s2[seg];
  }
  return k;
}

namespace {

// The link count a compile-time constant so that the loop unrolls, as forward_kinematics' does
// (link_count.hpp); each vector built in registers and stored once.
template <int N>
void stretch_kinematics_n(const Chain& c, const LinkStretch& k, const VecN& qd, ChainState& s) {
  Vec2 joint = s.joint_pos[0], jdot_qd(0, 0);
#pragma GCC unroll 8
  for (int p = 0; p < N; ++p) {
    const Vec2 w = s.W[p] * k.scale[p];
    const Vec2 cm = s.C[p] * k.scale[p];
    s.W[p] = w;
    s.C[p] = cm;
    s.com_pos[p] = joint + cm;
    joint += w;
    s.joint_pos[p + 1] = joint;
    s.E[p] = c.mass_outward_kg[p] * w + c.links[p].body.mass_kg * cm;
    s.J.col(p) = perp(w);
    jdot_qd -= w * qd[p] * qd[p];
  }
  s.Jdot_qd = jdot_qd;
}

}  // namespace

void stretch_kinematics(const Chain& c, const LinkStretch& k, const VecN& qd, ChainState& s) {
  if (!k.any) return;
  with_link_count(c.size(), [&](auto N) { stretch_kinematics_n<N()>(c, k, qd, s); });
}

Vec2 stretched_kinematics(const Chain& c, const LinkStretch& k, const VecN& q, const VecN& qd,
                          ChainState& s) {
  if (!k.any) {
    forward_kinematics(c, q, qd, s);
    return Vec2(0, 0);
  }
  return forward_kinematics(c, q, qd, s, k.scale.data(), k.rate_1_s.data());
}

StretchTerms stretch_rate_terms(const LinkStretch& k, int p, const Vec2& V, double w) {
  const double r = k.rate_1_s[p] / k.scale[p], a = k.acc_1_s2[p] / k.scale[p];
  return {r * V, a * V + 2 * r * w * perp(V)};
}

Vec2 end_stretch_velocity(const Chain& c, const LinkStretch& k, const ChainState& s) {
  Vec2 v(0, 0);
  if (!k.any) return v;
  for (int p = 0; p < c.size(); ++p) v += (k.rate_1_s[p] / k.scale[p]) * s.W[p];
  return v;
}

}  // namespace og
