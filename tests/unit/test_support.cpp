// The support policy's double-support split and the CoP-prior residual reduction, through core's
// own functions, each against an independent check.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "analysis/default_gait.hpp"
#include "core/chain_evaluation.hpp"
#include "core/cop_prior.hpp"
#include "core/inverse_dynamics.hpp"
#include "core/support.hpp"
#include "validation/force_plate_sets.hpp"

namespace og {
namespace {

struct WinterGait {
  Body body;
  GaitKinematics kin;
};

const WinterGait& winter() {
  static const WinterGait w = [] {
    const auto& g = api::default_gait();
    return WinterGait{scale_body(g.height_m, g.mass_kg, g.lengths, g.geometry),
                      GaitKinematics(g.angles, g.events, 6.0)};
  }();
  return w;
}

std::vector<double> hundred_samples(double stride_s) {
  std::vector<double> t;
  for (int k = 0; k < 100; ++k) t.push_back(stride_s * k / 100);
  return t;
}

// What a split does, computed the long way: the moments of the loop with the end force applied
// at the toe, the root foot's centre of pressure from its pivot moment, and the effort.
struct SplitOutcome {
  double effort_n2m2, cop_root_rel_ankle_m;
  Vec2 root_force_n;
};

SplitOutcome outcome(const ChainEvaluation& e, const Vec2& f) {
  const int n = e.chain->size();
  VecN Q = e.s.B * e.qdd - e.s.c;
  for (int p = 0; p < n; ++p) Q[p] -= perp(e.s.W[p]).dot(f);  // the toe is the end point
  const VecN M = moments_from_generalised(Q);
  SplitOutcome o{0, 0, e.total - f};
  for (int j = 0; j < n; ++j)
    if (e.chain->links[j].joint != JointKind::kGround) o.effort_n2m2 += M[j] * M[j];
  o.cop_root_rel_ankle_m = -e.s.joint_pos[1].x() + M[0] / o.root_force_n.y();
  return o;
}

// Over a dense grid of trailing-foot forces, the feasible one with the least effort (the
// constraints written out one by one) is where the foot-contact split lands.
TEST(FootContactSplit, IsTheLeastEffortForceTheFeetCanTransmit) {
  const Model model = make_model(winter().body, Preset::kFoot7);
  const auto& g = api::default_gait();
  const auto ph = phases(g.events);
  int checked = 0;
  for (const double pct : {2.0, 5.0, 51.0, 53.0, 56.0}) {
    const double t = pct / 100 * g.events.stride_time_s;
    const Phase phase = phase_at(ph, t);
    ASSERT_EQ(phase.kind, PhaseKind::kDoubleSupport) << pct;
    const KinematicSample ks = winter().kin.at(t);
    ChainEvaluation e;
    evaluate_chain(model, ks, phase.root, e);
    const Vec2 chosen = foot_contact_end_force(model, e, e.s.B * e.qdd - e.s.c, ks);
    const auto [lo, hi] = contact_interval_rel_ankle_m(model.body.foot, ks.q[foot_of(phase.root)]);
    const Vec2 F = e.total;
    // The grid (slack 0) holds the CoP within the contact exactly, as the split does: with a
    // millimetre's slack there, a grid point just outside the contact beat the split's optimum on
    // its bound (51 %, the chain's positions stretched: 6416.9 against 6420.5).
    const auto feasible = [&](const Vec2& f, double slack) {
      const SplitOutcome o = outcome(e, f);
      const double cop_slack = slack > 0 ? 1e-3 : 0.0;
      return f.y() >= -slack && f.y() <= F.y() + slack && std::abs(f.x()) <= 0.8 * f.y() + slack &&
             std::abs(F.x() - f.x()) <= 0.8 * (F.y() - f.y()) + slack &&
             o.cop_root_rel_ankle_m >= lo - cop_slack && o.cop_root_rel_ankle_m <= hi + cop_slack;
    };
    double best = std::numeric_limits<double>::infinity();
    constexpr int kGrid = 400;
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; j <= kGrid; ++j) {
        const Vec2 f(F.x() + (2.0 * i / kGrid - 1) * 0.8 * F.y(), F.y() * j / kGrid);
        if (feasible(f, 0)) best = std::min(best, outcome(e, f).effort_n2m2);
      }
    if (!std::isfinite(best)) continue;  // constraints dropped: no grid point to compare with
    ++checked;
    EXPECT_TRUE(feasible(chosen, 1e-6 * F.y())) << pct;
    EXPECT_LE(outcome(e, chosen).effort_n2m2, best * (1 + 1e-9)) << pct;
    EXPECT_GE(outcome(e, chosen).effort_n2m2, 0.98 * best) << pct;  // the grid's resolution
  }
  EXPECT_GE(checked, 3);
}

// The linear handover: the trailing foot carries its share of the vertical load exactly, and of
// the fore-aft forces that let neither foot slip, the one of least effort (a dense search over
// f_x at that share, the effort computed the long way).
TEST(LinearHandoverSplit, CarriesItsShareWithTheLeastEffortThatDoesNotSlip) {
  const Model model = make_model(winter().body, Preset::kFoot7);
  const auto& g = api::default_gait();
  const auto ph = phases(g.events);
  for (const double pct : {2.0, 5.0, 51.0, 53.0, 56.0})
    for (const double share : {0.0, 0.25, 0.6, 1.0}) {
      const double t = pct / 100 * g.events.stride_time_s;
      const Phase phase = phase_at(ph, t);
      const KinematicSample ks = winter().kin.at(t);
      ChainEvaluation e;
      evaluate_chain(model, ks, phase.root, e);
      const Vec2 f = linear_handover_end_force(model, e, e.s.B * e.qdd - e.s.c, ks, share);
      const Vec2 F = e.total;
      EXPECT_NEAR(f.y(), share * F.y(), 1e-9 * F.y()) << pct << " " << share;
      const auto slips = [&](double fx, double slack) {
        return std::abs(fx) > 0.8 * share * F.y() + slack ||
               std::abs(F.x() - fx) > 0.8 * (1 - share) * F.y() + slack;
      };
      double best = std::numeric_limits<double>::infinity();
      for (int i = 0; i <= 4000; ++i) {
        const double fx = F.x() + (2.0 * i / 4000 - 1) * 0.8 * F.y();
        if (!slips(fx, 0)) best = std::min(best, outcome(e, Vec2(fx, share * F.y())).effort_n2m2);
      }
      if (!std::isfinite(best)) {  // no fore-aft force holds both feet: the share of the total
        EXPECT_NEAR(f.x(), share * F.x(), 1e-9 * F.y()) << pct << " " << share;
        continue;
      }
      EXPECT_FALSE(slips(f.x(), 1e-6 * F.y())) << pct << " " << share;
      EXPECT_LE(outcome(e, f).effort_n2m2, best * (1 + 1e-9)) << pct << " " << share;
    }
}

// Holding the leading foot's CoP at a point: where that is feasible, the root CoP lands there
// (the long way, from the moments) and the floor and friction hold. Where it is not, the CoP is
// the reachable one nearest the held point: on the contact, the nearest of the points that can be
// held (found by holding each millimetre of the contact in turn); where none can, within
// kContactReachM past the contact and nearer it than the split without the hold.
TEST(FootContactSplit, AHeldCopIsKeptWhereTheFeetAllowIt) {
  const Model model = make_model(winter().body, Preset::kFoot7);
  const auto& g = api::default_gait();
  const auto ph = phases(g.events);
  const CopPrior prior(model.body.foot, winter().kin);
  // Winter's gait as measured, and with the CoP prior's HAT correction (which saturates late in
  // his double support).
  const HatCorrection c =
      estimate_hat_correction(model, winter().kin, hundred_samples(g.events.stride_time_s));
  const GaitKinematics corrected = winter().kin.with_hat_correction(c.time_s, c.ax_m_s2);
  int held = 0, nearest_on_contact = 0, past_contact = 0, released = 0;
  for (int k = 0; k < 200; ++k) {
    const double t = (k % 100) / 100.0 * g.events.stride_time_s;
    const Phase phase = phase_at(ph, t);
    if (phase.kind != PhaseKind::kDoubleSupport) continue;
    const KinematicSample ks = (k < 100 ? winter().kin : corrected).at(t);
    ChainEvaluation e;
    evaluate_chain(model, ks, phase.root, e);
    const VecN Q = e.s.B * e.qdd - e.s.c;
    const double th = ks.q[foot_of(phase.root)];
    const std::array<double, 2> contact = contact_interval_rel_ankle_m(model.body.foot, th);
    const double lo = contact[0], hi = contact[1];
    const double target = std::clamp(prior.rel_ankle_m(phase.root, t, th), lo, hi);
    const Vec2 f = foot_contact_end_force(model, e, Q, ks, target);
    const Vec2 F = e.total;
    const bool floor_and_friction = f.y() >= -1e-9 * F.y() && f.y() <= F.y() * (1 + 1e-9) &&
                                    std::abs(f.x()) <= 0.8 * f.y() + 1e-6 * F.y() &&
                                    std::abs(F.x() - f.x()) <= 0.8 * (F.y() - f.y()) + 1e-6 * F.y();
    EXPECT_TRUE(floor_and_friction) << k;
    const double cop = outcome(e, f).cop_root_rel_ankle_m;
    if (std::abs(cop - target) < 1e-6) {
      ++held;
      continue;
    }
    std::optional<double> nearest_holdable;
    for (double c = lo; c <= hi; c += 0.001) {
      const Vec2 fc = foot_contact_end_force(model, e, Q, ks, c);
      if (std::abs(outcome(e, fc).cop_root_rel_ankle_m - c) < 1e-6 &&
          (!nearest_holdable || std::abs(c - target) < std::abs(*nearest_holdable - target)))
        nearest_holdable = c;
    }
    if (nearest_holdable) {
      ++nearest_on_contact;
      EXPECT_NEAR(cop, *nearest_holdable, 0.0011) << k;
    } else {
      const Vec2 free = foot_contact_end_force(model, e, Q, ks);
      const auto past = [&](double c) { return std::max({lo - c, c - hi, 0.0}); };
      if (past(cop) <= kContactReachM + 1e-6) {
        ++past_contact;
        EXPECT_LE(past(cop), past(outcome(e, free).cop_root_rel_ankle_m) + 1e-6) << k;
      } else {  // out of reach: the split without the hold
        ++released;
        EXPECT_NEAR((f - free).norm(), 0.0, 1e-6 * F.y()) << k;
      }
    }
  }
  std::printf("held %d, nearest on the contact %d, within reach past it %d, released %d\n", held,
              nearest_on_contact, past_contact, released);
  // Most double-support samples keep the held CoP; where the CoP is moved, the contact and the
  // reach past it are both met.
  EXPECT_GE(held, 20);
  EXPECT_GE(nearest_on_contact, 1);
  EXPECT_GE(past_contact, 1);
  EXPECT_GE(held + nearest_on_contact + past_contact + released, 30);
}

TEST(FootContactSplit, ContactNarrowsFromTheSoleToTheHeelOrToe) {
  const Foot& foot = winter().body.foot;
  const double heel = foot.heel_m.x(), toe = foot.toe_m.x();
  const auto flat = contact_interval_rel_ankle_m(foot, 0.0);
  EXPECT_NEAR(flat[0], heel, 1e-12);
  EXPECT_NEAR(flat[1], toe, 1e-12);
  // On the heel: its region, the pad from the back of the heel a fixed share towards the toe.
  const auto on_heel = contact_interval_rel_ankle_m(foot, kFlatFootToleranceRad);
  const double heel_up = rotate(kFlatFootToleranceRad, foot.heel_m).x();
  const double toe_up = rotate(kFlatFootToleranceRad, foot.toe_m).x();
  EXPECT_NEAR(on_heel[0], heel_up, 1e-12);
  EXPECT_NEAR(on_heel[1], heel_up + kHeelRegionFraction * (toe_up - heel_up), 1e-12);
  const auto far_up = contact_interval_rel_ankle_m(foot, 3 * kFlatFootToleranceRad);
  EXPECT_GT(far_up[1] - far_up[0], 0.2 * (toe - heel));  // still the pad, not a point
  // Toes-down, the heel raised: the sole from where it is kSoleOnFloorM above the floor to the
  // toe; all of it while the heel is lower than that.
  for (const double deg : {-2.0, -5.0, -10.0, -30.0}) {
    const double th = deg * kPi / 180;
    const Vec2 h = rotate(th, foot.heel_m), t = rotate(th, foot.toe_m);
    const auto down = contact_interval_rel_ankle_m(foot, th);
    EXPECT_NEAR(down[1], t.x(), 1e-12) << deg;
    const double share = (down[0] - h.x()) / (t.x() - h.x());
    const double height_m = (1 - share) * (h.y() - t.y());  // the sole there, above the toe's level
    if (h.y() - t.y() <= kSoleOnFloorM)
      EXPECT_NEAR(share, 0.0, 1e-12) << deg;
    else
      EXPECT_NEAR(height_m, kSoleOnFloorM, 1e-12) << deg;
  }
  EXPECT_NEAR(contact_interval_rel_ankle_m(foot, -2.0 * kPi / 180)[0],
              rotate(-2.0 * kPi / 180, foot.heel_m).x(), 1e-12);
  EXPECT_GT(contact_interval_rel_ankle_m(foot, -10.0 * kPi / 180)[0], 0.5 * (heel + toe));
}

// The plates bear the contact out: wherever a foot's heel is raised and it carries more than 5 %
// BW, its measured CoP lies on the part of the rigid sole within kSoleOnFloorM of the floor, on
// Winter's right foot and on both of the child's.
TEST(FootContactSplit, APlateCopIsNeverUnderARaisedHeel) {
  int checked = 0;
  for (const auto& set : api::force_plate_sets()) {
    if (set.name == "winter1991") continue;  // no CoP
    const GaitKinematics kin(set.angles, set.events, 6.0);
    for (const Side side : {Side::kRight, Side::kLeft}) {
      const int i = static_cast<int>(side);
      if (set.cop_rel_ankle_x_m[i].empty()) continue;
      for (std::size_t k = 0; k + 1 < set.angles.time_s.size(); ++k) {
        const double cop = set.cop_rel_ankle_x_m[i][k];
        if (!std::isfinite(cop) || set.fy_n[i][k] < 0.05 * set.body.mass_kg * kGravity) continue;
        const double th = kin.at(set.angles.time_s[k]).q[foot_of(side)];
        if (th >= 0) continue;
        EXPECT_GE(cop, contact_interval_rel_ankle_m(set.body.foot, th)[0])
            << set.name << " side " << i << " sample " << k;
        ++checked;
      }
    }
  }
  EXPECT_GE(checked, 100);
}

// A fore-aft error in the HAT's acceleration, the kind marker noise makes (1.5 m/s^2 at four
// times the stride frequency, 2.4 mm of motion), is what the CoP prior takes out: the
// single-support moments with the error and the correction stay near those without the error.
TEST(CopPrior, TakesOutAnInjectedHatAccelerationError) {
  const Model model = make_model(winter().body, Preset::kFoot7);
  const auto& g = api::default_gait();
  const double T = g.events.stride_time_s;
  const std::vector<double> t = hundred_samples(T);
  std::vector<double> error(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) error[k] = 1.5 * std::sin(2 * kPi * 4 * t[k] / T);
  const GaitKinematics& clean = winter().kin;
  const GaitKinematics disturbed = clean.with_hat_correction(t, error);
  const auto corrected = [&](const GaitKinematics& k, const std::vector<double>& base) {
    const HatCorrection c = estimate_hat_correction(model, k, t);
    std::vector<double> total;
    for (std::size_t i = 0; i < c.time_s.size(); ++i)
      total.push_back(base.empty() ? c.ax_m_s2[i]
                                   : c.ax_m_s2[i] + 1.5 * std::sin(2 * kPi * 4 * c.time_s[i] / T));
    return clean.with_hat_correction(c.time_s, total);
  };
  const auto a = inverse_dynamics(model, clean, t, {});
  const auto b = inverse_dynamics(model, disturbed, t, {});
  const auto ca = inverse_dynamics(model, corrected(clean, {}), t, {});
  const auto cb = inverse_dynamics(model, corrected(disturbed, error), t, {});
  double raw = 0, left = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (a[k].phase != PhaseKind::kSingleSupport) continue;
    for (int j = 0; j < kJointCount; ++j) {
      raw += std::pow((b[k].moment_nm[j] - a[k].moment_nm[j]) / g.mass_kg, 2);
      left += std::pow((cb[k].moment_nm[j] - ca[k].moment_nm[j]) / g.mass_kg, 2);
      ++n;
    }
  }
  raw = std::sqrt(raw / n);
  left = std::sqrt(left / n);
  EXPECT_GT(raw, 0.3);          // the error matters
  EXPECT_LT(left, 0.25 * raw);  // and most of it is gone
}

// Double support: without a handover prior the correction is the single-support one
// interpolated; with it, the correction moves the body's CoP toward the linear handover, and each
// foot's vertical force comes nearer Winter's plate (the right foot, both double supports).
TEST(CopPrior, TheHandoverPriorBringsDoubleSupportNearerThePlate) {
  const Model model = make_model(winter().body, Preset::kFoot7);
  const auto& g = api::default_gait();
  const double T = g.events.stride_time_s;
  const std::vector<double> t = hundred_samples(T);
  CopPriorOptions interpolated;
  interpolated.handover_share_sd = 0;
  const HatCorrection without = estimate_hat_correction(model, winter().kin, t, interpolated);
  const HatCorrection with = estimate_hat_correction(model, winter().kin, t);
  ASSERT_EQ(without.time_s, with.time_s);
  const auto ph = phases(g.events);
  std::vector<double> single_t, single_a;
  for (std::size_t i = 0; i < with.time_s.size(); ++i)
    if (phase_at(ph, with.time_s[i]).kind == PhaseKind::kSingleSupport) {
      single_t.push_back(with.time_s[i]);
      single_a.push_back(with.ax_m_s2[i]);
      EXPECT_EQ(with.ax_m_s2[i], without.ax_m_s2[i]);  // single support is untouched
    }
  const auto lerp = [&](double x) {  // the single-support corrections, periodic
    const auto it = std::upper_bound(single_t.begin(), single_t.end(), x);
    const std::size_t b = it == single_t.end() ? 0 : it - single_t.begin();
    const std::size_t a = b == 0 ? single_t.size() - 1 : b - 1;
    const double tb = single_t[b] < x ? single_t[b] + T : single_t[b];
    const double ta = single_t[a] > x ? single_t[a] - T : single_t[a];
    return single_a[a] + (single_a[b] - single_a[a]) * (x - ta) / (tb - ta);
  };
  int moved = 0;
  for (std::size_t i = 0; i < with.time_s.size(); ++i) {
    if (phase_at(ph, with.time_s[i]).kind != PhaseKind::kDoubleSupport) continue;
    EXPECT_NEAR(without.ax_m_s2[i], lerp(with.time_s[i]), 1e-12) << i;
    EXPECT_LE(std::abs(with.ax_m_s2[i]), 3.0 + 1e-12) << i;
    if (std::abs(with.ax_m_s2[i] - without.ax_m_s2[i]) > 0.05) ++moved;
  }
  EXPECT_GE(moved, 5);
  const auto ds_error = [&](const HatCorrection& c) {
    InverseDynamicsOptions opt;
    opt.split = DoubleSupportSplit::kFootContact;
    const GaitKinematics k = winter().kin.with_hat_correction(c.time_s, c.ax_m_s2);
    const auto id = inverse_dynamics(model, k, g.angles.time_s, opt);
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i + 1 < id.size(); ++i)
      if (id[i].phase == PhaseKind::kDoubleSupport && std::isfinite(g.ref_fy_n[i])) {
        sum += std::pow((id[i].grf_n[0].y() - g.ref_fy_n[i]) / (g.mass_kg * kGravity), 2);
        ++n;
      }
    return std::sqrt(sum / n);
  };
  // Measured here (no HAT calibration, no held CoP): 0.176 -> 0.156 BW.
  EXPECT_LT(ds_error(with), 0.95 * ds_error(without));
}

// Each stance's prior, as a share of the way from the heel point to the toe point on the foot at
// its angle: 0 at heel strike, the heel region's front when the foot first lands flat, steadily on
// to the toe by the other foot's heel strike.
TEST(CopPrior, RunsFromTheHeelAtHeelStrikeToTheToeAtTheOtherHeelStrike) {
  const Foot& foot = winter().body.foot;
  const GaitKinematics& kin = winter().kin;
  const GaitEvents& e = kin.events();
  const CopPrior prior(foot, kin);
  for (const Side side : {Side::kRight, Side::kLeft}) {
    const double strike = side == Side::kRight ? 0.0 : e.heel_strike_l_s;
    const double other = side == Side::kRight ? e.heel_strike_l_s : e.stride_time_s;
    const auto progress = [&](double t) {
      const double tt = std::fmod(t, e.stride_time_s);
      const double th = kin.at(tt).q[foot_of(side)];
      const FootContacts c = foot.contacts_at(th);
      return (prior.rel_ankle_m(side, tt, th) - c.heel_m.x()) / (c.toe_m.x() - c.heel_m.x());
    };
    EXPECT_NEAR(progress(strike), 0.0, 1e-9);
    EXPECT_NEAR(progress(other - 1e-9), 1.0, 1e-6);
    double flat = strike;  // where the foot first lands flat
    while (kin.at(std::fmod(flat, e.stride_time_s)).q[foot_of(side)] > kFlatFootToleranceRad)
      flat += 1e-4;
    EXPECT_NEAR(progress(flat), kHeelRegionFraction, 0.01);
    const double rate = (1 - kHeelRegionFraction) / (other - flat);  // steady after foot flat
    for (double t = flat + 0.02; t < other; t += 0.05)
      EXPECT_NEAR(progress(t), kHeelRegionFraction + rate * (t - flat), 0.01) << t;
    double last = 0;
    for (double t = strike; t < other; t += 0.01) {
      EXPECT_GE(progress(t), last - 1e-9) << t;
      last = progress(t);
    }
  }
}

// The roll-over's forefoot end as docs/plantarflexor_peak.md's candidates set it: ending at 0.8 of
// the way at the other heel strike (its pace slower), or reaching no further than 0.8 (its pace
// the default's until it gets there, then held); either kept on the part of the sole on the
// floor, which with Winter's heel well up at the other heel strike starts ahead of 0.8.
TEST(CopPrior, TheRollOverEndsWhereItIsTold) {
  const Foot& foot = winter().body.foot;
  const GaitKinematics& kin = winter().kin;
  const double other = kin.events().heel_strike_l_s;
  const CopPrior toe(foot, kin), ends(foot, kin, 0.8), reaches(foot, kin, 1.0, 0.8);
  const auto fraction = [&](double x, double th) {
    const FootContacts c = foot.contacts_at(th);
    return (x - c.heel_m.x()) / (c.toe_m.x() - c.heel_m.x());
  };
  const auto progress = [&](const CopPrior& p, double t) {
    const double th = kin.at(t).q[foot_of(Side::kRight)];
    return fraction(p.rel_ankle_m(Side::kRight, t, th), th);
  };
  const double th_end = kin.at(other - 1e-9).q[foot_of(Side::kRight)];
  const double on_floor_from = fraction(contact_interval_rel_ankle_m(foot, th_end)[0], th_end);
  EXPECT_GT(on_floor_from, 0.8);
  EXPECT_NEAR(progress(ends, other - 1e-9), on_floor_from, 1e-6);
  EXPECT_NEAR(progress(reaches, other - 1e-9), on_floor_from, 1e-6);
  bool held = false;
  for (double t = 0.0; t < other; t += 0.01) {
    const double d = progress(toe, t);
    EXPECT_LE(progress(ends, t), d + 1e-9) << t;
    EXPECT_LE(progress(reaches, t), d + 1e-9) << t;
    if (d <= 0.8) {
      EXPECT_NEAR(progress(reaches, t), d, 1e-9) << t;
    }
    held = held || (d > 0.85 && std::abs(progress(reaches, t) - 0.8) < 1e-9);
  }
  EXPECT_TRUE(held);  // the default goes past 0.8 where the bound holds it
}

// Without a hip path the HAT's acceleration is not measured, so the correction may go further
// than marker noise would allow: Winter's gait with its hip paths taken away needs more than
// 3 m/s^2 in places, and gets up to the 6 m/s^2 of its wider uncertainty.
TEST(CopPrior, WithoutAHipPathTheCorrectionMayGoFurther) {
  const auto& g = api::default_gait();
  SegmentAngles a = g.angles;
  a.hip_x_m.clear(), a.hip_y_m.clear(), a.hip_l_x_m.clear(), a.hip_l_y_m.clear();
  const GaitKinematics no_hip(a, g.events, 6.0);
  const Model model = make_model(winter().body, Preset::kFoot7);
  const std::vector<double> t = hundred_samples(g.events.stride_time_s);
  const auto largest = [&](const CopPriorOptions& o) {
    double m = 0;
    for (double x : estimate_hat_correction(model, no_hip, t, o).ax_m_s2)
      m = std::max(m, std::abs(x));
    return m;
  };
  EXPECT_GT(largest({}), 3.0 + 1e-6);
  EXPECT_LE(largest({}), 6.0 + 1e-9);
  CopPriorOptions as_if_measured;
  as_if_measured.hat_acc_sd_without_hip_path_m_s2 = as_if_measured.hat_acc_sd_m_s2;
  EXPECT_LE(largest(as_if_measured), 3.0 + 1e-9);
  // With the hip paths, marker noise's 1 m/s^2: the limit stays 3.
  double with_hips = 0;
  for (double x : estimate_hat_correction(model, winter().kin, t).ax_m_s2)
    with_hips = std::max(with_hips, std::abs(x));
  EXPECT_LE(with_hips, 3.0 + 1e-9);
}

// A toe walker (Winter's gait with both feet turned 25 degrees toes-down: each lands on its
// forefoot and its heel never comes down) has no weight under the heel: the prior keeps to the part
// of the sole on the floor, where the roll-over alone would put it on a part up to 5.5 cm above it.
TEST(CopPrior, KeepsOffARaisedHeel) {
  const auto& g = api::default_gait();
  SegmentAngles a = g.angles;
  for (const int f : {kFootR, kFootL})
    for (double& th : a.angle_rad[f]) th -= 25.0 * kPi / 180;
  const GaitKinematics toe_walking(a, g.events, 6.0);
  const Foot& foot = winter().body.foot;
  const CopPrior prior(foot, toe_walking);
  const GaitEvents& e = g.events;
  int off_the_heel = 0;
  for (double t = 0; t < e.heel_strike_l_s; t += 0.01) {  // the right stance's roll-over
    const double th = toe_walking.at(t).q[kFootR];
    const Vec2 h = rotate(th, foot.heel_m), toe = rotate(th, foot.toe_m);
    const double share = (prior.rel_ankle_m(Side::kRight, t, th) - h.x()) / (toe.x() - h.x());
    EXPECT_LE((1 - share) * (h.y() - toe.y()), kSoleOnFloorM + 1e-9) << t;
    // The roll-over's own share: a quarter at the strike (the foot is flat at once), the toe at
    // the other heel strike.
    const double rolled = kHeelRegionFraction + (1 - kHeelRegionFraction) * t / e.heel_strike_l_s;
    if ((1 - rolled) * (h.y() - toe.y()) > 2 * kSoleOnFloorM) ++off_the_heel;
  }
  EXPECT_GE(off_the_heel, 10);
}

TEST(CopPrior, PriorRunsHeelToToe) {
  const Foot& foot = winter().body.foot;
  EXPECT_NEAR(cop_prior_rel_ankle_m(foot, 0.0, 0.0), foot.heel_m.x(), 1e-12);
  EXPECT_NEAR(cop_prior_rel_ankle_m(foot, 0.0, 1.0), foot.toe_m.x(), 1e-12);
  EXPECT_NEAR(cop_prior_rel_ankle_m(foot, 0.0, 2.0), foot.toe_m.x(), 1e-12);
  EXPECT_NEAR(cop_prior_rel_ankle_m(foot, 0.0, 0.5), 0.5 * (foot.heel_m.x() + foot.toe_m.x()),
              1e-12);
}

}  // namespace
}  // namespace og

namespace og {
namespace {

// inverse_dynamics() two ways on the same loads: top-down through the constrained chain
// (kinematics only, the foot-contact split), then bottom-up by Newton-Euler from each loaded foot,
// fed the top-down answer's own per-foot force and centre of pressure as if measured. The two
// formulations share only the kinematics, so every moment of a loaded leg must agree (foot7; paper6
// keeps the stance foot on the floor without its own dynamics, which the bottom-up foot has).
TEST(InverseDynamics, TopDownChainAndBottomUpNewtonEulerAgreeOnTheSameLoads) {
  {
    const Model model = make_model(winter().body, Preset::kFoot7);
    std::vector<double> t;
    for (int k = 0; k < 100; ++k) t.push_back(winter().kin.events().stride_time_s * k / 100);
    InverseDynamicsOptions top_down;
    top_down.split = DoubleSupportSplit::kFootContact;
    const auto a = inverse_dynamics(model, winter().kin, t, top_down);
    const auto loads = [&](double time) {
      const std::size_t i = static_cast<std::size_t>(
          std::distance(t.begin(), std::min_element(t.begin(), t.end(), [&](double x, double y) {
                          return std::abs(x - time) < std::abs(y - time);
                        })));
      MeasuredGrf m;
      const KinematicSample ks = winter().kin.at(time);
      for (const Side side : {Side::kRight, Side::kLeft}) {
        const int f = static_cast<int>(side);
        if (!std::isfinite(a[i].cop_rel_ankle_x_m[f])) continue;
        const double th = ks.q[foot_of(side)];
        const Foot& foot = model.body.foot;
        const double floor_y = std::min(rotate(th, foot.heel_m).y(), rotate(th, foot.toe_m).y());
        m[f] = MeasuredContact{a[i].grf_n[f], Vec2(a[i].cop_rel_ankle_x_m[f], floor_y)};
      }
      return m;
    };
    InverseDynamicsOptions bottom_up = top_down;
    bottom_up.measured = loads;
    const auto b = inverse_dynamics(model, winter().kin, t, bottom_up);
    int compared = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
      for (int f = 0; f < 2; ++f) {
        if (!b[i].bottom_up[f] || a[i].grf_n[f].y() < 0.05 * model.body.mass_kg * kGravity)
          continue;
        for (int j = 0; j < 3; ++j) {
          ++compared;
          EXPECT_NEAR(b[i].moment_nm[3 * f + j], a[i].moment_nm[3 * f + j], 1e-9)
              << "t=" << t[i] << " foot " << f << " joint " << j;
        }
      }
    EXPECT_GT(compared, 3 * 100);  // both stances, nearly every sample
  }
}

}  // namespace
}  // namespace og
