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

}  // namespace og
