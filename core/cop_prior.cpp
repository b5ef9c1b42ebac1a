#include "cop_prior.hpp"

#include <algorithm>
#include <cmath>

#include "chain_evaluation.hpp"
#include "support.hpp"

namespace og {
namespace {

// The kinematic CoP of the root foot relative to its ankle, single support.
double kinematic_cop_rel_ankle_m(const Model& model, const KinematicSample& ks, Side root,
                                 ChainEvaluation& e) {
  evaluate_chain(model, ks, root, e);
  const VecN M = moments_from_generalised(e.s.B * e.qdd - e.s.c);
  const Vec2 F = e.total;
  if (!(F.y() > 0.05 * model.body.mass_kg * kGravity)) return std::nan("");  // (almost) unloaded
  if (model.preset == Preset::kFoot7) return -e.s.joint_pos[1].x() + M[0] / F.y();
  const double th = ks.q[foot_of(root)];
  const Foot& foot = model.body.foot;
  const double floor_y = foot.contacts_at(th).lowest_y_m();
  return (M[0] + floor_y * F.x()) / F.y();
}

// When the stance foot is flat: from the first sample at or below +tolerance to the first after
// it at or below -tolerance (heel off), within the stance [start, end).
struct FlatWindow {
  double on_s, off_s;
};

FlatWindow flat_window(const GaitKinematics& kin, Side side, double start, double end) {
  constexpr int kSteps = 200;
  const SegmentId foot = foot_of(side);
  const double T = kin.events().stride_time_s;
  double on = end, off = end;
  for (int i = 0; i <= kSteps; ++i) {
    const double t = start + (end - start) * i / kSteps;
    const double th = kin.at(std::fmod(t, T)).q[foot];
    if (on == end && th <= kFlatFootToleranceRad) on = t;
    if (on != end && th <= -kFlatFootToleranceRad) {
      off = t;
      break;
    }
  }
  return {on, off};
}

}  // namespace

double cop_prior_rel_ankle_m(const Foot& foot, double foot_angle_rad, double flat_fraction) {
  const FootContacts p = foot.contacts_at(foot_angle_rad);
  return p.heel_m.x() + (p.toe_m.x() - p.heel_m.x()) * std::clamp(flat_fraction, 0.0, 1.0);
}

HatCorrection estimate_hat_correction(const Model& model, const GaitKinematics& kin,
                                      const std::vector<double>& times_s,
                                      const CopPriorOptions& options) {
  const GaitEvents& ev = kin.events();
  const double T = ev.stride_time_s;
  const auto ph = phases(ev);
  // Each foot's stance, heel strike to toe-off, unwrapped past the stride end for the left.
  const FlatWindow right = flat_window(kin, Side::kRight, 0.0, ev.toe_off_r_s);
  const FlatWindow left = flat_window(kin, Side::kLeft, ev.heel_strike_l_s, ev.toe_off_l_s + T);
  HatCorrection c;
  ChainEvaluation e;
  double shift2 = 0, acc2 = 0;
  for (double t : times_s) {
    if (t < 0 || t >= T * (1 - 1e-9)) continue;  // one period: the stride's end is its start
    const Phase p = phase_at(ph, t);
    if (p.kind != PhaseKind::kSingleSupport) continue;
    const FlatWindow& w = p.root == Side::kRight ? right : left;
    const double tu = p.root == Side::kLeft && t < ev.heel_strike_l_s ? t + T : t;
    const double frac = w.off_s > w.on_s ? (tu - w.on_s) / (w.off_s - w.on_s) : 0.0;
    KinematicSample ks = kin.at(t);
    const double prior = cop_prior_rel_ankle_m(model.body.foot, ks.q[foot_of(p.root)], frac);
    const double cop0 = kinematic_cop_rel_ankle_m(model, ks, p.root, e);
    ks.hat_correction_m_s2 += Vec2(1.0, 0.0);  // the CoP is linear in the correction
    const double k = kinematic_cop_rel_ankle_m(model, ks, p.root, e) - cop0;
    const double wc = 1 / (options.cop_sd_m * options.cop_sd_m);
    const double wa = 1 / (options.hat_acc_sd_m_s2 * options.hat_acc_sd_m_s2);
    // Beyond three standard deviations the kinematics lack more than marker noise (no hip path,
    // say): the correction stops there and the CoP check reports what is left.
    const double limit = 3 * options.hat_acc_sd_m_s2;
    const double raw = k * wc * (prior - cop0) / (k * k * wc + wa);
    // No CoP where the kinematics leave the stance foot (almost) unloaded: nothing to correct.
    const double a = std::isfinite(raw) ? std::clamp(raw, -limit, limit) : 0.0;
    c.time_s.push_back(t);
    c.ax_m_s2.push_back(a);
    if (a != 0) shift2 += (k * a) * (k * a);
    acc2 += a * a;
  }
  if (!c.time_s.empty()) {
    c.rms_m_s2 = std::sqrt(acc2 / c.time_s.size());
    c.cop_shift_rms_m = std::sqrt(shift2 / c.time_s.size());
  }
  return c;
}

}  // namespace og
