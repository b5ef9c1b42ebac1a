#include "root_loads.hpp"

namespace og {

VecN root_load_torques(const Chain& chain, const ChainState& s, const RootLoads& loads) {
  const int n = chain.size();
  VecN Q = VecN::Zero(n);
  if (!loads.active) return Q;
  const int hat = chain.link_of(JointKind::kHip, chain.root);
  // A force at the hips moves with every link below the HAT: Q_p = perp(W_p) . f for p < hat.
  for (int p = 0; p < hat; ++p) Q[p] += perp(s.W[p]).dot(loads.residual_force_n);
  Q[hat] += loads.residual_moment_nm;
  if (chain.links[0].segment == foot_of(chain.root)) {        // foot7: the root foot is link 0
    const Vec2 lever = s.W[0] + loads.plate_cop_rel_ankle_m;  // pivot -> ankle -> CoP
    Q[0] += perp(lever).dot(loads.plate_force_n);
  }
  // A force on the last link moves with every link before it: Q_p = perp(W_p) . f, and its own
  // link by its lever from that link's joint (the end ankle).
  if (loads.end_plate_force_n != Vec2(0, 0)) {
    for (int p = 0; p < n - 1; ++p) Q[p] += perp(s.W[p]).dot(loads.end_plate_force_n);
    Q[n - 1] += perp(loads.end_plate_cop_rel_ankle_m).dot(loads.end_plate_force_n);
  }
  return moments_from_generalised(Q);
}

RootLoads root_residual(const Chain& chain, const Vec2& whole_body_n, const Vec2& end_force_n,
                        const MeasuredContact& root_plate, const VecN& top_down_nm,
                        double root_hip_bottom_up_nm) {
  RootLoads r;
  r.active = r.root_measured = true;
  r.plate_force_n = root_plate.force_n;
  r.plate_cop_rel_ankle_m = root_plate.cop_rel_ankle_m;
  r.residual_force_n = whole_body_n - root_plate.force_n - end_force_n;
  // A force at the hips has no moment about them: the hip torque differs by the moment alone.
  r.residual_moment_nm =
      top_down_nm[chain.link_of(JointKind::kHip, chain.root)] - root_hip_bottom_up_nm;
  return r;
}

RootLoads end_plate_only(const MeasuredContact& end_plate) {
  RootLoads r;
  r.active = true;
  r.end_plate_force_n = end_plate.force_n;
  r.end_plate_cop_rel_ankle_m = end_plate.cop_rel_ankle_m;
  return r;
}

RootLoads interpolate(const RootLoads& a, const RootLoads& b, double w) {
  RootLoads r = a;
  r.plate_force_n += w * (b.plate_force_n - a.plate_force_n);
  r.plate_cop_rel_ankle_m += w * (b.plate_cop_rel_ankle_m - a.plate_cop_rel_ankle_m);
  r.residual_force_n += w * (b.residual_force_n - a.residual_force_n);
  r.residual_moment_nm += w * (b.residual_moment_nm - a.residual_moment_nm);
  r.end_plate_force_n += w * (b.end_plate_force_n - a.end_plate_force_n);
  r.end_plate_cop_rel_ankle_m += w * (b.end_plate_cop_rel_ankle_m - a.end_plate_cop_rel_ankle_m);
  return r;
}

}  // namespace og
