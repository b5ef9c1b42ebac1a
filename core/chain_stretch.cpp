#include "chain_stretch.hpp"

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

void stretch_kinematics(const Chain& c, const LinkStretch& k, const VecN& qd, ChainState& s) {
  if (!k.any) return;
  const int n = c.size();
  s.Jdot_qd.setZero();
  for (int p = 0; p < n; ++p) {
    s.W[p] *= k.scale[p];
    s.C[p] *= k.scale[p];
    s.com_pos[p] = s.joint_pos[p] + s.C[p];
    s.joint_pos[p + 1] = s.joint_pos[p] + s.W[p];
    s.E[p] = c.mass_outward_kg[p] * s.W[p] + c.links[p].body.mass_kg * s.C[p];
    s.J.col(p) = perp(s.W[p]);
    s.Jdot_qd -= s.W[p] * qd[p] * qd[p];
  }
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
