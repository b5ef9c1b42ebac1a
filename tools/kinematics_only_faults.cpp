// kinematics_only_faults [VARIANT...]: the diagnostic of docs/kinematics_only_faults.md. For every
// corpus leg with the lab's moments, kinematics only (foot7, the HAT calibrated and the CoP prior
// applied, as the analysis does) under each variant named: a double-support split, optionally
// "+HZ" for the HAT correction low-passed at HZ (default: the four splits, unfiltered). One
// markdown row per leg and variant:
//  - single- and double-support RMS against the lab (ankle / knee / hip, N m/kg);
//  - the plantarflexor peak: ours over the lab's, where each lies (% of the cycle), the vertical
//    GRF on that foot at each peak, ours and the plate's (BW), and the moment per unit vertical
//    load there (cm: the lever the CoP gives, foot inertia and fore-aft force aside);
//  - per joint the largest moment change between neighbouring samples (N m/kg/s), where it lies
//    (% of the cycle and the leg's phase, "switch" where the pair spans a support switch), and
//    at that pair what changed: the leg's vertical GRF (BW), its CoP (cm), the chain's root or
//    loop, the root pivot, the HAT correction (m/s^2, shown from 0.05);
//  - the handover: when (% of the cycle) the leg's vertical GRF first falls under 0.02 BW in the
//    double support that ends its stance, ours and the plate's ("—": not before its toe-off),
//    and its toe-off.
// Also: --trace STRIDE VARIANT (per sample), --share-curves (the plates' handover), --peak (the
// plantarflexor peak's parts), --consistency (the kinematics' vertical force against the
// plates', with each leg's largest rate), --edges VARIANT... (the stride's first and last
// samples' rates), --jump-line VARIANT... (each leg's largest rates against the labs'), --foreaft
// VARIANT... (each foot's fore-aft force against its plate in double support, leading and
// trailing), --push-off [HZ] (the vertical force over each push-off, the sum against the split),
// --forefoot FILE.c3d... (a C3D trial's TOE marker against where its plate's CoP ends).
// tools/kinematics_only_faults.sh and tools/plantarflexor_peak.sh write the tables.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "analysis/foot_floor_points.hpp"
#include "analysis/grf_plausibility.hpp"
#include "analysis/names.hpp"
#include "analysis/pipeline.hpp"
#include "api/request_json.hpp"
#include "core/cop_prior.hpp"
#include "core/coupled_split.hpp"
#include "core/foot_positions.hpp"
#include "core/hat_com_calibration.hpp"
#include "core/inverse_dynamics.hpp"
#include "core/support.hpp"
#include "core/vertical_force_deconvolution.hpp"
#include "formats/base64.hpp"
#include "formats/c3d_input.hpp"
#include "tools/table_cells.hpp"
#include "validation/force_plate_sets.hpp"

namespace {

using namespace og;

struct Run {
  std::vector<double> time_s;
  Body body;
  GaitKinematics kin;
  std::vector<InverseDynamicsSample> id;
  double hat_limit_m_s2 = INFINITY;  // the HAT correction's bound (CopPriorOptions)
};

// Candidate "share_prior": in double support both feet's loads from priors, each leg then solved
// bottom-up as from a plate: the trailing foot's share of the kinematics' vertical force from the
// plates' own handover curve (the corpus's double supports with both feet on plates, the lab
// being analysed left out), each foot at its CoP prior, its force pointing from there at the
// hips (an inverted pendulum's; the fore-aft force shared as the vertical load instead put the
// hip 0.3-0.5 N m/kg off). The inconsistency with the chain's total moment ends at the pelvis,
// as a lab's residual does.
constexpr int kShareGrid = 10;  // tau = k / 10
// Candidate "/vdeconv" (a suffix to any variant): the kinematics' vertical force deconvolved
// from their low-pass (core/vertical_force_deconvolution.hpp), on the HAT's vertical acceleration.
bool g_vertical_deconvolution = false;
// Candidates "/end:F" and "/reach:F" (suffixes to any variant, docs/plantarflexor_peak.md): the CoP
// prior's roll-over reaches the fraction F of the way from the heel point to the toe point at the
// other foot's heel strike, or goes at its default pace no further than F (default 1: the toe).
double g_roll_over_end_fraction = 1.0, g_roll_over_limit_fraction = 1.0;
// Candidate "/toe:F" (a suffix after any other): the model foot's toe point, the chain's end point
// and the prior's roll-over end, at the fraction F of the way from its heel point to Winter's toe
// point along the sole (a forefoot marker on the metatarsal heads, docs/plantarflexor_peak.md).
double g_toe_point_fraction = 1.0;
// The least share uncertainty the curve prior takes (at the ends the plates' spread is zero).
double kMinShareSd = 0.02;
using ShareCurve = std::array<double, kShareGrid + 1>;

double at_time(const std::vector<double>& t, const std::vector<double>& x, double u) {
  if (x.empty()) return NAN;
  const auto it = std::lower_bound(t.begin(), t.end(), u);
  if (it == t.begin()) return x.front();
  if (it == t.end()) return x.back();
  const std::size_t i = static_cast<std::size_t>(it - t.begin());
  const double w = (u - t[i - 1]) / (t[i] - t[i - 1]);
  return x[i - 1] + w * (x[i] - x[i - 1]);
}

// Mean trailing share over every double support of the corpus (labs other than `left_out`)
// where both feet are on plates throughout; also how many double supports it came from.
struct ShareStats {
  ShareCurve mean{}, sd{};
  int n = 0;
};

ShareStats share_stats(const std::string& left_out) {
  ShareCurve sum{}, sum2{};
  int n = 0;
  for (const auto& s : api::corpus_sets()) {
    if (s.lab == left_out || s.fy_n[0].empty() || s.fy_n[1].empty()) continue;
    const auto& e = s.events;
    const std::array<std::array<double, 3>, 2> ds{
        {{0.0, e.toe_off_l_s, 1.0}, {e.heel_strike_l_s, e.toe_off_r_s, 0.0}}};
    for (const auto& d : ds) {
      const int trail = static_cast<int>(d[2]);  // 1: left trails after the right heel strike
      ShareCurve c{};
      bool ok = true;
      for (int k = 0; k <= kShareGrid && ok; ++k) {
        const double u = d[0] + (d[1] - d[0]) * k / kShareGrid;
        const double tr = at_time(s.angles.time_s, s.fy_n[trail], u);
        const double ld = at_time(s.angles.time_s, s.fy_n[1 - trail], u);
        c[k] = tr / (tr + ld);
        ok = std::isfinite(c[k]) || k == 0 || k == kShareGrid;
      }
      const double mid = c[kShareGrid / 2];
      if (!ok || !(mid > 0.05 && mid < 0.95)) continue;
      c.front() = 1, c.back() = 0;
      for (int k = 0; k <= kShareGrid; ++k) sum[k] += c[k], sum2[k] += c[k] * c[k];
      ++n;
    }
  }
  ShareStats st;
  st.n = n;
  for (int k = 0; k <= kShareGrid; ++k) {
    st.mean[k] = n ? sum[k] / n : NAN;
    st.sd[k] =
        n > 1 ? std::sqrt(std::max(0.0, (sum2[k] - n * st.mean[k] * st.mean[k]) / (n - 1))) : NAN;
  }
  return st;
}

std::pair<ShareCurve, int> share_curve(const std::string& left_out) {
  const ShareStats st = share_stats(left_out);
  return {st.mean, st.n};
}

// single_support too ("prior_bottom_up"): the stance foot carries the kinematics' whole force at
// its CoP prior, bottom-up as well, so that no switch changes how a leg is solved.
MeasuredGrf share_prior_loads(const Model& model, const GaitKinematics& kin, const CopPrior& prior,
                              const ShareCurve& curve, bool single_support, double t) {
  MeasuredGrf m;
  const Phase p = phase_at(phases(kin.events()), t);
  if (p.kind != PhaseKind::kDoubleSupport) {
    if (!single_support) return m;
    const KinematicSample ks = kin.at(t);
    ChainEvaluation e;
    evaluate_chain(model, ks, p.root, e);
    const double th = ks.q[foot_of(p.root)];
    const Foot& foot = model.body.foot;
    const double floor_y = std::min(rotate(th, foot.heel_m).y(), rotate(th, foot.toe_m).y());
    m[static_cast<int>(p.root)] =
        MeasuredContact{e.total, Vec2(prior.rel_ankle_m(p.root, t, th), floor_y)};
    return m;
  }
  const double tau = std::clamp((t - p.start_s) / (p.end_s - p.start_s), 0.0, 1.0);
  const int k = std::min(kShareGrid - 1, static_cast<int>(tau * kShareGrid));
  const double w = tau * kShareGrid - k;
  const double share = curve[k] + w * (curve[k + 1] - curve[k]);
  const KinematicSample ks = kin.at(t);
  ChainEvaluation e;
  evaluate_chain(model, ks, p.root, e);
  const Side lead = p.root, trail = other(p.root);
  // Each foot's force points from its CoP at the hips (an inverted pendulum's), the fore-aft
  // rest of the kinematics' total shared as the vertical load is.
  std::array<Vec2, 2> f, cop;
  double fx_sum = 0;
  for (const auto& [side, frac] : {std::pair{trail, share}, std::pair{lead, 1 - share}}) {
    const int i = static_cast<int>(side);
    const double th = ks.q[foot_of(side)];
    const Foot& foot = model.body.foot;
    const double floor_y = std::min(rotate(th, foot.heel_m).y(), rotate(th, foot.toe_m).y());
    cop[i] = Vec2(prior.rel_ankle_m(side, t, th), floor_y);
    const double fy = frac * e.total.y();
    double fx = frac * e.total.x();
    if (ks.has_hip) {
      const Vec2 hips = 0.5 * (ks.hip_pos_m[0] + ks.hip_pos_m[1]);
      const Vec2 r = hips - (foot_positions(model.body, ks, side).ankle_m + cop[i]);
      fx = fy * r.x() / r.y();
    }
    f[i] = Vec2(fx, fy);
    fx_sum += fx;
  }
  for (const auto& [side, frac] : {std::pair{trail, share}, std::pair{lead, 1 - share}}) {
    const int i = static_cast<int>(side);
    f[i].x() += frac * (e.total.x() - fx_sum);
    m[i] = MeasuredContact{f[i], cop[i]};
  }
  return m;
}

// Candidate "fused_loads": each foot's load (force and CoP) from the analysis run with the HAT
// correction unbounded (the CoP where the kinematics and the prior put it together, however far
// the HAT's acceleration would have to move for it), and each leg then solved bottom-up from that
// load on the kinematics with the bounded correction: where the bound does not bind the two runs
// are the same and so is the result; where it binds, what the kinematics cannot reconcile within
// marker noise ends at the pelvis as a residual instead of in the split or the stance CoP.
std::vector<MeasuredGrf> loads_of(const Model& model, const std::vector<KinematicSample>& ks,
                                  const std::vector<InverseDynamicsSample>& id) {
  std::vector<MeasuredGrf> out(id.size());
  for (std::size_t i = 0; i < id.size(); ++i)
    for (const Side side : {Side::kRight, Side::kLeft}) {
      const int f = static_cast<int>(side);
      if (!(id[i].grf_n[f].y() > 0) || !std::isfinite(id[i].cop_rel_ankle_x_m[f])) continue;
      const double th = ks[i].q[foot_of(side)];
      const Foot& foot = model.body.foot;
      const double floor_y = std::min(rotate(th, foot.heel_m).y(), rotate(th, foot.toe_m).y());
      out[i][f] = MeasuredContact{id[i].grf_n[f], Vec2(id[i].cop_rel_ankle_x_m[f], floor_y)};
    }
  return out;
}

// Candidate "trailing_cop": the default split, but in double support the trailing foot's force
// acts where single support left its CoP (the kinematic CoP at the leading heel strike, kept as
// the same fraction of the way from heel to toe and within where the foot can bear weight as it
// rolls), not at its toe point (the chain's end point). The split is the foot-contact one with
// the end point's Jacobian taken there; it is handed to inverse dynamics as the trailing foot's
// load, so that the trailing leg bottom-up and the chain top-down see the same load at the same
// point.
//
// "trailing_cop_roll" (mode 2): the held point rolled on to the toe point by the trailing toe-off.
// "trailing_cop_behind" (mode 3): only where the whole body's CoP at that sample (the corrected
// kinematics' CoP were the trailing foot to carry everything) lies behind the trailing toe point,
// the trailing force acts there; elsewhere the default split, unchanged. Two feet that push down
// cannot put the body's CoP behind both of them, so there the default must move the leading
// foot's CoP behind the trailing foot (the first-sample cause, docs/kinematics_only_faults.md).
// "trailing_cop_unbound" (mode 4): as mode 3, but not where the HAT correction is at its bound:
// there the kinematics' CoP is not reconciled with the prior within marker noise.
double body_cop_on_trailing_foot(const Model& model, const KinematicSample& ks, Side trail) {
  ChainEvaluation e;
  evaluate_chain(model, ks, trail, e);
  return root_cop_rel_ankle_m(model, e, ks.q[foot_of(trail)], e.total,
                              moments_from_generalised(e.s.B * e.qdd - e.s.c)[0],
                              0.05 * model.body.mass_kg * kGravity);
}

std::optional<MeasuredContact> trailing_cop_load(const Model& model, const GaitKinematics& kin,
                                                 const CopPrior& prior, double t, int mode,
                                                 double hat_limit_m_s2) {
  const Phase p = phase_at(phases(kin.events()), t);
  if (p.kind != PhaseKind::kDoubleSupport) return std::nullopt;
  const Side lead = p.root, trail = other(p.root);
  const Foot& foot = model.body.foot;
  double frac = 1;
  if (mode >= 3) {
    const KinematicSample kt = kin.at(t);
    if (mode == 4 && std::abs(kt.hat_correction_m_s2.x()) >= hat_limit_m_s2 * (1 - 1e-6))
      return std::nullopt;
    const double th = kt.q[foot_of(trail)];
    const FootContacts c = foot.contacts_at(th);
    const double x = body_cop_on_trailing_foot(model, kt, trail);
    if (!(x < c.toe_m.x())) return std::nullopt;
    frac = (x - c.heel_m.x()) / (c.toe_m.x() - c.heel_m.x());
  } else {
    // Where single support left the trailing foot's CoP, as a fraction of its sole.
    const KinematicSample k0 = kin.at(p.start_s);
    const double th0 = k0.q[foot_of(trail)];
    const double x0 = body_cop_on_trailing_foot(model, k0, trail);
    const FootContacts c0 = foot.contacts_at(th0);
    frac = (x0 - c0.heel_m.x()) / (c0.toe_m.x() - c0.heel_m.x());
    if (!std::isfinite(frac)) frac = 1;
    if (mode == 2) frac += (1 - std::min(frac, 1.0)) * (t - p.start_s) / (p.end_s - p.start_s);
  }
  const KinematicSample ks = kin.at(t);
  const double th = ks.q[foot_of(trail)];
  const FootContacts c = foot.contacts_at(th);
  const auto [lo, hi] = contact_interval_rel_ankle_m(foot, th);
  const double x =
      std::clamp(c.heel_m.x() + std::clamp(frac, 0.0, 1.0) * (c.toe_m.x() - c.heel_m.x()),
                 std::min(lo, hi), std::max(lo, hi));
  const double w = (x - c.heel_m.x()) / (c.toe_m.x() - c.heel_m.x());
  const Vec2 r(x, c.heel_m.y() + w * (c.toe_m.y() - c.heel_m.y()));
  ChainEvaluation e;
  evaluate_chain(model, ks, lead, e);
  const VecN Q = e.s.B * e.qdd - e.s.c;
  const int n = e.chain->size();
  e.s.J(0, n - 1) = perp(r).x();
  e.s.J(1, n - 1) = perp(r).y();
  const double held = prior.rel_ankle_m(lead, t, ks.q[foot_of(lead)]);
  return MeasuredContact{foot_contact_end_force(model, e, Q, ks, held), r};
}

// Candidate "fx_load_ratio" (mode 5): the default split's vertical loads, but the fore-aft force
// shared between the feet as the vertical load is, F_x,i / F_y,i the same on both feet (each foot
// as far into its friction cone, the feet's forces parallel to the total). Least effort instead
// points each foot's force along its leg, the leading one braking more than its plate on all 12
// strides. Both feet are on the floor, so the fore-aft forces moved between them have no lever
// about the floor: the leading CoP stays nearly where the default put it.
// "fx_load_ratio_half" (mode 6): halfway between the default's fore-aft share and that one.
// "fx_vpp[:H]" (mode 7): the default's vertical loads, the trailing foot's force pointing from its
// toe point at a point H m above the whole body's centre of mass (a virtual pivot, Maus et al.
// 2010; the feet's forces in walking cross near one above the CoM, Gruben & Boehm 2012), the
// leading foot's the rest of the kinematics' total.
// "fx_vpp_both[:H]" (mode 8): both feet's forces aimed at that point as nearly as the total allows
// (least squares on the two fore-aft forces, the leading one from its held CoP): the mean of the
// trailing force's aim and the total less the leading force's aim.
double kVppAboveComM = 0;
std::optional<MeasuredContact> fx_ratio_load(const Model& model, const GaitKinematics& kin,
                                             const CopPrior& prior, double t, int mode) {
  const Phase p = phase_at(phases(kin.events()), t);
  if (p.kind != PhaseKind::kDoubleSupport) return std::nullopt;
  const Side lead = p.root;
  const KinematicSample ks = kin.at(t);
  ChainEvaluation e;
  evaluate_chain(model, ks, lead, e);
  const VecN Q = e.s.B * e.qdd - e.s.c;
  const int n = e.chain->size();
  const double held = prior.rel_ankle_m(lead, t, ks.q[foot_of(lead)]);
  Vec2 f = foot_contact_end_force(model, e, Q, ks, held);
  if (!(e.total.y() > 0) || !(f.y() > 0) || !(f.y() < e.total.y())) return std::nullopt;
  if (mode >= 7) {
    Vec2 com(0, 0);
    double m = 0;
    for (int k = 0; k < n; ++k) {
      com += e.chain->links[k].body.mass_kg * e.s.com_pos[k];
      m += e.chain->links[k].body.mass_kg;
    }
    const Vec2 d = com / m + Vec2(0, kVppAboveComM) - e.s.joint_pos[n];
    f.x() = f.y() * d.x() / d.y();
    if (mode == 8) {
      // foot7's pivot is on the floor: the leading CoP at the floor, held from its ankle
      const Vec2 dl = com / m + Vec2(0, kVppAboveComM) - Vec2(e.s.joint_pos[1].x() + held, 0);
      const double lead_x = (e.total.y() - f.y()) * dl.x() / dl.y();
      f.x() = 0.5 * (f.x() + e.total.x() - lead_x);
    }
    return MeasuredContact{f, e.s.W[n - 1]};
  }
  const double ratio_x = e.total.x() * f.y() / e.total.y();
  f.x() = mode == 6 ? 0.5 * (f.x() + ratio_x) : ratio_x;
  return MeasuredContact{f, e.s.W[n - 1]};
}

std::array<double, 3> corpus_lab_largest_rate();

// Candidate "coupled[:C]" (docs/kinematics_only_faults.md, "The split over a whole double support
// at once"): the foot-contact split solved over each double support jointly with its
// single-support neighbours, a moment step costing C (default 1) x (sigma_j / (r_j dt))^2 per
// squared N m against the effort's 1: r_j the labs' own largest rate on the corpus per joint (the
// evidence of how fast a walking moment changes), sigma_j the stated kinematics-only double-support
// uncertainty (docs/model.md §7, foot7: 0.655 / 0.914 / 1.063 N m/kg), so that a rate at the labs'
// largest costs as much as a moment at the uncertainty the response already states.
constexpr std::array<double, 3> kStatedDoubleSupportNmPerKg{0.655, 0.914, 1.063};
// "coupled_unbound[:C]": as coupled, but no step into or out of a sample where the HAT correction
// is at its bound (trailing_cop_unbound's test) is counted: there the kinematics' moment balance,
// not the split, is at fault. "coupled_contact[:C]": as coupled, but the leading CoP anywhere on
// its contact instead of held at the prior, so that the coupling may move it.
std::vector<MeasuredGrf> coupled_loads(const Model& model, const GaitKinematics& kin,
                                       const std::vector<double>& times,
                                       const InverseDynamicsOptions& opt, double coupling,
                                       double unbound_hat_limit_m_s2, bool hold_cop) {
  static const std::array<double, 3> rates = corpus_lab_largest_rate();
  const std::vector<KinematicSample> samples = kin.sample(times);
  std::vector<std::array<double, kJointCount>> foot_contact;
  for (const auto& s : inverse_dynamics(model, kin, times, samples, opt))
    foot_contact.push_back(s.moment_nm);
  CoupledSplitOptions co;
  co.rate_nm_per_kg_s = rates;
  co.moment_scale_nm_per_kg = kStatedDoubleSupportNmPerKg;
  co.coupling = coupling;
  co.hold_cop_at_prior = hold_cop;
  if (std::isfinite(unbound_hat_limit_m_s2))
    for (const auto& ks : samples)
      co.uncoupled.push_back(std::abs(ks.hat_correction_m_s2.x()) >=
                             unbound_hat_limit_m_s2 * (1 - 1e-6));
  return coupled_trailing_loads(model, kin, times, samples, foot_contact,
                                opt.cop_prior ? &*opt.cop_prior : nullptr, co);
}

// As validation/support_validation.cpp's run(): kinematics only with the CoP prior.
Run run(const api::ForcePlateSet& set, DoubleSupportSplit split, double correction_cutoff_hz,
        double kinematics_cutoff_hz = 6.0, int share_prior = 0, int curve_prior = 0,
        double limit_sd = 3.0, double loads_limit_sd = 0.0, int trailing_cop = 0,
        double coupling = -1, int coupled_unbound = 0) {
  Run r{set.angles.time_s, {}, GaitKinematics(set.angles, set.events, kinematics_cutoff_hz), {}};
  r.time_s.pop_back();
  Body body = set.body;
  if (g_toe_point_fraction != 1.0)
    body.foot.toe_m =
        body.foot.heel_m + g_toe_point_fraction * (body.foot.toe_m - body.foot.heel_m);
  r.body = with_hat_com_offset(body,
                               calibrate_hat_com(body, Preset::kFoot7, r.kin, r.time_s).offset_x_m);
  const Model model = make_model(r.body, Preset::kFoot7);
  if (g_vertical_deconvolution)
    r.kin = r.kin.with_hat_vertical_correction(
        r.time_s, hat_vertical_correction(model, r.kin, r.time_s, kinematics_cutoff_hz));
  InverseDynamicsOptions opt;
  opt.split = split;
  CopPriorOptions prior_options;
  prior_options.correction_cutoff_hz = correction_cutoff_hz;
  if (curve_prior) {
    // The HAT correction's double-support prior from the plates' own handover curve (the lab
    // analysed left out), its share uncertainty the plates' spread about it (1), or the
    // default's constant one (2).
    const ShareStats st = share_stats(set.lab);
    prior_options.handover_trailing_share.assign(st.mean.begin(), st.mean.end());
    if (curve_prior == 1) {
      prior_options.handover_share_sd_by_tau.assign(st.sd.begin(), st.sd.end());
      for (double& v : prior_options.handover_share_sd_by_tau) v = std::max(v, kMinShareSd);
    }
  }
  prior_options.correction_limit_sd = limit_sd;
  prior_options.roll_over_end_fraction = g_roll_over_end_fraction;
  prior_options.roll_over_limit_fraction = g_roll_over_limit_fraction;
  r.hat_limit_m_s2 =
      limit_sd * (r.kin.at(0.0).has_hip ? prior_options.hat_acc_sd_m_s2
                                        : prior_options.hat_acc_sd_without_hip_path_m_s2);
  const HatCorrection c = estimate_hat_correction(model, r.kin, r.time_s, prior_options);
  if (loads_limit_sd > 0) {
    CopPriorOptions unbounded = prior_options;
    unbounded.correction_limit_sd = loads_limit_sd;
    const HatCorrection u = estimate_hat_correction(model, r.kin, r.time_s, unbounded);
    const GaitKinematics ku = r.kin.with_hat_correction(u.time_s, u.ax_m_s2);
    InverseDynamicsOptions uo = opt;
    uo.cop_prior = u.prior;
    opt.measured_at_times =
        loads_of(model, ku.sample(r.time_s), inverse_dynamics(model, ku, r.time_s, uo));
  }
  r.kin = r.kin.with_hat_correction(c.time_s, c.ax_m_s2);
  opt.cop_prior = c.prior;
  if (trailing_cop)
    opt.measured = [&](double t) {
      MeasuredGrf m;
      const Phase p = phase_at(phases(r.kin.events()), t);
      m[static_cast<int>(other(p.root))] =
          trailing_cop >= 5
              ? fx_ratio_load(model, r.kin, *c.prior, t, trailing_cop)
              : trailing_cop_load(model, r.kin, *c.prior, t, trailing_cop, r.hat_limit_m_s2);
      return m;
    };
  if (share_prior) {
    const ShareCurve curve = share_curve(set.lab).first;
    opt.measured = [&, curve](double t) {
      return share_prior_loads(model, r.kin, *c.prior, curve, share_prior > 1, t);
    };
  }
  if (coupling >= 0)
    opt.measured_at_times =
        coupled_loads(model, r.kin, r.time_s, opt, coupling,
                      coupled_unbound == 1 ? r.hat_limit_m_s2 : INFINITY, coupled_unbound != 2);
  r.id = inverse_dynamics(model, r.kin, r.time_s, opt);
  return r;
}

const char* leg_phase(const GaitEvents& ev, Side side, double t) {
  const Phase p = phase_at(phases(ev), t);
  if (p.kind == PhaseKind::kDoubleSupport) return "DS";
  return p.root == side ? "SS" : "swing";
}

struct Leg {
  const api::ForcePlateSet& set;
  const Run& r;
  Side side;
  int f;
  double mass, bw, T;
  double ours(int j, std::size_t i) const { return r.id[i].moment_nm[3 * f + j] / mass; }
  double lab(int j, std::size_t i) const { return set.moment_nm[f][j][i] / mass; }
  double pct(double t) const { return 100 * t / T; }
};

std::string rms_cells(const Leg& g, const char* phase) {
  std::string out;
  for (int j = 0; j < 3; ++j) {
    double s = 0;
    int n = 0;
    for (std::size_t i = 0; i < g.r.time_s.size(); ++i) {
      if (std::string(leg_phase(g.set.events, g.side, g.r.time_s[i])) != phase) continue;
      const double d = g.ours(j, i) - g.lab(j, i);
      if (std::isfinite(d)) s += d * d, ++n;
    }
    out += (j ? " / " : "") + f2(n ? std::sqrt(s / n) : NAN);
  }
  return out;
}

std::string peak_cells(const Leg& g) {
  std::size_t io = 0, il = 0;
  for (std::size_t i = 0; i < g.r.time_s.size(); ++i) {
    if (g.ours(0, i) > g.ours(0, io)) io = i;
    if (std::isfinite(g.lab(0, i)) && !(g.lab(0, i) <= g.lab(0, il))) il = i;
  }
  const bool plate = !g.set.fy_n[g.f].empty();
  const double fy_plate = plate ? g.set.fy_n[g.f][il] / g.bw : NAN;
  const double fy_ours = g.r.id[io].grf_n[g.f].y() / g.bw;
  // The moment per unit vertical load (m): the lever the CoP gives, foot inertia and fore-aft
  // force aside; ours at our peak, the lab's at its peak.
  const double lever_ours = g.ours(0, io) / (fy_ours * kGravity);
  const double lever_lab = g.lab(0, il) / (fy_plate * kGravity);
  return f2(g.ours(0, io) / g.lab(0, il)) + " | " + f0(g.pct(g.r.time_s[io])) + " / " +
         f0(g.pct(g.r.time_s[il])) + " | " + f2(fy_ours) + " / " + f2(fy_plate) + " | " +
         f2(100 * lever_ours) + " / " + f2(100 * lever_lab);
}

// The plantarflexor peak taken apart at our peak's sample (docs/plantarflexor_peak.md): the
// moment is the vertical force times the CoP's lever about the ankle (Fy x) plus the rest (the
// fore-aft force times the ankle's height, the foot's weight and inertia); the plate's vertical
// force and CoP at the same sample, and the lab's moment there minus the plate's Fy x. Last, the
// peak ratio with the plate's vertical force in our Fy x (our CoP and rest kept): how much of the
// excess the vertical force alone makes.
std::string peak_parts_cells(const Leg& g) {
  std::size_t io = 0, il = 0;
  for (std::size_t i = 0; i < g.r.time_s.size(); ++i) {
    if (g.ours(0, i) > g.ours(0, io)) io = i;
    if (std::isfinite(g.lab(0, i)) && !(g.lab(0, i) <= g.lab(0, il))) il = i;
  }
  const auto& s = g.r.id[io];
  const double fy = s.grf_n[g.f].y() / g.mass, x = s.cop_rel_ankle_x_m[g.f];
  // A C3D stride's plates read 0 where the foot stands off them, and its lab moment is nan
  // there: the plate's cells at such a sample are not a measurement (RBWH's left, whose peak of
  // ours lies on the stride's first sample, before its foot reaches a plate).
  const bool on_plate = std::isfinite(g.lab(0, io));
  const bool cop = on_plate && !g.set.cop_rel_ankle_x_m[g.f].empty();
  const double pfy = on_plate ? g.set.fy_n[g.f][io] / g.mass : NAN;
  const double px = cop ? g.set.cop_rel_ankle_x_m[g.f][io] : NAN;
  const double ours_rest = g.ours(0, io) - fy * x, lab_rest = g.lab(0, io) - pfy * px;
  return f2(g.ours(0, io)) + " / " + f2(g.lab(0, il)) + " | " + f2(g.ours(0, io) / g.lab(0, il)) +
         " | " + f0(g.pct(g.r.time_s[io])) + " / " + f0(g.pct(g.r.time_s[il])) + " | " +
         f2(fy / kGravity) + " / " + f2(pfy / kGravity) + " | " + f0(100 * x) + " / " +
         f0(100 * px) + " | " + f2(fy * x) + " / " + f2(pfy * px) + " | " + f2(ours_rest) + " / " +
         f2(lab_rest) + " | " + f2((pfy * x + ours_rest) / g.lab(0, il));
}

// The largest jump of joint j and what changed across it.
std::string jump_cell(const Leg& g, int j) {
  std::size_t best = 0;
  double rate = 0;
  for (std::size_t i = 0; i + 1 < g.r.time_s.size(); ++i) {
    const double v =
        std::abs(g.ours(j, i + 1) - g.ours(j, i)) / (g.r.time_s[i + 1] - g.r.time_s[i]);
    if (v > rate) rate = v, best = i;
  }
  const auto& a = g.r.id[best];
  const auto& b = g.r.id[best + 1];
  const double ta = g.r.time_s[best], tb = g.r.time_s[best + 1];
  const std::string pa = leg_phase(g.set.events, g.side, ta),
                    pb = leg_phase(g.set.events, g.side, tb);
  std::string where = pa == pb ? pa : "switch " + pa + ">" + pb;
  std::string what = "dFy " + f2((b.grf_n[g.f].y() - a.grf_n[g.f].y()) / g.bw);
  const double dcop = b.cop_rel_ankle_x_m[g.f] - a.cop_rel_ankle_x_m[g.f];
  if (std::isfinite(dcop)) what += ", dCoP " + f0(100 * dcop);
  if (a.root != b.root) what += ", root";
  if (a.loop_closed != b.loop_closed) what += ", loop";
  if (a.pivot != b.pivot) what += ", pivot";
  const double dhat =
      g.r.kin.at(tb).hat_correction_m_s2.x() - g.r.kin.at(ta).hat_correction_m_s2.x();
  if (std::abs(dhat) >= 0.05) what += ", dHAT " + f2(dhat);
  // The correction at its bound at either sample: the kinematics' CoP is not reconciled there.
  const double hat_max = std::max(std::abs(g.r.kin.at(ta).hat_correction_m_s2.x()),
                                  std::abs(g.r.kin.at(tb).hat_correction_m_s2.x()));
  if (hat_max >= g.r.hat_limit_m_s2 * (1 - 1e-6)) what += ", HAT bound";
  return f0(rate) + " at " + f0(g.pct(0.5 * (ta + tb))) + " % " + where + " (" + what + ")";
}

// When the leg's vertical load first falls under 0.02 BW in the double support that ends its
// stance (ours / the plate's), and its toe-off, % of the cycle.
std::string handover_cell(const Leg& g) {
  const GaitEvents& e = g.set.events;
  const double from = g.side == Side::kRight ? e.heel_strike_l_s : 0.0;
  const double to = g.side == Side::kRight ? e.toe_off_r_s : e.toe_off_l_s;
  double ours = NAN, plate = NAN;
  for (std::size_t i = 0; i < g.r.time_s.size(); ++i) {
    const double t = g.r.time_s[i];
    if (t < from || t > to) continue;
    if (std::isnan(ours) && g.r.id[i].grf_n[g.f].y() < 0.02 * g.bw) ours = g.pct(t);
    if (!g.set.fy_n[g.f].empty() && std::isnan(plate) && g.set.fy_n[g.f][i] < 0.02 * g.bw)
      plate = g.pct(t);
  }
  return f0(ours) + " / " + f0(plate) + " / " + f0(g.pct(to));
}

// Each argument a split, optionally "+HZ" (the HAT correction low-passed at HZ) and "@HZ" (the
// kinematics' own low-pass cutoff, 6 Hz as the analysis's default filter_cutoff_hz).
struct Variant {
  DoubleSupportSplit split;
  double cutoff_hz;
  std::string name;
  double kinematics_hz = 6.0;
  int share_prior = 0;  // 1: share_prior, 2: prior_bottom_up
  int curve_prior = 0;  // 1: curve_prior, 2: curve_prior_flat
  double min_share_sd = 0.02;
  double limit_sd = 3.0;       // "limit:SD": the HAT correction's bound, in its SD
  double loads_limit_sd = 0;   // "fused_loads[:SD]": the loads from a run bounded there
  int trailing_cop = 0;        // 1: "trailing_cop", 2: ..._roll, 3: ..._behind, 4: ..._unbound,
                               // 5: "fx_load_ratio", 6: "fx_load_ratio_half", 7: "fx_vpp"
  double vpp_above_com_m = 0;  // "fx_vpp:H"
  bool vertical_deconvolution = false;    // "/vdeconv"
  double roll_over_end_fraction = 1.0;    // "/end:F"
  double roll_over_limit_fraction = 1.0;  // "/reach:F"
  double toe_point_fraction = 1.0;        // "/toe:F"
  double coupling = -1;                   // "coupled[:C]": the whole double support at once
  int coupled_unbound = 0;                // 1: "coupled_unbound[:C]", 2: "coupled_contact[:C]"
};

// Runs one variant on one stride: its tool-wide switches set first, so that every mode runs a
// variant the same way.
Run run_variant(const api::ForcePlateSet& set, const Variant& v) {
  kMinShareSd = v.min_share_sd;
  kVppAboveComM = v.vpp_above_com_m;
  g_vertical_deconvolution = v.vertical_deconvolution;
  g_roll_over_end_fraction = v.roll_over_end_fraction;
  g_roll_over_limit_fraction = v.roll_over_limit_fraction;
  g_toe_point_fraction = v.toe_point_fraction;
  return run(set, v.split, v.cutoff_hz, v.kinematics_hz, v.share_prior, v.curve_prior, v.limit_sd,
             v.loads_limit_sd, v.trailing_cop, v.coupling, v.coupled_unbound);
}

// Calls row(v, g) for every corpus leg g with the lab's moments under every variant v (each stride
// run once per variant).
template <class Row>
void for_each_lab_leg(const std::vector<Variant>& splits, Row row) {
  for (const auto& set : api::corpus_sets())
    for (const Variant& v : splits) {
      if (set.moment_nm[0][0].empty() && set.moment_nm[1][0].empty()) continue;
      const Run r = run_variant(set, v);
      for (const Side side : {Side::kRight, Side::kLeft}) {
        const int f = static_cast<int>(side);
        if (set.moment_nm[f][0].empty()) continue;
        row(v, Leg{set, r, side, f, r.body.mass_kg, r.body.mass_kg * kGravity,
                   set.events.stride_time_s});
      }
    }
}

std::vector<Variant> variants(int argc, char** argv, int first) {
  std::vector<Variant> out;
  for (int a = first; a < argc; ++a) {
    std::string arg = argv[a];
    // "/toe:F" last of all: the model foot's toe point.
    const auto toe_at = arg.find("/toe:");
    const double toe_fraction =
        toe_at == std::string::npos ? 1.0 : std::stod(arg.substr(toe_at + 5));
    if (toe_at != std::string::npos) arg.resize(toe_at);
    // "/end:F" or "/reach:F" last: the roll-over's forefoot end.
    const auto end_at = arg.find("/end:"), limit_at = arg.find("/reach:");
    const auto roll_at = std::min(end_at, limit_at);
    const double roll_fraction =
        roll_at == std::string::npos ? 1.0 : std::stod(arg.substr(arg.find(':', roll_at) + 1));
    if (roll_at != std::string::npos) arg.resize(roll_at);
    const std::string suffix = "/vdeconv";
    const bool vd = arg.size() > suffix.size() &&
                    arg.compare(arg.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (vd) arg.resize(arg.size() - suffix.size());
    const std::size_t before = out.size();
    const auto at = arg.find('@');
    const double khz = at == std::string::npos ? 6.0 : std::stod(arg.substr(at + 1));
    const std::string base = arg.substr(0, at);
    const auto plus = base.find('+');
    const double hz = plus == std::string::npos ? 0.0 : std::stod(base.substr(plus + 1));
    if (base.rfind("coupled", 0) == 0) {
      Variant v{DoubleSupportSplit::kFootContact, hz, arg, khz};
      const auto c = base.find(':');
      v.coupling = c == std::string::npos ? 1.0 : std::stod(base.substr(c + 1));
      v.coupled_unbound = base.rfind("coupled_unbound", 0) == 0   ? 1
                          : base.rfind("coupled_contact", 0) == 0 ? 2
                                                                  : 0;
      out.push_back(v);
    } else if (base.rfind("fx_load_ratio", 0) == 0) {
      Variant v{DoubleSupportSplit::kFootContact, hz, arg, khz};
      v.trailing_cop = base == "fx_load_ratio_half" ? 6 : 5;
      out.push_back(v);
    } else if (base.rfind("fx_vpp", 0) == 0) {
      Variant v{DoubleSupportSplit::kFootContact, 0.0, arg, khz};
      v.trailing_cop = base.rfind("fx_vpp_both", 0) == 0 ? 8 : 7;
      const auto c = base.find(':');  // fx_vpp:H, the pivot's height above the CoM (m)
      v.vpp_above_com_m = c == std::string::npos ? 0.0 : std::stod(base.substr(c + 1));
      out.push_back(v);
    } else if (base.rfind("trailing_cop", 0) == 0) {
      Variant v{DoubleSupportSplit::kFootContact, hz, arg, khz};
      v.trailing_cop = base == "trailing_cop"          ? 1
                       : base == "trailing_cop_roll"   ? 2
                       : base == "trailing_cop_behind" ? 3
                                                       : 4;
      out.push_back(v);
    } else if (base.rfind("limit:", 0) == 0 || base.rfind("fused_loads", 0) == 0) {
      const auto c = base.find(':');
      Variant v{DoubleSupportSplit::kFootContact, hz, arg, khz};
      const double sd = c == std::string::npos ? INFINITY : std::stod(base.substr(c + 1));
      (base[0] == 'l' ? v.limit_sd : v.loads_limit_sd) = sd;
      out.push_back(v);
    } else if (base.rfind("curve_prior", 0) == 0) {
      const auto c = base.find(':');  // curve_prior:SD, the least share uncertainty
      out.push_back({DoubleSupportSplit::kFootContact, hz, arg, khz, 0,
                     base.rfind("curve_prior_flat", 0) == 0 ? 2 : 1,
                     c == std::string::npos ? 0.02 : std::stod(base.substr(c + 1))});
    } else if (base == "share_prior" || base == "prior_bottom_up")
      out.push_back(
          {DoubleSupportSplit::kFootContact, 0.0, arg, khz, base == "share_prior" ? 1 : 2});
    else if (const auto s = api::parse_split(base.substr(0, plus)))
      out.push_back({*s, hz, arg, khz});
    if (vd && out.size() > before)
      out.back().vertical_deconvolution = true, out.back().name += suffix;
    if (roll_at != std::string::npos && out.size() > before) {
      (roll_at == end_at ? out.back().roll_over_end_fraction
                         : out.back().roll_over_limit_fraction) = roll_fraction;
      out.back().name += std::string(argv[a]).substr(roll_at);
    }
    if (toe_at != std::string::npos && out.size() > before) {
      out.back().toe_point_fraction = toe_fraction;
      if (roll_at == std::string::npos) out.back().name += std::string(argv[a]).substr(toe_at);
    }
  }
  if (out.empty())
    for (const auto s : {DoubleSupportSplit::kFootContact, DoubleSupportSplit::kLinearHandover,
                         DoubleSupportSplit::kSmoothTransition, DoubleSupportSplit::kMinEffort})
      out.push_back({s, 0.0, api::split_name(s)});
  return out;
}

// --trace STRIDE VARIANT: per sample of that corpus stride, the phase and root, each foot's
// vertical and fore-aft load (BW) and CoP (cm) with its plate's, the HAT correction, and each
// leg's moments against the lab's (N m/kg): the diagnostic behind a row's largest jump.
int trace(const std::string& stride, const std::string& variant) {
  char* args[] = {nullptr, const_cast<char*>(variant.c_str())};
  const Variant v = variants(2, args, 1).at(0);
  for (const auto& set : api::corpus_sets()) {
    if (set.name != stride) continue;
    const Run r = run_variant(set, v);
    const double bw = r.body.mass_kg * kGravity, T = set.events.stride_time_s;
    std::printf(
        "%% phase root | fyR fyL (plate) | fxR fxL (plate) | copR copL (plate) | hat | "
        "R a k h (lab) | L a k h (lab)\n");
    const auto pl = [&](const std::vector<double>& x, std::size_t i, double s) {
      return x.empty() ? NAN : x[i] * s;
    };
    for (std::size_t i = 0; i < r.time_s.size(); ++i) {
      const auto& a = r.id[i];
      const double t = r.time_s[i];
      std::printf(
          "%5.1f %s %s | %5.2f %5.2f (%5.2f %5.2f) | %5.2f %5.2f (%5.2f %5.2f) | %4.0f %4.0f "
          "(%4.0f %4.0f) | %5.2f |",
          100 * t / T, a.phase == PhaseKind::kDoubleSupport ? "DS" : "SS",
          a.root == Side::kRight ? "R" : "L", a.grf_n[0].y() / bw, a.grf_n[1].y() / bw,
          pl(set.fy_n[0], i, 1 / bw), pl(set.fy_n[1], i, 1 / bw), a.grf_n[0].x() / bw,
          a.grf_n[1].x() / bw, pl(set.fx_n[0], i, 1 / bw), pl(set.fx_n[1], i, 1 / bw),
          100 * a.cop_rel_ankle_x_m[0], 100 * a.cop_rel_ankle_x_m[1],
          pl(set.cop_rel_ankle_x_m[0], i, 100), pl(set.cop_rel_ankle_x_m[1], i, 100),
          r.kin.at(t).hat_correction_m_s2.x());
      for (int f = 0; f < 2; ++f) {
        for (int j = 0; j < 3; ++j) std::printf(" %5.2f", a.moment_nm[3 * f + j] / r.body.mass_kg);
        std::printf(" (");
        for (int j = 0; j < 3; ++j)
          std::printf(" %5.2f", pl(set.moment_nm[f][j], i, 1 / r.body.mass_kg));
        std::printf(") |");
      }
      std::printf("\n");
    }
  }
  return 0;
}

// The largest moment change between neighbouring samples of joint j (N m/kg/s).
double largest_rate(const Leg& g, int j) {
  double rate = 0;
  for (std::size_t i = 0; i + 1 < g.r.time_s.size(); ++i)
    rate = std::max(
        rate, std::abs(g.ours(j, i + 1) - g.ours(j, i)) / (g.r.time_s[i + 1] - g.r.time_s[i]));
  return rate;
}

// --edges VARIANT...: per corpus leg with the lab's moments and variant, the moment rate between
// the stride's first two and last two samples over the limit a response is checked against
// (lab_moment_rate_limit_nm_per_kg_s, 1 = at it), ankle / knee / hip: issue 27's edge line
// without plates.
int edges(const std::vector<Variant>& splits) {
  const auto& limit = api::lab_moment_rate_limit_nm_per_kg_s();
  std::printf("limit (ankle / knee / hip): %.0f / %.0f / %.0f N m/kg/s\n\n", limit[0], limit[1],
              limit[2]);
  std::printf("| stride leg | split | first | last |\n|---|---|---|---|\n");
  for_each_lab_leg(splits, [&](const Variant& v, const Leg& g) {
    const std::vector<double>& t = g.r.time_s;
    const auto cell = [&](std::size_t i) {
      std::string out;
      for (int j = 0; j < 3; ++j)
        out += (j ? " / " : "") +
               f2(std::abs(g.ours(j, i + 1) - g.ours(j, i)) / (t[i + 1] - t[i]) / limit[j]);
      return out;
    };
    std::printf("| %s %s | %s | %s | %s |\n", g.set.name.c_str(), g.f ? "left" : "right",
                v.name.c_str(), cell(0).c_str(), cell(t.size() - 2).c_str());
  });
  return 0;
}

// --foreaft VARIANT...: per corpus stride and variant, over the double-support samples with both
// feet on plates: the leading and the trailing foot's fore-aft force against its plate (mean of
// ours - plate, and RMS, BW), and the leading and trailing legs' hip and knee error against the lab
// (mean, N m/kg; "—" where that leg has no lab moments), and the two hips' mean errors' sum and
// difference (leading - trailing): moving fore-aft force between the feet moves the difference
// and leaves the sum nearly where it was (where both legs have the lab's moments, the HAT's
// balance holds the two hips' sum; where one leg has, leading and trailing are that leg in its
// two double supports).
int foreaft(const std::vector<Variant>& splits) {
  std::printf(
      "| stride | split | samples | leading Fx - plate: mean / RMS (BW) | trailing | leading "
      "knee / hip error, mean (N·m/kg) | trailing knee / hip | hip error, leading + trailing / "
      "leading − trailing |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (const auto& set : api::corpus_sets())
    for (const Variant& v : splits) {
      if (set.fx_n[0].empty() || set.fx_n[1].empty()) continue;
      const Run r = run_variant(set, v);
      const double bw = r.body.mass_kg * kGravity;
      std::array<double, 2> sum{}, sq{};                      // [leading, trailing]
      std::array<std::array<double, 2>, 2> msum{}, mcount{};  // [leading/trailing][knee/hip]
      int n = 0;
      for (std::size_t i = 0; i < r.time_s.size(); ++i) {
        const auto& a = r.id[i];
        if (a.phase != PhaseKind::kDoubleSupport) continue;
        if (!std::isfinite(set.fx_n[0][i]) || !std::isfinite(set.fx_n[1][i])) continue;
        ++n;
        for (int k = 0; k < 2; ++k) {
          const int f = static_cast<int>(k == 0 ? a.root : other(a.root));
          const double d = (a.grf_n[f].x() - set.fx_n[f][i]) / bw;
          sum[k] += d;
          sq[k] += d * d;
          if (set.moment_nm[f][0].empty()) continue;
          for (int j = 1; j < 3; ++j) {
            if (!std::isfinite(set.moment_nm[f][j][i])) continue;
            msum[k][j - 1] += (a.moment_nm[3 * f + j] - set.moment_nm[f][j][i]) / r.body.mass_kg;
            mcount[k][j - 1] += 1;
          }
        }
      }
      if (n == 0) continue;
      const auto m = [&](int k, int j) { return f2(msum[k][j] / mcount[k][j]); };
      const double hl = msum[0][1] / mcount[0][1], ht = msum[1][1] / mcount[1][1];
      std::printf("| %s | %s | %d | %s / %s | %s / %s | %s / %s | %s / %s | %s / %s |\n",
                  set.name.c_str(), v.name.c_str(), n, f2(sum[0] / n).c_str(),
                  f2(std::sqrt(sq[0] / n)).c_str(), f2(sum[1] / n).c_str(),
                  f2(std::sqrt(sq[1] / n)).c_str(), m(0, 0).c_str(), m(0, 1).c_str(),
                  m(1, 0).c_str(), m(1, 1).c_str(), f2(hl + ht).c_str(), f2(hl - ht).c_str());
    }
  return 0;
}

// The labs' own largest moment rate per joint over the corpus (N m/kg/s).
std::array<double, 3> corpus_lab_largest_rate() {
  std::array<double, 3> limit{};
  for (const auto& set : api::corpus_sets())
    for (int f = 0; f < 2; ++f)
      for (int j = 0; j < 3 && !set.moment_nm[f][j].empty(); ++j)
        for (std::size_t i = 0; i + 1 < set.angles.time_s.size(); ++i)
          limit[j] = std::max(
              limit[j], std::abs(set.moment_nm[f][j][i + 1] - set.moment_nm[f][j][i]) /
                            (set.angles.time_s[i + 1] - set.angles.time_s[i]) / set.body.mass_kg);
  return limit;
}

// --consistency: per corpus stride, how far the kinematics' total vertical force (the sum over
// the segments of m (g + a_y), which every split shares out) lies from the plate's, RMS and
// largest (BW), over the single-support samples whose stance foot is on a plate (there the plate
// reads the whole ground reaction; in double support the CP strides have a foot off the plates);
// then, per leg with the lab's moments, its largest moment rate per joint under the default split
// over the labs' own largest on the corpus (1 = at it). The figures behind the question whether the
// "no jump" line should exempt a stride whose kinematics and plates disagree.
int consistency() {
  const std::array<double, 3> limit = corpus_lab_largest_rate();
  std::printf(
      "labs' largest rate on the corpus (ankle / knee / hip): %.0f / %.0f / %.0f N m/kg/s\n\n",
      limit[0], limit[1], limit[2]);
  std::printf(
      "| stride | kinematics - plates, single support: samples: RMS / largest (BW) | double "
      "support, both feet on plates | leg: largest rate / labs' largest (ankle / knee / hip) "
      "|\n|---|---|---|---|\n");
  for (const auto& set : api::corpus_sets()) {
    if (set.moment_nm[0][0].empty() && set.moment_nm[1][0].empty()) continue;
    const Run r = run(set, DoubleSupportSplit::kFootContact, 0.0);
    const double bw = r.body.mass_kg * kGravity;
    // [single support, double support]: sum of squares, largest, samples.
    std::array<double, 2> s2{}, worst{};
    std::array<int, 2> n{};
    const auto add = [&](int k, std::size_t i, double plates) {
      const double d = (r.id[i].grf_n[0].y() + r.id[i].grf_n[1].y() - plates) / bw;
      s2[k] += d * d, ++n[k], worst[k] = std::max(worst[k], std::abs(d));
    };
    const auto plate = [&](int f, double t) { return at_time(set.angles.time_s, set.fy_n[f], t); };
    for (std::size_t i = 0; i < r.time_s.size(); ++i) {
      const double t = r.time_s[i];
      const Phase p = phase_at(phases(set.events), t);
      if (p.kind == PhaseKind::kDoubleSupport) {
        // Both feet on plates: each carries some of the load at the double support's middle
        // (where a foot is off the plates, its plate reads zero throughout).
        const double mid = 0.5 * (p.start_s + p.end_s);
        const double a = plate(0, mid), b = plate(1, mid);
        if (a > 0.05 * bw && b > 0.05 * bw) add(1, i, set.fy_n[0][i] + set.fy_n[1][i]);
        continue;
      }
      // Single support: the stance foot's plate, where it reads the load (under 0.2 BW the foot
      // is off it: the CP strides write zeros there).
      const int f = static_cast<int>(p.root);
      const double v = set.fy_n[f].empty() ? NAN : set.fy_n[f][i];
      if (v > 0.2 * bw) add(0, i, v);
    }
    const auto cell = [&](int k) {
      return std::to_string(n[k]) + ": " + f2(n[k] ? std::sqrt(s2[k] / n[k]) : NAN) + " / " +
             f2(n[k] ? worst[k] : NAN);
    };
    std::string legs;
    for (const Side side : {Side::kRight, Side::kLeft}) {
      const int f = static_cast<int>(side);
      if (set.moment_nm[f][0].empty()) continue;
      const Leg g{set, r, side, f, r.body.mass_kg, bw, set.events.stride_time_s};
      legs += std::string(legs.empty() ? "" : "; ") + (f ? "left " : "right ");
      for (int j = 0; j < 3; ++j) legs += (j ? " / " : "") + f2(largest_rate(g, j) / limit[j]);
    }
    std::printf("| %s | %s | %s | %s |\n", set.name.c_str(), cell(0).c_str(), cell(1).c_str(),
                legs.c_str());
  }
  return 0;
}

// --push-off: per corpus stride with the lab's moments and trailing foot, over its push-off: the
// last 5 % of the cycle of its single support (where the plantarflexor peak lies) and the double
// support that follows, to its toe-off (45-62 % for the right on a typical stride), the
// kinematics' total vertical force (the sum of m (g + a_y), which every split shares out) against
// the plates' total, over the samples where every foot on the ground is on a plate (its plate
// carries 0.05 BW or more at the middle of that support phase). Late single support: ours less the
// stance plate's, mean (BW), and less the plates' total low-passed as the kinematics are (6 Hz,
// periodic; only where the plates' total is known over the whole stride). Double support: the
// total likewise (mean / RMS), then each foot's share under the default split against its plate
// (trailing, leading: mean). Last, at the sample of our largest total, ours / the plates' (BW).
// Then, where the trailing leg has the lab's moments, at our plantarflexor peak's sample (its
// phase): that foot's vertical force ours / its plate's (BW), and the excess taken apart into the
// total's part ((ours − plates' total) times the plate's share) and the split's (our share less the
// plate's, times our total): in single support all of it is the total's. Whether the peak's
// vertical excess is the sum or the split (docs/plantarflexor_peak.md).
std::vector<double> plates_total_n(const api::ForcePlateSet& set, const std::vector<double>& times,
                                   double bw) {
  const auto ph = phases(set.events);
  std::vector<double> total(times.size(), NAN);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const Phase p = phase_at(ph, times[i]);
    const double mid = 0.5 * (p.start_s + p.end_s);
    double sum = 0;
    bool known = true;
    for (const Side side : {Side::kRight, Side::kLeft}) {
      const int f = static_cast<int>(side);
      if (!foot_on_ground(set.events, side, mid)) continue;
      known = known && !set.fy_n[f].empty() &&
              at_time(set.angles.time_s, set.fy_n[f], mid) >= 0.05 * bw &&
              std::isfinite(set.fy_n[f][i]);
      if (known) sum += set.fy_n[f][i];
    }
    if (known) total[i] = sum;
  }
  return total;
}

// The plates' total low-passed as the kinematics are (periodic, at cutoff_hz), or empty where it
// is not known over the whole stride.
std::vector<double> filtered_as_kinematics(const api::ForcePlateSet& set,
                                           const std::vector<double>& times,
                                           const std::vector<double>& total, double cutoff_hz) {
  if (!std::all_of(total.begin(), total.end(), [](double v) { return std::isfinite(v); }))
    return {};
  std::vector<double> closed = total;
  closed.push_back(total.front());
  const PeriodicSignal s(
      resample_uniform(set.angles.time_s, closed, static_cast<int>(closed.size()) - 1),
      set.events.stride_time_s, cutoff_hz);
  std::vector<double> out;
  for (const double t : times) out.push_back(s.at(t).value);
  return out;
}

// At the trailing leg's plantarflexor peak (ours), push_off's last two cells: the sample's % of
// the cycle and phase, the foot's vertical force ours / its plate's, and the excess as the
// total's part and the split's (BW); "—" where the leg has no lab moments, or where a foot on
// the ground is off the plates there.
std::string excess_at_peak(const api::ForcePlateSet& set, const Run& r,
                           const std::vector<double>& total, Side trail) {
  const int ft = static_cast<int>(trail);
  if (set.moment_nm[ft][0].empty()) return "— | —";
  const double bw = r.body.mass_kg * kGravity;
  std::size_t io = 0;
  for (std::size_t i = 0; i < r.time_s.size(); ++i)
    if (r.id[i].moment_nm[3 * ft] > r.id[io].moment_nm[3 * ft]) io = i;
  const double plates_t = total[io];
  const double ours_f = r.id[io].grf_n[ft].y(),
               plate_f = std::isfinite(plates_t) ? set.fy_n[ft][io] : NAN;
  const double ours_t = r.id[io].grf_n[0].y() + r.id[io].grf_n[1].y();
  const double of_total = (ours_t - plates_t) * plate_f / plates_t;
  const double of_split = (ours_f / ours_t - plate_f / plates_t) * ours_t;
  return f0(100 * r.time_s[io] / set.events.stride_time_s) + " " +
         leg_phase(set.events, trail, r.time_s[io]) + ": " + f2(ours_f / bw) + " / " +
         f2(plate_f / bw) + " | " + f2(of_total / bw) + " / " + f2(of_split / bw);
}

int push_off(double cutoff_hz) {
  std::printf(
      "| stride, trailing foot | late SS: samples, total ours − plate (BW) | against the plates "
      "filtered as the kinematics | DS: samples, total ours − plates, mean / RMS | against the "
      "filtered | trailing foot, ours − plate | leading foot | at our largest total (%% of the "
      "cycle): ours / plates' (BW) | at our peak (%% of the cycle, phase): the foot's Fy, ours / "
      "plate (BW) | of the excess: the total's / the split's (BW) |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& set : api::corpus_sets()) {
    if (set.moment_nm[0][0].empty() && set.moment_nm[1][0].empty()) continue;
    const Run r = run(set, DoubleSupportSplit::kFootContact, 0.0, cutoff_hz);
    const double bw = r.body.mass_kg * kGravity, T = set.events.stride_time_s;
    const auto& e = set.events;
    const std::vector<double> total = plates_total_n(set, r.time_s, bw);
    const std::vector<double> filtered = filtered_as_kinematics(set, r.time_s, total, cutoff_hz);
    for (const Side trail : {Side::kRight, Side::kLeft}) {
      const int ft = static_cast<int>(trail), fl = 1 - ft;
      const double strike = trail == Side::kRight ? e.heel_strike_l_s : T;
      const double toe_off = trail == Side::kRight ? e.toe_off_r_s : e.toe_off_l_s + T;
      // [late SS, DS]: sums of ours - plates' total, - filtered, and (DS) trailing, leading.
      std::array<std::array<double, 4>, 2> sum{}, sq{};
      std::array<std::array<int, 4>, 2> n{};
      double best = -INFINITY, best_plates = NAN, best_pct = NAN;
      for (std::size_t i = 0; i < r.time_s.size(); ++i) {
        double t = r.time_s[i];
        if (t < strike - 0.05 * T) t += T;
        if (t < strike - 0.05 * T || t > toe_off || !std::isfinite(total[i])) continue;
        const int part = t < strike ? 0 : 1;
        const double ours = r.id[i].grf_n[0].y() + r.id[i].grf_n[1].y();
        const auto plate = [&](int f) { return set.fy_n[f].empty() ? NAN : set.fy_n[f][i]; };
        const std::array<double, 4> d{
            (ours - total[i]) / bw, filtered.empty() ? NAN : (ours - filtered[i]) / bw,
            (r.id[i].grf_n[ft].y() - plate(ft)) / bw, (r.id[i].grf_n[fl].y() - plate(fl)) / bw};
        for (int k = 0; k < 4; ++k)
          if (std::isfinite(d[k])) sum[part][k] += d[k], sq[part][k] += d[k] * d[k], ++n[part][k];
        if (ours > best) best = ours, best_plates = total[i], best_pct = 100 * r.time_s[i] / T;
      }
      if (n[0][0] + n[1][0] == 0) continue;
      const auto mean = [&](int part, int k) {
        return n[part][k] ? f2(sum[part][k] / n[part][k]) : std::string("—");
      };
      const auto rms = [&](int part, int k) {
        return n[part][k] ? f2(std::sqrt(sq[part][k] / n[part][k])) : std::string("—");
      };
      const std::string at_peak = excess_at_peak(set, r, total, trail);
      std::printf("| %s, %s | %d: %s | %s | %d: %s / %s | %s | %s | %s | %s: %s / %s | %s |\n",
                  set.name.c_str(), ft ? "left" : "right", n[0][0], mean(0, 0).c_str(),
                  mean(0, 1).c_str(), n[1][0], mean(1, 0).c_str(), rms(1, 0).c_str(),
                  mean(1, 1).c_str(), mean(1, 2).c_str(), mean(1, 3).c_str(), f0(best_pct).c_str(),
                  f2(best / bw).c_str(), f2(best_plates / bw).c_str(), at_peak.c_str());
    }
  }
  return 0;
}

// A file's bytes (empty where it cannot be read: the C3D reader then names the fault).
std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// --forefoot FILE.c3d...: per C3D trial sent with its plates (foot7, processing default, fit none,
// its first stride) and per leg whose markers give a forefoot marker (Plug-in Gait's TOE, on the
// 2nd metatarsal head) and whose roll-over (its heel strike to the other foot's) is on a plate:
// that marker's floor projection at foot flat, in the foot frame as analysis/foot_floor_points
// measures a toe-tip marker, as the fraction of the way from the model's heel point to its toe
// point (the measured heel, the stated height's span ahead of it); beside it, where the plate's
// CoP lies on the same scale at the other heel strike and its furthest over the roll-over (while
// the plate carries 0.2 BW or more), as the cop_path table reads it. Whether the subject's own
// metatarsal head says where a roll-over ends (docs/plantarflexor_peak.md).
int forefoot(int argc, char** argv, int first) {
  std::printf(
      "| file | leg | heel to toe point (cm) | TOE marker at foot flat (fraction; on the stated "
      "height's Winter foot) | plate's CoP at "
      "the other heel strike | plate's furthest | plate's at the other heel strike less the "
      "TOE's (cm) |\n|---|---|---|---|---|---|---|\n");
  for (int a = first; a < argc; ++a) {
    const std::string bytes = file_bytes(argv[a]);
    const std::string name = std::filesystem::path(argv[a]).filename().string();
    try {
      const nlohmann::json body = {
          {"kinematics", {{"format", "c3d"}, {"data_base64", api::encode_base64(bytes)}}},
          {"grf", {{"format", "c3d"}}},
          {"options",
           {{"fit", {{"method", "none"}}}, {"model", "foot7"}, {"processing", "default"}}}};
      const api::AnalysisRequest req = api::parse_request(body);
      const api::AnalysisResult r = api::analyze(req);
      if (!req.kinematics || !req.kinematics->sagittal_centres) continue;
      const auto& k = *req.kinematics;
      const double bw = r.body_mass_kg * kGravity, T = r.events.stride_time_s;
      const Foot& foot = r.body.foot;
      const double span = foot.toe_m.x() - foot.heel_m.x();
      for (const Side side : {Side::kRight, Side::kLeft}) {
        const int f = static_cast<int>(side);
        api::SagittalCentres one;
        one.legs[f] = k.sagittal_centres->legs[f];
        one.legs[f].toe = one.legs[f].forefoot;  // the forefoot marker read as the toe
        std::string why_not;
        const auto fp = api::foot_floor_points(one, span, why_not);
        if (!fp || one.legs[f].forefoot.empty()) {
          std::printf("| %s | %s | — | %s | — | — | — |\n", name.c_str(), f ? "left" : "right",
                      why_not.c_str());
          continue;
        }
        const api::ForceSeries& g = f == 0 ? r.grf_right : r.grf_left;
        const double from = f == 0 ? 0.0 : r.events.heel_strike_l_s;
        const double to = f == 0 ? r.events.heel_strike_l_s : T;
        const int foot_segment = f == 0 ? kFootR : kFootL;
        double furthest = -INFINITY, at_end = NAN, end_gap = INFINITY;
        for (std::size_t i = 0; i < r.time_s.size(); ++i) {
          const double t = r.time_s[i];
          if (t < from || t > to || !r.bottom_up[f][i] || !(g.fy_n[i] >= 0.2 * bw)) continue;
          const FootContacts c = foot.contacts_at(r.reference_angle_rad[foot_segment][i]);
          const double frac =
              (g.cop_rel_ankle_x_m[i] - c.heel_m.x()) / (c.toe_m.x() - c.heel_m.x());
          furthest = std::max(furthest, frac);
          if (to - t < end_gap) end_gap = to - t, at_end = frac;
        }
        const double toe_frac = (fp->toe_m.x() - foot.heel_m.x()) / span;
        // On the corpus's scale: Winter's foot scaled to the stated height (the corpus strides'
        // model, whose heel is not the measured one).
        const Foot& winter = scale_body(r.height_m, r.body_mass_kg).foot;
        const double corpus_frac =
            (fp->toe_m.x() - winter.heel_m.x()) / (winter.toe_m.x() - winter.heel_m.x());
        std::printf("| %s | %s | %s | %s (%s) | %s | %s | %s |\n", name.c_str(),
                    f ? "left" : "right", f0(100 * span).c_str(), f2(toe_frac).c_str(),
                    f2(corpus_frac).c_str(), f2(at_end).c_str(),
                    f2(std::isfinite(furthest) ? furthest : NAN).c_str(),
                    f0(100 * span * (at_end - toe_frac)).c_str());
      }
    } catch (const std::exception& e) {
      std::printf("| %s | — | %s | — | — | — | — |\n", name.c_str(), e.what());
    }
  }
  return 0;
}

// --upper-body FILE.c3d...: whether the HAT's vertical acceleration is its pelvis's. Per C3D
// trial with Plug-in Gait's trunk and head markers: the vertical paths (the lab's up axis: the one
// along which C7 lies furthest above the heels) of the pelvis centre (the mean of LASI, RASI, LPSI,
// RPSI), the thorax (C7, T10, CLAV, STRN) and the head (LFHD, RFHD, LBHD, RBHD), each low-passed
// at 6 Hz (zero lag, the trial as one period, its linear trend removed) and differentiated twice;
// over the frames at least 0.5 s from the trial's ends, the least-squares gain (through zero) of
// the thorax's and the head's vertical acceleration onto the pelvis's, and the RMS of each
// (m/s^2). A gain under 1 says the upper body moves less vertically than the pelvis, which the
// model's HAT follows (core/gait_kinematics.hpp).
int upper_body(int argc, char** argv, int first) {
  std::printf(
      "| file | frames | RMS vertical acceleration, pelvis / thorax / head (m/s²) | gain onto "
      "the pelvis's, thorax / head |\n|---|---|---|---|\n");
  for (int a = first; a < argc; ++a) {
    const std::string bytes = file_bytes(argv[a]);
    const std::string name = std::filesystem::path(argv[a]).filename().string();
    const api::C3dFile f = api::read_c3d(bytes, "kinematics");
    const double unit = api::metres_per_unit(f.point_units, "kinematics");
    const auto index = [&](const std::string& label) -> int {
      for (std::size_t p = 0; p < f.point_labels.size(); ++p) {
        std::string l = f.point_labels[p];
        if (const auto c = l.find(':'); c != std::string::npos) l = l.substr(c + 1);
        if (l == label) return static_cast<int>(p);
      }
      return -1;
    };
    const auto mean_of = [&](std::initializer_list<const char*> labels, int axis) {
      std::vector<double> out(f.frames, NAN);
      std::vector<int> ids;
      for (const char* l : labels)
        if (index(l) >= 0) ids.push_back(index(l));
      if (ids.empty()) return out;
      for (std::size_t k = 0; k < f.frames; ++k) {
        double s = 0;
        for (const int p : ids) s += f.points[k * f.point_labels.size() + p][axis];
        out[k] = unit * s / ids.size();  // NaN where any of them is missing
      }
      return out;
    };
    int up = 0;
    double best = -INFINITY;
    for (int axis = 0; axis < 3; ++axis) {
      const auto c7 = mean_of({"C7"}, axis), heel = mean_of({"LHEE", "RHEE"}, axis);
      double d = 0;
      for (std::size_t k = 0; k < f.frames; ++k) d += c7[k] - heel[k];
      if (std::abs(d) > best) best = std::abs(d), up = axis;
    }
    const std::array<std::vector<double>, 3> paths = {
        mean_of({"LASI", "RASI", "LPSI", "RPSI"}, up), mean_of({"C7", "T10", "CLAV", "STRN"}, up),
        mean_of({"LFHD", "RFHD", "LBHD", "RBHD"}, up)};
    // The longest run of frames where the pelvis and the thorax are seen (the head, where the
    // trial has its markers, only within it).
    std::size_t from = 0, len = 0;
    for (std::size_t k = 0, start = 0; k <= f.frames; ++k) {
      const bool seen = k < f.frames && std::isfinite(paths[0][k]) && std::isfinite(paths[1][k]);
      if (!seen) {
        if (k - start > len) from = start, len = k - start;
        start = k + 1;
      }
    }
    const double T = len / f.point_rate_hz;
    if (T < 1.5) {
      std::printf("| %s | — | under 1.5 s with the pelvis and thorax seen | — |\n", name.c_str());
      continue;
    }
    const auto accel = [&](const std::vector<double>& p) {
      std::vector<double> y(p.begin() + from, p.begin() + from + len), out;
      if (std::any_of(y.begin(), y.end(), [](double v) { return !std::isfinite(v); }))
        return std::vector<double>(len, NAN);
      y.push_back(y.back());
      const PeriodicSignal s(y, T, 6.0);
      for (std::size_t k = 0; k < len; ++k) out.push_back(s.at(k / f.point_rate_hz).accel);
      return out;
    };
    const auto pelvis = accel(paths[0]), thorax = accel(paths[1]), head = accel(paths[2]);
    double pp = 0, tt = 0, hh = 0, tp = 0, hp = 0;
    int n = 0;
    for (std::size_t k = 0; k < len; ++k) {
      const double t = k / f.point_rate_hz;
      if (t < 0.5 || t > T - 0.5) continue;
      pp += pelvis[k] * pelvis[k], tt += thorax[k] * thorax[k], hh += head[k] * head[k];
      tp += thorax[k] * pelvis[k], hp += head[k] * pelvis[k], ++n;
    }
    if (n == 0) continue;
    std::printf("| %s | %d | %s / %s / %s | %s / %s |\n", name.c_str(), n,
                f2(std::sqrt(pp / n)).c_str(), f2(std::sqrt(tt / n)).c_str(),
                f2(std::sqrt(hh / n)).c_str(), f2(tp / pp).c_str(), f2(hp / pp).c_str());
  }
  return 0;
}

}  // namespace

// kinematics_only_faults [--peak] [VARIANT...]: --peak prints the plantarflexor peak's parts
// (peak_parts_cells) instead of the faults' table.
// --trailing-cop: per corpus double support, where the trailing foot's plate
// puts that foot's CoP, as the fraction of the way from the model's heel point to its toe point
// at the foot's angle, at tau = 0, 0.1, ... of the double support (while the plate carries 0.05
// BW or more), beside where single support left the kinematic CoP at the heel strike (the whole
// body's with the whole load on that foot, corrected as the split sees it). Whether the plates
// show the trailing CoP behind the toe in early double support and rolling on to it.
int trailing_cop() {
  std::printf(
      "| stride, trailing foot | kinematic CoP at the strike | plate's CoP at tau = 0, 0.1, "
      "..., 1 (fraction heel to toe) |\n|---|---|---|\n");
  for (const auto& set : api::corpus_sets()) {
    const Run r = run(set, DoubleSupportSplit::kFootContact, 0);
    const Model model = make_model(r.body, Preset::kFoot7);
    const auto& e = set.events;
    for (const auto& [start, end, trail] :
         {std::tuple{0.0, e.toe_off_l_s, Side::kLeft},
          std::tuple{e.heel_strike_l_s, e.toe_off_r_s, Side::kRight}}) {
      const int f = static_cast<int>(trail);
      const bool has_cop = !set.cop_rel_ankle_x_m[f].empty();
      std::string cells = has_cop ? "" : "no CoP in the set";
      for (int k = 0; k <= kShareGrid && has_cop; ++k) {
        const double u = start + (end - start) * k / kShareGrid;
        const double fy = at_time(set.angles.time_s, set.fy_n[f], u);
        const double cop = at_time(set.angles.time_s, set.cop_rel_ankle_x_m[f], u);
        const FootContacts c = model.body.foot.contacts_at(r.kin.at(u).q[foot_of(trail)]);
        const double frac = (cop - c.heel_m.x()) / (c.toe_m.x() - c.heel_m.x());
        if (k) cells += ' ';
        const bool loaded = fy >= 0.05 * r.body.mass_kg * kGravity && std::isfinite(frac);
        cells += loaded ? f2(frac) : std::string("—");
      }
      const KinematicSample k0 = r.kin.at(start);
      const FootContacts c0 = model.body.foot.contacts_at(k0.q[foot_of(trail)]);
      const double at_strike = (body_cop_on_trailing_foot(model, k0, trail) - c0.heel_m.x()) /
                               (c0.toe_m.x() - c0.heel_m.x());
      std::printf("| %s, %s | %s | %s |\n", set.name.c_str(), f ? "left" : "right",
                  f2(at_strike).c_str(), cells.c_str());
    }
  }
  return 0;
}

// --cop-path VARIANT...: per corpus leg whose plate gives a CoP, over the stance from its heel
// strike to the other foot's (the roll-over, where the plantarflexor peak lies), where our CoP,
// the plate's and the prior lie as the fraction of the way from the model's heel point to its
// toe point (along the sole at the foot's angle, so a heel rising does not move it) at
// tau = 0.25, 0.5, 0.75, 0.9 and 1 of that interval (the sample nearest; the foot's angle there,
// deg), while the plate carries 0.2 BW or more; then the plate's furthest fraction over it, from
// which tau ours stays 0.05 or more ahead of the plate's to the interval's end ("—": it does not),
// and ours less the plate's over the interval, mean and RMS (cm).
int cop_path(const std::vector<Variant>& splits) {
  std::printf(
      "| stride leg | split | heel to toe point (cm) | ours / plate / prior at tau 0.25 | 0.5 | "
      "0.75 | 0.9 | 1 | plate's furthest | ours 0.05 ahead from tau | ours − plate, mean / RMS "
      "(cm) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& set : api::corpus_sets())
    for (const Variant& v : splits) {
      const Run r = run_variant(set, v);
      const CopPrior prior(r.body.foot, r.kin, g_roll_over_end_fraction,
                           g_roll_over_limit_fraction);
      const double bw = r.body.mass_kg * kGravity, T = set.events.stride_time_s;
      const auto& e = set.events;
      for (const Side side : {Side::kRight, Side::kLeft}) {
        const int f = static_cast<int>(side);
        if (set.cop_rel_ankle_x_m[f].empty()) continue;
        const double from = side == Side::kRight ? 0.0 : e.heel_strike_l_s;
        const double to = side == Side::kRight ? e.heel_strike_l_s : T;
        struct Point {
          double tau, ours, plate, prior, foot_deg;
        };
        std::vector<Point> path;
        for (std::size_t i = 0; i < r.time_s.size(); ++i) {
          const double t = r.time_s[i];
          if (t < from || t > to || !(set.fy_n[f][i] >= 0.2 * bw)) continue;
          const double th = r.kin.at(t).q[foot_of(side)];
          const FootContacts c = r.body.foot.contacts_at(th);
          const auto frac = [&](double x) {
            return (x - c.heel_m.x()) / (c.toe_m.x() - c.heel_m.x());
          };
          path.push_back({(t - from) / (to - from), frac(r.id[i].cop_rel_ankle_x_m[f]),
                          frac(set.cop_rel_ankle_x_m[f][i]), frac(prior.rel_ankle_m(side, t, th)),
                          th * 180 / M_PI});
        }
        if (path.empty()) continue;
        std::string cells;
        for (double tau : {0.25, 0.5, 0.75, 0.9, 1.0}) {
          const Point& q =
              *std::min_element(path.begin(), path.end(), [&](const Point& a, const Point& b) {
                return std::abs(a.tau - tau) < std::abs(b.tau - tau);
              });
          cells += f2(q.ours) + " / " + f2(q.plate) + " / " + f2(q.prior) + " (" + f0(q.foot_deg) +
                   ") | ";
        }
        double furthest = -INFINITY, ahead_from = NAN;
        for (const Point& q : path) furthest = std::max(furthest, q.plate);
        for (auto q = path.rbegin(); q != path.rend() && q->ours - q->plate >= 0.05; ++q)
          ahead_from = q->tau;
        const double span = r.body.foot.toe_m.x() - r.body.foot.heel_m.x();
        double sum = 0, sq = 0;
        for (const Point& q : path)
          sum += q.ours - q.plate, sq += (q.ours - q.plate) * (q.ours - q.plate);
        const double n = static_cast<double>(path.size());
        std::printf("| %s %s | %s | %s | %s%s | %s | %s / %s |\n", set.name.c_str(),
                    f ? "left" : "right", v.name.c_str(), f0(100 * span).c_str(), cells.c_str(),
                    f2(furthest).c_str(), f2(ahead_from).c_str(), f0(100 * span * sum / n).c_str(),
                    f2(100 * span * std::sqrt(sq / n)).c_str());
      }
    }
  return 0;
}

// --jump-line VARIANT...: per corpus leg and variant, the largest moment rate per joint (N m/kg/s,
// "*" past the labs' own largest on the corpus) and the single- and double-support RMS; then per
// variant how many legs are within the labs' largest at every joint (issue 28's jump line).
int jump_line(const std::vector<Variant>& splits) {
  const std::array<double, 3> limit = corpus_lab_largest_rate();
  std::printf(
      "labs' largest rate (ankle / knee / hip): %.0f / %.0f / %.0f N m/kg/s\n\n| stride leg |",
      limit[0], limit[1], limit[2]);
  for (const Variant& v : splits) std::printf(" %s: rate a / k / h; SS; DS |", v.name.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < splits.size(); ++i) std::printf("---|");
  std::printf("\n");
  std::vector<std::string> legs;
  std::vector<std::vector<std::string>> cells;
  std::vector<int> within(splits.size(), 0);
  for_each_lab_leg(splits, [&](const Variant& v, const Leg& g) {
    const std::string leg = g.set.name + (g.side == Side::kRight ? " right" : " left");
    auto it = std::find(legs.begin(), legs.end(), leg);
    if (it == legs.end()) {
      legs.push_back(leg);
      cells.emplace_back(splits.size());
      it = legs.end() - 1;
    }
    const std::size_t vi =
        static_cast<std::size_t>(std::find_if(splits.begin(), splits.end(),
                                              [&](const Variant& s) { return s.name == v.name; }) -
                                 splits.begin());
    std::string rates;
    bool ok = true;
    for (int j = 0; j < 3; ++j) {
      const double r = largest_rate(g, j);  // N m/kg/s
      ok = ok && r <= limit[j];
      char buf[32];
      std::snprintf(buf, sizeof buf, "%s%.0f%s", j ? " / " : "", r, r > limit[j] ? "*" : "");
      rates += buf;
    }
    within[vi] += ok;
    cells[static_cast<std::size_t>(it - legs.begin())][vi] =
        rates + "; " + rms_cells(g, "SS") + "; " + rms_cells(g, "DS");
  });
  for (std::size_t l = 0; l < legs.size(); ++l) {
    std::printf("| %s |", legs[l].c_str());
    for (const auto& c : cells[l]) std::printf(" %s |", c.c_str());
    std::printf("\n");
  }
  std::printf("| legs within at every joint |");
  for (int w : within) std::printf(" %d of %zu |", w, legs.size());
  std::printf("\n");
  return 0;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--share-curves") {
    for (const std::string lab : {"", "winter", "leuven_clinical", "leuven_movement_lab",
                                  "opensim_stanford", "vicon_btk"}) {
      const ShareStats st = share_stats(lab);
      std::printf("| %s | %d |", lab.empty() ? "none (all labs)" : lab.c_str(), st.n);
      for (double v : st.mean) std::printf(" %.2f", v);
      std::printf(" |");
      for (double v : st.sd) std::printf(" %.2f", v);
      std::printf(" |\n");
    }
    return 0;
  }
  if (argc > 1 && std::string(argv[1]) == "--consistency") return consistency();
  if (argc > 1 && std::string(argv[1]) == "--push-off")
    return push_off(argc > 2 ? std::stod(argv[2]) : 6.0);
  if (argc > 1 && std::string(argv[1]) == "--forefoot") return forefoot(argc, argv, 2);
  if (argc > 1 && std::string(argv[1]) == "--upper-body") return upper_body(argc, argv, 2);
  if (argc > 1 && std::string(argv[1]) == "--trailing-cop") return trailing_cop();
  if (argc > 1 && std::string(argv[1]) == "--cop-path") return cop_path(variants(argc, argv, 2));
  if (argc > 1 && std::string(argv[1]) == "--edges") return edges(variants(argc, argv, 2));
  if (argc > 1 && std::string(argv[1]) == "--jump-line") return jump_line(variants(argc, argv, 2));
  if (argc > 1 && std::string(argv[1]) == "--foreaft") return foreaft(variants(argc, argv, 2));
  if (argc > 3 && std::string(argv[1]) == "--trace") return trace(argv[2], argv[3]);
  const bool parts = argc > 1 && std::string(argv[1]) == "--peak";
  const std::vector<Variant> splits = variants(argc, argv, parts ? 2 : 1);
  if (parts)
    std::printf(
        "| stride leg | split | peak, ours / lab (N·m/kg) | ratio | at %%, ours / lab | Fy, ours "
        "/ plate (BW) | CoP ahead of the ankle, ours / plate (cm) | Fy x, ours / plate (N·m/kg) "
        "| rest, ours / lab (N·m/kg) | ratio with the plate's Fy |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n");
  else
    std::printf(
        "| stride leg | split | SS a / k / h | DS a / k / h | peak ratio | peak at %%, ours / lab "
        "| "
        "Fy at the peak, ours / plate (BW) | M/Fy at the peak, ours / lab (cm) | largest jump "
        "ankle | knee | hip | under 0.02 BW at "
        "%%, ours / plate / toe-off |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for_each_lab_leg(splits, [&](const Variant& v, const Leg& g) {
    const std::string row = parts ? peak_parts_cells(g)
                                  : rms_cells(g, "SS") + " | " + rms_cells(g, "DS") + " | " +
                                        peak_cells(g) + " | " + jump_cell(g, 0) + " | " +
                                        jump_cell(g, 1) + " | " + jump_cell(g, 2) + " | " +
                                        handover_cell(g);
    std::printf("| %s %s | %s | %s |\n", g.set.name.c_str(),
                g.side == Side::kRight ? "right" : "left", v.name.c_str(), row.c_str());
  });
}
