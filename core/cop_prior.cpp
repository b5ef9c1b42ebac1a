#include "cop_prior.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "chain_evaluation.hpp"
#include "periodic_lowpass.hpp"
#include "support.hpp"

namespace og {
namespace {

// The kinematic CoP of the root foot relative to its ankle with the whole load on it (single
// support; in double support the whole body's CoP); NaN where that load is under 5 % BW.
double kinematic_cop_rel_ankle_m(const Model& model, const KinematicSample& ks, Side root,
                                 ChainEvaluation& e) {
  evaluate_chain(model, ks, root, e);
  const VecN M = moments_from_generalised(e.s.B * e.qdd - e.s.c);
  return root_cop_rel_ankle_m(model, e, ks.q[foot_of(root)], e.total, M[0],
                              0.05 * model.body.mass_kg * kGravity);
}

}  // namespace

// When the foot first lands flat (within kFlatFootTolerance) between start and end; end if never.
double CopPrior::flat_from_s(const GaitKinematics& kin, Side side, double start, double end) {
  constexpr int kSteps = 200;
  const double T = kin.events().stride_time_s;
  for (int i = 0; i <= kSteps; ++i) {
    const double t = start + (end - start) * i / kSteps;
    if (kin.at(std::fmod(t, T)).q[foot_of(side)] <= kFlatFootToleranceRad) return t;
  }
  return end;
}

CopPrior::CopPrior(const Foot& foot, const GaitKinematics& kin, double roll_over_end_fraction,
                   double roll_over_limit_fraction)
    : foot_(foot),
      end_fraction_(roll_over_end_fraction),
      limit_fraction_(roll_over_limit_fraction) {
  const GaitEvents& e = kin.events();
  stride_s_ = e.stride_time_s;
  right_ = {0.0, flat_from_s(kin, Side::kRight, 0.0, e.toe_off_r_s), e.heel_strike_l_s};
  left_ = {e.heel_strike_l_s,
           flat_from_s(kin, Side::kLeft, e.heel_strike_l_s, e.toe_off_l_s + e.stride_time_s),
           e.stride_time_s};
}

double CopPrior::rel_ankle_m(Side side, double t, double foot_angle_rad) const {
  const Stance& s = side == Side::kRight ? right_ : left_;
  const double tu = side == Side::kLeft && t < s.strike_s ? t + stride_s_ : t;
  const auto share = [](double x, double from, double to) {
    return to > from ? std::clamp((x - from) / (to - from), 0.0, 1.0) : 1.0;
  };
  const double progress = tu < s.flat_s
                              ? kHeelRegionFraction * share(tu, s.strike_s, s.flat_s)
                              : kHeelRegionFraction + (end_fraction_ - kHeelRegionFraction) *
                                                          share(tu, s.flat_s, s.other_strike_s);
  return cop_prior_rel_ankle_m(foot_, foot_angle_rad, std::min(progress, limit_fraction_));
}

double cop_prior_rel_ankle_m(const Foot& foot, double foot_angle_rad, double progress) {
  const FootContacts p = foot.contacts_at(foot_angle_rad);
  const double rolled =
      p.heel_m.x() + (p.toe_m.x() - p.heel_m.x()) * std::clamp(progress, 0.0, 1.0);
  const auto [from, to] = contact_interval_rel_ankle_m(foot, foot_angle_rad);
  return std::clamp(rolled, std::min(from, to), std::max(from, to));
}

namespace {

struct CorrectionPoint {
  double t_s, ax_m_s2, cop_shift_m;
};

// A curve given at tau = k / (n - 1), read linearly at tau in [0, 1].
double on_grid(const std::vector<double>& curve, double tau) {
  const double x = std::clamp(tau, 0.0, 1.0) * static_cast<double>(curve.size() - 1);
  const std::size_t k = std::min(curve.size() - 2, static_cast<std::size_t>(x));
  return curve[k] + (x - static_cast<double>(k)) * (curve[k + 1] - curve[k]);
}

// Fuses the kinematic CoP of the root foot with a prior CoP at one sample.
class CopFusion {
 public:
  CopFusion(const Model& model, const CopPriorOptions& options)
      : model_(model),
        wa_(1 / (options.hat_acc_sd_m_s2 * options.hat_acc_sd_m_s2)),
        // Beyond correction_limit_sd (three) standard deviations the kinematics lack more than
        // marker noise (no hip path, say): the correction stops there and the CoP check reports
        // what is left.
        limit_(options.correction_limit_sd * options.hat_acc_sd_m_s2) {}

  // The correction that best reconciles the kinematic CoP with a prior one of standard deviation
  // sd_m, each weighted by its uncertainty, from a_mean (what is expected there without it).
  CorrectionPoint at(KinematicSample ks, Side root, double t, double prior_m, double sd_m,
                     double a_mean) {
    ks.hat_correction_m_s2 += Vec2(a_mean, 0.0);
    const double cop0 = kinematic_cop_rel_ankle_m(model_, ks, root, e_);
    ks.hat_correction_m_s2 += Vec2(1.0, 0.0);  // the CoP is linear in the correction
    const double k = kinematic_cop_rel_ankle_m(model_, ks, root, e_) - cop0;
    const double wc = 1 / (sd_m * sd_m);
    const double raw = a_mean + k * wc * (prior_m - cop0) / (k * k * wc + wa_);
    // No CoP where the kinematics leave the stance foot (almost) unloaded: nothing to correct.
    if (!std::isfinite(raw)) return {t, a_mean, 0.0};
    const double a = std::clamp(raw, -limit_, limit_);
    return {t, a, k * (a - a_mean)};
  }

  // Double support: where a linear load handover puts the body's CoP, relative to the leading
  // (root) ankle, and its standard deviation.
  std::pair<double, double> handover_prior(const KinematicSample& ks, const Phase& p, double t,
                                           const CopPrior& prior, const CopPriorOptions& o) {
    evaluate_chain(model_, ks, p.root, e_);
    const int n = e_.chain->size();
    const double ankle_x = e_.s.joint_pos[model_.preset == Preset::kFoot7 ? 1 : 0].x();
    const double trailing_toe = e_.s.joint_pos[n].x() - ankle_x;  // the chain's end point
    const double leading = prior.rel_ankle_m(p.root, t, ks.q[foot_of(p.root)]);
    const double tau = (t - p.start_s) / (p.end_s - p.start_s);
    double share = tau, share_sd = o.handover_share_sd;
    if (o.handover_trailing_share.size() >= 2) {
      share = 1 - on_grid(o.handover_trailing_share, tau);
      if (o.handover_share_sd_by_tau.size() == o.handover_trailing_share.size())
        share_sd = on_grid(o.handover_share_sd_by_tau, tau);
    }
    return {trailing_toe + share * (leading - trailing_toe),
            std::hypot(o.cop_sd_m, share_sd * (leading - trailing_toe))};
  }

  double limit_m_s2() const { return limit_; }

 private:
  const Model& model_;
  double wa_, limit_;
  ChainEvaluation e_;
};

// The single-support corrections (in time order) linearly interpolated at t, periodically.
struct Interpolated {
  double ax_m_s2;
  double bracket_max_abs_m_s2;  // the larger magnitude of the two corrections it lies between
};
Interpolated interpolated_ax(const std::vector<CorrectionPoint>& single, double t, double T) {
  const auto after = std::upper_bound(single.begin(), single.end(), t,
                                      [](double x, const CorrectionPoint& q) { return x < q.t_s; });
  const CorrectionPoint& b = after == single.end() ? single.front() : *after;
  const CorrectionPoint& a = after == single.begin() ? single.back() : *(after - 1);
  const double tb = b.t_s < t ? b.t_s + T : b.t_s, ta = a.t_s > t ? a.t_s - T : a.t_s;
  return {a.ax_m_s2 + (b.ax_m_s2 - a.ax_m_s2) * (t - ta) / (tb - ta),
          std::max(std::abs(a.ax_m_s2), std::abs(b.ax_m_s2))};
}

// The correction over the stride's samples low-passed as the kinematics are (periodic, zero lag).
std::vector<double> lowpassed(const std::vector<double>& t, const std::vector<double>& x, double T,
                              double cutoff_hz) {
  if (t.size() < 4 || !(cutoff_hz > 0)) return x;
  std::vector<double> tt = t, xx = x;
  tt.push_back(t.front() + T);
  xx.push_back(x.front());
  const PeriodicSignal s(resample_uniform(tt, xx, 4 * static_cast<int>(t.size())), T, cutoff_hz);
  std::vector<double> out;
  for (double ti : t) out.push_back(s.at(ti - t.front()).value);
  return out;
}

}  // namespace

HatCorrection estimate_hat_correction(const Model& model, const GaitKinematics& kin,
                                      const std::vector<double>& times_s,
                                      const CopPriorOptions& options) {
  const double T = kin.events().stride_time_s;
  const auto ph = phases(kin.events());
  const CopPrior prior(model.body.foot, kin, options.roll_over_end_fraction,
                       options.roll_over_limit_fraction);
  CopPriorOptions o = options;
  if (!kin.at(0.0).has_hip) o.hat_acc_sd_m_s2 = options.hat_acc_sd_without_hip_path_m_s2;
  CopFusion fusion(model, o);
  std::vector<double> in_stride;  // one period: the stride's end is its start
  for (double t : times_s)
    if (t >= 0 && t < T * (1 - 1e-9)) in_stride.push_back(t);
  std::vector<CorrectionPoint> single, all;
  for (double t : in_stride) {
    const Phase p = phase_at(ph, t);
    if (p.kind != PhaseKind::kSingleSupport) continue;
    const KinematicSample ks = kin.at(t);
    const double cop = prior.rel_ankle_m(p.root, t, ks.q[foot_of(p.root)]);
    single.push_back(fusion.at(ks, p.root, t, cop, options.cop_sd_m, 0.0));
  }
  all = single;
  // Double support: the interpolated correction is the mean, so that without a handover prior it
  // stays as it was and meets the single-support correction at both ends.
  for (double t : in_stride) {
    const Phase p = phase_at(ph, t);
    if (p.kind != PhaseKind::kDoubleSupport || single.empty()) continue;
    const Interpolated mean = interpolated_ax(single, t, T);
    const double a_mean = mean.ax_m_s2;
    // Where a single-support correction beside it reached its limit, the kinematics lack more
    // than marker noise there (no hip path, say): no prior can say more, so it stays.
    const bool saturated = mean.bracket_max_abs_m_s2 >= fusion.limit_m_s2() * (1 - 1e-9);
    if (!(options.handover_share_sd > 0) || saturated) {
      all.push_back({t, a_mean, 0.0});
      continue;
    }
    const KinematicSample ks = kin.at(t);
    const auto [cop, sd] = fusion.handover_prior(ks, p, t, prior, options);
    all.push_back(fusion.at(ks, p.root, t, cop, sd, a_mean));
  }
  std::sort(all.begin(), all.end(),
            [](const CorrectionPoint& x, const CorrectionPoint& y) { return x.t_s < y.t_s; });
  HatCorrection c;
  c.prior = prior;
  double shift2 = 0, acc2 = 0;
  for (const CorrectionPoint& q : all) {
    c.time_s.push_back(q.t_s);
    c.ax_m_s2.push_back(q.ax_m_s2);
    shift2 += q.cop_shift_m * q.cop_shift_m;
  }
  c.ax_m_s2 = lowpassed(c.time_s, c.ax_m_s2, T, options.correction_cutoff_hz);
  for (double a : c.ax_m_s2) acc2 += a * a;
  if (!c.time_s.empty()) {
    c.rms_m_s2 = std::sqrt(acc2 / c.time_s.size());
    c.cop_shift_rms_m = std::sqrt(shift2 / c.time_s.size());
  }
  return c;
}

}  // namespace og
