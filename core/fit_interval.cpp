#include "fit_interval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "support.hpp"

namespace og {

// The analysis's measured root loads over an interval, linear between its sample and the
// neighbours on the same root with the root foot measured (held on the other side); none where
// the sample's root foot is not measured.
LoadsAt measured_root_loads(
    const InverseDynamicsSample* support,
    std::pair<const InverseDynamicsSample*, const InverseDynamicsSample*> neighbours) {
  if (!support || !support->root_loads.active) return {};
  const auto usable = [&](const InverseDynamicsSample* s) {
    return s && s->root == support->root && s->root_loads.active &&
                   s->root_loads.root_measured == support->root_loads.root_measured
               ? s
               : nullptr;
  };
  const InverseDynamicsSample* before = usable(neighbours.first);
  const InverseDynamicsSample* after = usable(neighbours.second);
  return [support, before, after](double t) {
    const InverseDynamicsSample* other = t >= support->time_s ? after : before;
    if (!other || other->time_s == support->time_s) return support->root_loads;
    const double w = (t - support->time_s) / (other->time_s - support->time_s);
    return interpolate(support->root_loads, other->root_loads, w);
  };
}

// From tc to the nearest gait event ahead (sign +1) or behind (-1, an event at tc included: a
// sample belongs to the phase that starts there), over the periodic cycle.
double time_to_event_s(const std::array<Phase, 4>& ph, double stride, double tc, double sign) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const Phase& p : ph)
    for (double shift : {-stride, 0.0, stride}) {
      const double d = sign * (p.start_s + shift - tc);
      if (d > 0 || (d == 0 && sign < 0)) nearest = std::min(nearest, d);
    }
  return nearest;
}

Half make_half(const KinematicSource& kin, const Chain& chain, bool constrained, double tc,
               double dt, double sign, double to_event_s, const FitOptions& opt,
               const LoadsAt& loads_at, ChainState& scratch) {
  Half h;
  IntervalSetup& s = h.setup;
  s.chain = &chain;
  s.constrained = constrained;
  s.steps = std::max(1, static_cast<int>(std::ceil(dt / 2 / opt.step_s - 1e-9)));
  s.step_s = sign * dt / 2 / s.steps;
  constexpr double kOnEventS = 1e-9;  // a node this close to the event is still before it
  while (h.fit_nodes < s.steps && (h.fit_nodes + 1) * std::abs(s.step_s) <= to_event_s + kOnEventS)
    ++h.fit_nodes;
  s.baumgarte_per_s = opt.baumgarte_per_s;
  s.element = opt.element;
  for (Side side : {Side::kRight, Side::kLeft}) {
    if (opt.element.k_nm_per_rad == 0 || !opt.element.acts_on(side)) continue;
    IntervalSetup::Attachment sp;
    sp.link = chain.link_of(opt.element.joint, side);
    if (sp.link >= 0) sp.sign = chain.links[sp.link].clinical_sign;
    sp.side = side;
    const JointAngleSegments seg = joint_angle_segments(opt.element.joint, side);
    sp.plus = chain.link_of(seg.plus);
    sp.minus = chain.link_of(seg.minus);
    s.attachments.push_back(sp);
  }
  for (int j = 0; j <= 2 * s.steps; ++j) {
    const KinematicSample ks = kin(tc + j * s.step_s / 2);
    for (auto& sp : s.attachments) {
      const JointAngleSegments seg = joint_angle_segments(s.element.joint, sp.side);
      if (sp.plus < 0) sp.plus_ref.push_back(ks.q[seg.plus]);
      if (sp.minus < 0) sp.minus_ref.push_back(ks.q[seg.minus]);
      if (opt.element_zero_shift)
        sp.zero_shift_rad.push_back(opt.element_zero_shift(tc + j * s.step_s / 2, sp.side));
    }
    const PrescribedMotion m = prescribed_motion(chain, ks, scratch);
    if (loads_at) s.root_loads.push_back(loads_at(tc + j * s.step_s / 2));
    s.root_acc.push_back(m.root_acc);
    s.offsets.push_back(m.offsets);
    s.stretch.push_back(m.stretch);
    s.end_stretch_acc.push_back(m.end_stretch_acc);
    if (constrained) s.end_acc.push_back(m.end_acc);
    if (j == 0) s.end_frame_vel0 = m.end_frame_vel;
    if (j > 0 && j % 2 == 0) {
      h.q_ref.push_back(link_values(chain, ks.q.data()));
      h.qd_ref.push_back(link_values(chain, ks.qd.data()));
    }
  }
  return h;
}

namespace {

// The interval's chain at its centre tc: the analysis's own support, or without it least effort's
// (support.hpp). Returns whether its loop is closed (both feet on the ground).
bool centre_chain(const Model& model, const KinematicSource& kin, const std::array<Phase, 4>& ph,
                  double stride, double tc, const InverseDynamicsSample* support,
                  ChainEvaluation& centre) {
  const KinematicSample centre_ks = kin(tc);
  if (support) {
    evaluate_chain(model, centre_ks, support->root, centre);
    return support->loop_closed;
  }
  const Phase phase = phase_at(ph, tc < 0 ? tc + stride : tc);
  return choose_support(model, centre_ks, phase, tc, DoubleSupportSplit::kMinEffort, {}, kin,
                        centre)
      .loop_closed;
}

// In double support on the analysis's support: the split of the chain's moments between the
// feet that the analysis chose (its null-space part), and its rate within the interval.
void set_split(const Chain& chain, const InverseDynamicsSample* support,
               std::pair<const InverseDynamicsSample*, const InverseDynamicsSample*> neighbours,
               bool root_loads, const VecN& element_moment, Interval& iv) {
  const int n = chain.size();
  const MatN null_space = MatN::Identity(n, n) - iv.Pi;
  // From the chain's own moments: a measured leg's bottom-up ones carry the plate's residual,
  // which this chain's split cannot represent.
  // With the root foot's plate and the residual on the chain (root_loads), the reported ones
  // are the chain's.
  const auto target = [&](const InverseDynamicsSample* s) {
    return chain_moments(chain, root_loads ? s->moment_nm : s->chain_moment_nm);
  };
  iv.split = null_space * (target(support) - element_moment);
  // The split changes within the interval as the analysis's does: its rate from the
  // neighbouring samples on the same support (one-sided next to a change of support).
  const auto same = [&](const InverseDynamicsSample* s) {
    return s && s->loop_closed && s->root == support->root;
  };
  const InverseDynamicsSample* a = same(neighbours.first) ? neighbours.first : support;
  const InverseDynamicsSample* b = same(neighbours.second) ? neighbours.second : support;
  if (b->time_s > a->time_s)
    iv.split_rate = null_space * (target(b) - target(a)) / (b->time_s - a->time_s);
}

}  // namespace

Interval prepare(const Model& model, const KinematicSource& kin, const std::array<Phase, 4>& ph,
                 double stride, double tc, double dt, const FitOptions& opt,
                 const InverseDynamicsSample* support,
                 std::pair<const InverseDynamicsSample*, const InverseDynamicsSample*> neighbours,
                 ChainState& scratch) {
  ChainEvaluation centre;
  const bool constrained = centre_chain(model, kin, ph, stride, tc, support, centre);
  const Chain& chain = *centre.chain;
  const LoadsAt loads_at = measured_root_loads(support, neighbours);
  Interval iv;
  for (double sign : {+1.0, -1.0})
    (sign > 0 ? iv.fwd : iv.bwd) =
        make_half(kin, chain, constrained, tc, dt, sign, time_to_event_s(ph, stride, tc, sign), opt,
                  loads_at, scratch);
  iv.q0 = centre.q;
  iv.qd0 = centre.qd;
  const KinematicSample start = kin(tc - dt / 2);
  iv.q_start = start.q;
  iv.qd_start = start.qd;
  iv.end_frame_vel_start = end_frame_velocity(chain, start, scratch);
  const int n = chain.size();
  // Inverse dynamics with this interval's chain (least effort in double support).
  const auto id_moments = [&](const ChainEvaluation& e) {
    VecN Q = e.s.B * e.qdd - e.s.c;
    if (constrained) {
      const Vec2 f = min_effort_end_force(e, Q);
      for (int p = 0; p < n; ++p) Q[p] -= e.s.J.col(p).dot(f);
    }
    return VecN(moments_from_generalised(Q));
  };
  const VecN element_moment =
      element_torques(iv.fwd.setup, iv.q0, 0);  // active = required - element_moment
  ChainEvaluation before, after;
  constexpr double kRateStep = 1e-3;  // s, central difference for the warm start's rate
  evaluate_chain(chain, kin(tc - kRateStep), before);
  evaluate_chain(chain, kin(tc + kRateStep), after);
  // The joints' own torques: the measured root foot's loads are not theirs.
  const auto loads = [&](const ChainEvaluation& e, double t) {
    return loads_at ? root_load_torques(chain, e.s, loads_at(t)) : VecN(VecN::Zero(n));
  };
  iv.M0 = {id_moments(centre) - element_moment - loads(centre, tc),
           (id_moments(after) - loads(after, tc + kRateStep) - id_moments(before) +
            loads(before, tc - kRateStep)) /
               (2 * kRateStep)};
  iv.M_comp = {moments_from_generalised(-centre.s.c) - element_moment - loads(centre, tc),
               VecN::Zero(n)};
  iv.P.resize(n, n);
  for (int col = 0; col < n; ++col) iv.P.col(col) = moments_from_generalised(centre.s.B.col(col));
  for (const auto& L : chain.links) iv.actuated.push_back(L.joint != JointKind::kGround);
  iv.Pi = constrained ? least_effort_projection(centre) : MatN::Identity(n, n);
  iv.split = VecN::Zero(n);
  iv.split_rate = VecN::Zero(n);
  if (constrained && support) set_split(chain, support, neighbours, !!loads_at, element_moment, iv);
  return iv;
}

}  // namespace og
