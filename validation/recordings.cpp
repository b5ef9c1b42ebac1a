#include "recordings.hpp"

#include <cmath>
#include <functional>

#include "analysis/default_gait.hpp"
#include "analysis/names.hpp"
#include "analysis/sampled_series.hpp"
#include "analysis/types.hpp"
#include "core/cop_prior.hpp"
#include "core/csv_table.hpp"
#include "core/embedded_data.hpp"
#include "core/hat_com_calibration.hpp"
#include "core/model.hpp"
#include "core/newton_euler.hpp"

namespace og::api {
namespace {

using Interval = std::function<bool(double t)>;

struct Setting {
  std::string model, method;
};

double rms_over(const std::vector<double>& t, const Interval& in, const std::vector<double>& a,
                const std::vector<double>& b, int& count) {
  double s = 0;
  count = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!in(t[i]) || !std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    s += (a[i] - b[i]) * (a[i] - b[i]);
    ++count;
  }
  return count ? std::sqrt(s / count) : std::nan("");
}

// Right-leg moments (N m/kg) and right-foot GRF (BW) of one method against Winter's.
// The right leg's moments and ground reaction at Winter's sample times.
struct RightLeg {
  std::array<std::vector<double>, 3> moment_nm;  // ankle, knee, hip
  std::vector<double> fx_n, fy_n;
};

RightLeg right_leg(const Model& model, const GaitKinematics& kin, const std::vector<double>& t,
                   const InverseDynamicsOptions& opt) {
  RightLeg leg;
  for (const auto& s : inverse_dynamics(model, kin, t, opt)) {
    for (int j = 0; j < 3; ++j) leg.moment_nm[j].push_back(s.moment_nm[j]);
    leg.fx_n.push_back(s.grf_n[0].x());
    leg.fy_n.push_back(s.grf_n[0].y());
  }
  return leg;
}

void compare(std::vector<ValidationFigure>& out, const Setting& set, const std::string& interval,
             const Interval& in, const std::vector<double>& t, const RightLeg& leg, bool with_grf) {
  const DefaultGait& g = default_gait();
  const double bw = g.mass_kg * kGravity;
  const char* names[3] = {"ankle_r", "knee_r", "hip_r"};
  for (int j = 0; j < 3; ++j) {
    ValidationFigure f{set.model, set.method, interval, names[j], 0, "N m/kg", 0};
    f.rms = rms_over(t, in, leg.moment_nm[j], g.ref_moment_nm[j], f.samples) / g.mass_kg;
    out.push_back(f);
  }
  if (!with_grf) return;
  const std::pair<const char*, const std::vector<double>*> grf[2] = {{"grf_r_fx", &leg.fx_n},
                                                                     {"grf_r_fy", &leg.fy_n}};
  for (const auto& [name, series] : grf) {
    ValidationFigure f{set.model, set.method, interval, name, 0, "BW", 0};
    const auto& ref = std::string(name) == "grf_r_fx" ? g.ref_fx_n : g.ref_fy_n;
    f.rms = rms_over(t, in, *series, ref, f.samples) / bw;
    out.push_back(f);
  }
}

// Top-down Newton-Euler with Winter's own A.3 segment accelerations and COM positions, from the
// free left foot through the HAT to the right foot (right single support only).
void data_baseline(std::vector<ValidationFigure>& out, const Body& body, const Interval& in_ss) {
  const DefaultGait& g = default_gait();
  const CsvTable a3 = parse_csv(embedded::winter_appendix_a3_csv());
  const auto t = a3.numbers("time_s");
  const auto get = [&](const std::string& seg, const char* what) { return a3.numbers(seg + what); };
  struct Seg {
    std::string name;
    const Segment* body;
    int angle;
    std::vector<double> x, y, ax, ay, alpha;
  };
  const auto load = [&](const std::string& name, const Segment* b, int angle) {
    return Seg{name,
               b,
               angle,
               get(name, "_com_rel_hip_x_m"),
               get(name, "_com_rel_hip_y_m"),
               get(name, "_com_ax_m_s2"),
               get(name, "_com_ay_m_s2"),
               get(name, "_alpha_rad_s2")};
  };
  const Seg foot_l = load("foot_l", &body.foot.body, kFootL),
            shank_l = load("shank_l", &body.shank, kShankL),
            thigh_l = load("thigh_l", &body.thigh, kThighL), hat = load("hat", &body.hat, kTrunk),
            thigh_r = load("thigh_r", &body.thigh, kThighR),
            shank_r = load("shank_r", &body.shank, kShankR),
            foot_r = load("foot_r", &body.foot.body, kFootR);
  RightLeg leg;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto motion = [&](const Seg& s) {
      return SegmentMotion{s.body->mass_kg, s.body->inertia_kgm2, Vec2(s.x[i], s.y[i]),
                           Vec2(s.ax[i], s.ay[i]), s.alpha[i]};
    };
    // Joint positions from the COM and the segment angle (frames: origin at the distal joint).
    const auto point = [&](const Seg& s, const Vec2& body_point) -> Vec2 {
      const double th = g.angles.angle_rad[s.angle][i];
      return Vec2(s.x[i], s.y[i]) + rotate(th, body_point - s.body->com_m);
    };
    const Vec2 hip(0, 0);
    const Vec2 ankle_l = point(shank_l, Vec2(0, 0)), knee_l = point(thigh_l, Vec2(0, 0));
    const Vec2 knee_r = point(thigh_r, Vec2(0, 0)), ankle_r = point(shank_r, Vec2(0, 0));
    const Wrench on_foot_l = newton_euler_step(motion(foot_l), ankle_l, {}, ankle_l);
    const Wrench on_shank_l = newton_euler_step(motion(shank_l), ankle_l,
                                                {-on_foot_l.force_n, -on_foot_l.moment_nm}, knee_l);
    const Wrench on_thigh_l = newton_euler_step(motion(thigh_l), knee_l,
                                                {-on_shank_l.force_n, -on_shank_l.moment_nm}, hip);
    const Wrench on_hat =
        newton_euler_step(motion(hat), hip, {-on_thigh_l.force_n, -on_thigh_l.moment_nm}, hip);
    const Wrench on_thigh_r =
        newton_euler_step(motion(thigh_r), hip, {-on_hat.force_n, -on_hat.moment_nm}, knee_r);
    const Wrench on_shank_r = newton_euler_step(
        motion(shank_r), knee_r, {-on_thigh_r.force_n, -on_thigh_r.moment_nm}, ankle_r);
    const auto& fr = motion(foot_r);
    const Vec2 ground = fr.mass_kg * (fr.com_acc_m_s2 + Vec2(0, kGravity)) + on_shank_r.force_n;
    leg.moment_nm[0].push_back(on_shank_r.moment_nm);  // on the shank at the ankle: plantarflexor +
    leg.moment_nm[1].push_back(-on_thigh_r.moment_nm);  // on the shank at the knee: extensor +
    leg.moment_nm[2].push_back(on_hat.moment_nm);  // on the pelvis at the right hip: extensor +
    leg.fx_n.push_back(ground.x());
    leg.fy_n.push_back(ground.y());
  }
  compare(out, {"winter_a3_data", "top_down_a3"}, "right_single_support", in_ss, t, leg, true);
}

// Winter's force plate under his right foot, as inverse dynamics takes it.
MeasuredGrf winter_force_plate(double time) {
  const DefaultGait& g = default_gait();
  const auto& t = g.angles.time_s;
  MeasuredGrf mg;
  const double fx = interpolate(t, g.ref_fx_n, time), fy = interpolate(t, g.ref_fy_n, time);
  const double cx = interpolate(t, g.ref_cop_x_m, time), cy = interpolate(t, g.ref_cop_y_m, time);
  if (std::isfinite(fx) && std::isfinite(fy) && std::isfinite(cx) && std::isfinite(cy))
    mg[0] = MeasuredContact{Vec2(fx, fy), Vec2(cx, cy)};
  return mg;
}

// The analysis's default, kinematics only (AnalysisOptions): the kinematics with its residual
// reduction and the support policy, which holds the leading foot's CoP at the reduction's prior.
struct DefaultKinematicsOnly {
  GaitKinematics kin;
  InverseDynamicsOptions policy;
};

DefaultKinematicsOnly default_kinematics_only(const Model& model, const GaitKinematics& kin) {
  DefaultKinematicsOnly d{kin, {}};
  d.policy.split = AnalysisOptions{}.double_support;
  if (!AnalysisOptions{}.cop_prior) return d;
  const HatCorrection c = estimate_hat_correction(model, kin, default_gait().angles.time_s);
  d.kin = kin.with_hat_correction(c.time_s, c.ax_m_s2);
  d.policy.cop_prior = c.prior;
  return d;
}

// The model of Winter's subject with the HAT calibration the analysis applies.
Model calibrated_model(const Body& body, Preset preset, const GaitKinematics& kin) {
  const auto& t = default_gait().angles.time_s;
  return make_model(with_hat_com_offset(body, calibrate_hat_com(body, preset, kin, t).offset_x_m),
                    preset);
}

// The kinematics of the ablation: what each idea buys, one added at a time to rigid segments: the
// root pinned (no hip path), one hip path for everything (the right one), both hips with the HAT
// on the right one, the HAT vertically on the pelvis centre; then the segments stretching as
// their markers do (`full`, the default).
struct Ablation {
  GaitKinematics full, pinned, one_hip, rigid, hat_on_right;
  Ablation(const DefaultGait& g, double cutoff_hz)
      : full(g.angles, g.events, cutoff_hz),
        pinned(without_hips(rigid_angles(g.angles), true), g.events, cutoff_hz),
        one_hip(without_hips(rigid_angles(g.angles), false), g.events, cutoff_hz),
        rigid(rigid_angles(g.angles), g.events, cutoff_hz),
        hat_on_right(rigid_angles(g.angles), g.events, cutoff_hz, HatPath::kRightHip) {}

  static SegmentAngles rigid_angles(SegmentAngles a) {
    for (auto& len : a.marker_length_m) len.clear();
    return a;
  }
  // Without the left hip's path, and with both_hips without the right one's as well.
  static SegmentAngles without_hips(SegmentAngles a, bool both_hips) {
    a.hip_l_x_m.clear();
    a.hip_l_y_m.clear();
    if (both_hips) a.hip_x_m.clear(), a.hip_y_m.clear();
    return a;
  }
};

// The windows of Winter's right leg the figures are taken over.
struct Windows {
  Interval stance, swing, single, dbl;
  explicit Windows(const GaitEvents& e)
      : stance([e](double x) { return x < e.toe_off_r_s; }),
        swing([e](double x) { return x >= e.toe_off_r_s; }),
        single([e](double x) { return x >= e.toe_off_l_s && x < e.heel_strike_l_s; }),
        dbl([e](double x) {
          return x < e.toe_off_l_s || (x >= e.heel_strike_l_s && x < e.toe_off_r_s);
        }) {}
};

void validate_preset(Preset preset, const Body& body, const Ablation& kins, const Windows& w,
                     std::vector<ValidationFigure>& out) {
  const auto& t = default_gait().angles.time_s;
  const Model table_model = make_model(body, preset);
  const Model model = calibrated_model(body, preset, kins.full),
              rigid_model = calibrated_model(body, preset, kins.rigid);
  const std::string name = preset_name(preset);
  const auto swing_and_single = [&](const Setting& set, const RightLeg& leg) {
    compare(out, set, "right_swing", w.swing, t, leg, false);
    compare(out, set, "right_single_support", w.single, t, leg, true);
  };
  InverseDynamicsOptions bottom_up;  // Winter's force plate supplied
  bottom_up.measured = winter_force_plate;
  compare(out, {name, "bottom_up_measured_grf"}, "right_stance", w.stance, t,
          right_leg(model, kins.full, t, bottom_up), false);
  struct Step {
    const char* method;
    const GaitKinematics* kin;
    const Model* model;
  };
  const std::array<Step, 5> steps = {
      {{"kinematics_only_pinned_root", &kins.pinned, &table_model},  // no hip path, as the paper
       {"kinematics_only_one_hip_path", &kins.one_hip, &table_model},
       {"kinematics_only_hat_on_right_hip", &kins.hat_on_right, &table_model},
       {"kinematics_only_uncalibrated_hat", &kins.rigid, &table_model},
       {"kinematics_only_rigid_segments", &kins.rigid, &rigid_model}}};
  for (const auto& [method, k, with] : steps)
    swing_and_single({name, method}, right_leg(*with, *k, t, {}));
  for (DoubleSupportSplit split :
       {DoubleSupportSplit::kMinEffort, DoubleSupportSplit::kSmoothTransition}) {
    InverseDynamicsOptions opt;
    opt.split = split;
    const RightLeg leg = right_leg(model, kins.full, t, opt);
    const Setting set{name, "kinematics_only_" + split_name(split)};
    // The split does not act outside double support: those windows once.
    if (split == DoubleSupportSplit::kMinEffort) swing_and_single(set, leg);
    compare(out, set, "double_support", w.dbl, t, leg, true);
  }
  // The analysis's default: the foot-contact split on the CoP-prior kinematics.
  const DefaultKinematicsOnly d = default_kinematics_only(model, kins.full);
  const RightLeg leg = right_leg(model, d.kin, t, d.policy);
  const Setting set{name, "kinematics_only_default"};
  swing_and_single(set, leg);
  compare(out, set, "double_support", w.dbl, t, leg, true);
}

}  // namespace

MomentResiduals moment_residuals(Preset preset, double cutoff_hz) {
  const DefaultGait& g = default_gait();
  const Body body = scale_body(g.height_m, g.mass_kg, g.lengths, g.geometry);
  const GaitKinematics kin(g.angles, g.events, cutoff_hz);
  const Model model = calibrated_model(body, preset, kin);
  MomentResiduals r;
  r.time_s = g.angles.time_s;
  r.events = g.events;
  InverseDynamicsOptions bottom_up;
  bottom_up.measured = winter_force_plate;
  const DefaultKinematicsOnly d = default_kinematics_only(model, kin);
  for (auto [series, opt] :
       {std::pair{&r.kinematics_only, d.policy}, std::pair{&r.bottom_up, bottom_up}}) {
    const auto id =
        inverse_dynamics(model, series == &r.kinematics_only ? d.kin : kin, r.time_s, opt);
    for (std::size_t i = 0; i < id.size(); ++i)
      for (int j = 0; j < 3; ++j) {
        const double error = (id[i].moment_nm[j] - g.ref_moment_nm[j][i]) / g.mass_kg;
        const bool on_plate = id[i].bottom_up[0];
        (*series)[j].push_back(series == &r.bottom_up && !on_plate ? std::nan("") : error);
      }
  }
  return r;
}

std::vector<ValidationFigure> validate(double cutoff_hz) {
  const DefaultGait& g = default_gait();
  const Body body = scale_body(g.height_m, g.mass_kg, g.lengths, g.geometry);
  const Ablation kins(g, cutoff_hz);
  const Windows w(g.events);
  std::vector<ValidationFigure> out;
  for (Preset preset : {Preset::kPaper6, Preset::kFoot7})
    validate_preset(preset, body, kins, w, out);
  data_baseline(out, body, w.single);
  return out;
}

}  // namespace og::api
