#pragma once
#include <array>
// RK4 over one interval (template body of integrate_interval, forward_dynamics.hpp).

namespace og {

// Kept whole although long: the fit's innermost loop (every evaluation of every interval runs it).
// Its RK4 stages share one kinematics pass and the scratch state s through the lambdas below
// (kinematics_at_state); split into functions, that shared state would have to cross function
// boundaries on the hot path, and the four stages would no longer read as RK4.
template <class NodeFn>
int integrate_interval(const IntervalSetup& in, const VecN& q0, const VecN& qd0,
                       const TorqueRamp& torque, ChainState& s, NodeFn&& node) {
  const Chain& c = *in.chain;
  const int n = c.size();
  const double h = in.step_s, a = in.baumgarte_per_s;
  // End point p(t) = r(t) + P(q(t)): the prescribed motion r of the frame the end link moves in
  // (the root's, plus the end link's offset) is integrated alongside the chain, and so is the end
  // point's wanted path e(t) (from in.end_acc).
  // Stretching links (chain_stretch.hpp): the stage's kinematics is the stretched chain's, whose
  // positions carry the stretch, so the frame r moves without it and the end point's velocity
  // gains the stretch's rate term.
  const bool stretching = !in.stretch.empty();
  Vec2 sv(0, 0);  // the stretch's end point velocity, from the same pass as the kinematics in s
  const auto kinematics = [&](const VecN& qq, const VecN& vv, int stage) {
    if (stretching)
      sv = stretched_kinematics(c, in.stretch[stage], qq, vv, s);
    else
      forward_kinematics(c, qq, vv, s);
  };
  kinematics(q0, qd0, 0);
  VecN q = q0, qd = qd0;
  Vec2 r(0, 0), v = in.end_frame_vel0 - sv;
  const Vec2 p0 = s.joint_pos[n];
  Vec2 e = p0, ev = in.end_frame_vel0 + s.J * qd0;  // wanted end path: starts where the chain is
  const auto frame_acc = [&](int stage) -> Vec2 {
    const Vec2 a =
        in.root_acc[stage] + (in.offsets.empty() ? Vec2(0, 0) : in.offsets[stage][n - 1]);
    return stretching ? Vec2(a - in.end_stretch_acc[stage]) : a;
  };
  ForwardStep f;
  // One kinematics pass per stage serves the constraint's target and the dynamics; the first
  // stage of a step is at the state whose drift the previous step measured (kinematics in s).
  bool kinematics_at_state = true;
  const auto deriv = [&](const VecN& qq, const VecN& vv, const Vec2& rr, const Vec2& rv,
                         const Vec2& ee, const Vec2& eev, int stage, VecN& dq, VecN& dv) {
    if (!kinematics_at_state) kinematics(qq, vv, stage);
    kinematics_at_state = false;
    Vec2 target(0, 0);
    if (in.constrained) {
      const Vec2 p = rr + s.joint_pos[n], pv = rv + s.J * vv + sv;
      target = in.end_acc[stage] - 2 * a * (pv - eev) - a * a * (p - ee);
    }
    VecN M = torque.at0 + (in.ramp_t0_s + 0.5 * h * stage) * torque.slope;
    if (!in.attachments.empty()) M += element_torques(in, qq, stage);
    if (!in.root_loads.empty()) M += root_load_torques(c, s, in.root_loads[stage]);
    accelerations_from_kinematics(c, vv, M, in.root_acc[stage],
                                  in.offsets.empty() ? nullptr : &in.offsets[stage], in.constrained,
                                  target, s, f);
    dq = vv;
    dv = f.qdd;
  };
  VecN k1q(n), k1v(n), k2q(n), k2v(n), k3q(n), k3v(n), k4q(n), k4v(n);
  // RK4 for a point moving with a prescribed acceleration (stage values a0, am, a1).
  struct Point {
    Vec2 x, v;
  };
  const auto stages = [h](const Vec2& x, const Vec2& v, const Vec2& a0, const Vec2& am) {
    return std::array<Point, 3>{Point{x + 0.5 * h * v, v + 0.5 * h * a0},
                                Point{x + 0.5 * h * (v + 0.5 * h * a0), v + 0.5 * h * am},
                                Point{x + h * (v + 0.5 * h * am), v + h * am}};
  };
  const auto advance = [h](Vec2& x, Vec2& v, const std::array<Point, 3>& st, const Vec2& a0,
                           const Vec2& am, const Vec2& a1) {
    x += h / 6 * (v + 2 * st[0].v + 2 * st[1].v + st[2].v);
    v += h / 6 * (a0 + 4 * am + a1);
  };
  for (int j = 0; j < in.steps; ++j) {
    const int s0 = 2 * j, sm = 2 * j + 1, s1 = 2 * j + 2;
    const Vec2 ra0 = frame_acc(s0), ram = frame_acc(sm), ra1 = frame_acc(s1);
    const auto R = stages(r, v, ra0, ram);
    const Vec2 ea0 = in.constrained ? in.end_acc[s0] : Vec2(0, 0);
    const Vec2 eam = in.constrained ? in.end_acc[sm] : Vec2(0, 0);
    const Vec2 ea1 = in.constrained ? in.end_acc[s1] : Vec2(0, 0);
    const auto E = stages(e, ev, ea0, eam);
    deriv(q, qd, r, v, e, ev, s0, k1q, k1v);
    deriv(q + 0.5 * h * k1q, qd + 0.5 * h * k1v, R[0].x, R[0].v, E[0].x, E[0].v, sm, k2q, k2v);
    deriv(q + 0.5 * h * k2q, qd + 0.5 * h * k2v, R[1].x, R[1].v, E[1].x, E[1].v, sm, k3q, k3v);
    deriv(q + h * k3q, qd + h * k3v, R[2].x, R[2].v, E[2].x, E[2].v, s1, k4q, k4v);
    q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    qd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    advance(r, v, R, ra0, ram, ra1);
    advance(e, ev, E, ea0, eam, ea1);
    double drift = 0;
    if (in.constrained) {
      kinematics(q, qd, s1);
      kinematics_at_state = true;
      drift = (r + s.joint_pos[n] - e).norm();
    }
    if (!node(j + 1, q, qd, drift)) return j + 1;
  }
  return in.steps;
}

}  // namespace og
