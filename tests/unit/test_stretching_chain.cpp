// A chain with known time-varying lengths (chain_stretch.hpp), simulated and recovered. Inverse
// dynamics of the stretched chain (evaluate_chain: its stretched positions, mass matrix, bias
// forces and the lengths' rate terms) against Newton-Euler on the test's own stretched positions
// with finite-difference accelerations; then those torques, applied at every RK4 stage, simulated
// forward (forward_accelerations, integrate_interval) back onto the motion they came from.
#include <gtest/gtest.h>

#include <cmath>

#include "chain_configs.hpp"
#include "core/chain_evaluation.hpp"
#include "core/forward_dynamics.hpp"
#include "core/newton_euler.hpp"
#include "stretch_cycle.hpp"

namespace og {
namespace {

using test::kEvents;
const auto cycle = test::synthetic;

// Link i's root-side joint (com false) or COM, from the root pivot, each link vector its model
// vector rotated and scaled by 1 + the segment's stretch: built here, not by the chain.
Vec2 point(const Chain& c, const KinematicSample& ks, int i, bool com) {
  Vec2 p(0, 0);
  const auto vec = [&](int k, const Vec2& body) -> Vec2 {
    const int seg = c.links[k].segment;
    return (1 + ks.stretch[seg]) * rotate(ks.q[seg], body);
  };
  for (int k = 0; k < i; ++k) p += vec(k, c.links[k].next_m);
  return com ? Vec2(p + vec(i, c.links[i].com_m)) : p;
}

// The chain's joint torques (chain order) by Newton-Euler from its free end inwards, on the
// positions above and their second differences in time.
VecN newton_euler_torques(const Chain& c, const GaitKinematics& kin, double t) {
  const double h = 1e-4;
  const KinematicSample ks = kin.at(t), before = kin.at(t - h), after = kin.at(t + h);
  VecN M(c.size());
  Wrench from_outward;  // what the next link outward does to this one, at its joint
  for (int i = c.size() - 1; i >= 0; --i) {
    const Link& L = c.links[i];
    const Vec2 com = point(c, ks, i, true);
    const Vec2 acc = (point(c, after, i, true) - 2 * com + point(c, before, i, true)) / (h * h);
    const SegmentMotion m{L.body.mass_kg, L.body.inertia_kgm2, com, acc, ks.qdd[L.segment]};
    const Vec2 outward_joint = i + 1 < c.size() ? point(c, ks, i + 1, false) : com;
    const Wrench w = newton_euler_step(m, outward_joint, from_outward, point(c, ks, i, false));
    M[i] = w.moment_nm;
    from_outward = {-w.force_n, -w.moment_nm};
  }
  return M;
}

VecN chain_torques(const Chain& c, const KinematicSample& ks) {
  ChainEvaluation e;
  evaluate_chain(c, ks, e);
  return moments_from_generalised(e.s.B * e.qdd - e.s.c);
}

TEST(StretchingChain, InverseDynamicsIsNewtonEulerOnTheStretchedPositions) {
  const GaitKinematics kin(cycle(false), kEvents, 6.0);
  for (const auto& k : test::kChainConfigs) {
    const Model model = make_model(scale_body(1.72, 68), k.preset);
    const Chain& c = model.chain(k.root, k.pivot);
    for (double t : {0.07, 0.33, 0.58, 0.91}) {
      const VecN chain = chain_torques(c, kin.at(t)), ne = newton_euler_torques(c, kin, t);
      for (int p = 0; p < c.size(); ++p)
        EXPECT_NEAR(chain[p], ne[p], 2e-3) << "t " << t << " link " << p;
    }
  }
}

// Unconstrained RK4 from the reference state at t0, the chain's torques at each stage time; the
// largest angle error over the run. stretch false: the stages' kinematics rigid.
double simulate_free(const Chain& c, const GaitKinematics& kin, double t0, bool stretch) {
  const double h = 1e-3;
  const int steps = 120;
  ChainState s, scratch;
  const auto rate = [&](double t, const VecN& q, const VecN& qd) {
    const KinematicSample ks = kin.at(t);
    const PrescribedMotion m = prescribed_motion(c, ks, scratch);
    ForwardStep f;
    forward_accelerations(c, q, qd, chain_torques(c, ks), m.root_acc, &m.offsets, false, Vec2(0, 0),
                          s, f, stretch ? &m.stretch : nullptr);
    return f.qdd;
  };
  VecN q = link_values(c, kin.at(t0).q.data()), qd = link_values(c, kin.at(t0).qd.data());
  double worst = 0;
  for (int j = 0; j < steps; ++j) {
    const double t = t0 + j * h;
    const VecN a1 = rate(t, q, qd);
    const VecN q2 = q + 0.5 * h * qd, v2 = qd + 0.5 * h * a1;
    const VecN a2 = rate(t + h / 2, q2, v2);
    const VecN q3 = q + 0.5 * h * v2, v3 = qd + 0.5 * h * a2;
    const VecN a3 = rate(t + h / 2, q3, v3);
    const VecN q4 = q + h * v3, v4 = qd + h * a3;
    const VecN a4 = rate(t + h, q4, v4);
    q += h / 6 * (qd + 2 * v2 + 2 * v3 + v4);
    qd += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    const VecN ref = link_values(c, kin.at(t + h).q.data());
    worst = std::max(worst, (q - ref).cwiseAbs().maxCoeff());
  }
  return worst;
}

TEST(StretchingChain, ItsTorquesSimulatedGiveBackItsMotion) {
  const GaitKinematics kin(cycle(true), kEvents, 6.0);
  for (const auto& k : test::kChainConfigs) {
    const Model model = make_model(scale_body(1.72, 68), k.preset);
    const Chain& c = model.chain(k.root, k.pivot);
    for (double t0 : {0.12, 0.64}) {
      EXPECT_LT(simulate_free(c, kin, t0, true), 1e-7) << "t0 " << t0;
      // The same torques on the chain rigid in position go elsewhere: the check can fail.
      EXPECT_GT(simulate_free(c, kin, t0, false), 1e-2) << "t0 " << t0;
    }
  }
}

// integrate_interval with the end point held (the loop closed) on a pinned chain: the torques a
// ramp between the chain's at the interval's ends, so the loop's multipliers take the rest, and
// the end point, placed by the stretched chain at the simulated angles, stays on the reference's.
// Returns the largest distance between the two over the run. Not to round-off: the ramp lets the
// links leave the reference, while the stretch's rate terms are the reference's (its angular
// rates, as a simulation's prescribed offsets are), a micrometre or two here; a quarter of a
// millimetre or more with the stretch left out of the integrator's kinematics.
double held_end_error(const Chain& c, const GaitKinematics& kin, double t0, bool stretch) {
  IntervalSetup in;
  in.chain = &c;
  in.constrained = true;
  in.step_s = 1e-3;
  in.steps = 30;
  ChainState scratch;
  for (int j = 0; j <= 2 * in.steps; ++j) {
    const PrescribedMotion m = prescribed_motion(c, kin.at(t0 + j * in.step_s / 2), scratch);
    in.root_acc.push_back(m.root_acc);
    in.offsets.push_back(m.offsets);
    in.end_acc.push_back(m.end_acc);
    if (stretch) in.stretch.push_back(m.stretch);
    if (stretch) in.end_stretch_acc.push_back(m.end_stretch_acc);
    if (j == 0) in.end_frame_vel0 = m.end_frame_vel;
  }
  const double t1 = t0 + in.step_s * in.steps;
  const VecN m0 = chain_torques(c, kin.at(t0)), m1 = chain_torques(c, kin.at(t1));
  const TorqueRamp ramp{m0, (m1 - m0) / (t1 - t0)};
  const KinematicSample start = kin.at(t0);
  ChainState s;
  double worst = 0;
  integrate_interval(in, link_values(c, start.q.data()), link_values(c, start.qd.data()), ramp, s,
                     [&](int j, const VecN& q, const VecN&, double) {
                       const KinematicSample ks = kin.at(t0 + j * in.step_s);
                       KinematicSample simulated = ks;
                       for (int p = 0; p < c.size(); ++p) simulated.q[c.links[p].segment] = q[p];
                       worst = std::max(
                           worst, (point(c, simulated, c.size() - 1, false) +
                                   rotate(q[c.size() - 1], c.links.back().next_m) -
                                   point(c, ks, c.size() - 1, false) -
                                   rotate(ks.q[c.links.back().segment], c.links.back().next_m))
                                      .norm());
                       return true;
                     });
  return worst;
}

TEST(StretchingChain, AHeldEndStaysOnItsPathThroughTheStretchedPositions) {
  const GaitKinematics kin(cycle(false), kEvents, 6.0);
  for (const auto& k : test::kChainConfigs) {
    const Model model = make_model(scale_body(1.72, 68), k.preset);
    const Chain& c = model.chain(k.root, k.pivot);
    for (double t0 : {0.05, 0.55}) {
      EXPECT_LT(held_end_error(c, kin, t0, true), 5e-6) << "t0 " << t0;
      EXPECT_GT(held_end_error(c, kin, t0, false), 1e-4) << "t0 " << t0;
    }
  }
}

}  // namespace
}  // namespace og
