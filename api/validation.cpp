#include "validation.hpp"

#include <cmath>
#include <functional>

#include "core/cop_prior.hpp"
#include "core/csv_table.hpp"
#include "core/embedded_data.hpp"
#include "core/hat_com_calibration.hpp"
#include "core/model.hpp"
#include "core/newton_euler.hpp"
#include "default_gait.hpp"
#include "names.hpp"
#include "types.hpp"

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
void compare(std::vector<ValidationFigure>& out, const Setting& set, const std::string& interval,
             const Interval& in, const std::vector<double>& t,
             const std::array<std::vector<double>, 3>& moment_nm, const std::vector<double>& fx_n,
             const std::vector<double>& fy_n, bool with_grf) {
  const DefaultGait& g = default_gait();
  const double bw = g.mass_kg * kGravity;
  const char* names[3] = {"ankle_r", "knee_r", "hip_r"};
  for (int j = 0; j < 3; ++j) {
    ValidationFigure f{set.model, set.method, interval, names[j], 0, "N m/kg", 0};
    f.rms = rms_over(t, in, moment_nm[j], g.ref_moment_nm[j], f.samples) / g.mass_kg;
    out.push_back(f);
  }
  if (!with_grf) return;
  const std::pair<const char*, const std::vector<double>*> grf[2] = {{"grf_r_fx", &fx_n},
                                                                     {"grf_r_fy", &fy_n}};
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
  std::array<std::vector<double>, 3> m;
  std::vector<double> fx, fy;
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
    m[0].push_back(on_shank_r.moment_nm);   // on the shank at the ankle: plantarflexor +
    m[1].push_back(-on_thigh_r.moment_nm);  // on the shank at the knee: extensor +
    m[2].push_back(on_hat.moment_nm);       // on the pelvis at the right hip: extensor +
    fx.push_back(ground.x());
    fy.push_back(ground.y());
  }
  compare(out, {"winter_a3_data", "top_down_a3"}, "right_single_support", in_ss, t, m, fx, fy,
          true);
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

// The analysis's default support policy, kinematics only (AnalysisOptions).
InverseDynamicsOptions default_policy() {
  InverseDynamicsOptions opt;
  opt.split = AnalysisOptions{}.double_support;
  return opt;
}

GaitKinematics with_default_residual_reduction(const Model& model, const GaitKinematics& kin) {
  if (!AnalysisOptions{}.cop_prior) return kin;
  const auto& t = default_gait().angles.time_s;
  const HatCorrection c = estimate_hat_correction(model, kin, t);
  return kin.with_hat_correction(c.time_s, c.ax_m_s2);
}

// The model of Winter's subject with the HAT calibration the analysis applies.
Model calibrated_model(const Body& body, Preset preset, const GaitKinematics& kin) {
  const auto& t = default_gait().angles.time_s;
  return make_model(with_hat_com_offset(body, calibrate_hat_com(body, preset, kin, t).offset_x_m),
                    preset);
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
  const GaitKinematics default_kin = with_default_residual_reduction(model, kin);
  for (auto [series, opt] :
       {std::pair{&r.kinematics_only, default_policy()}, std::pair{&r.bottom_up, bottom_up}}) {
    const auto id =
        inverse_dynamics(model, series == &r.kinematics_only ? default_kin : kin, r.time_s, opt);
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
  const GaitKinematics kin(g.angles, g.events, cutoff_hz);
  // What each idea buys, one added at a time to rigid segments: the root pinned (no hip path), one
  // hip path for everything (the right one), both hips with the HAT on the right one, the HAT
  // vertically on the pelvis centre, the HAT calibration; then the segments stretching as their
  // markers do (the default).
  SegmentAngles rigid = g.angles;
  for (auto& len : rigid.marker_length_m) len.clear();
  SegmentAngles without_hip = rigid, one_hip = rigid;
  for (auto* v : {&without_hip.hip_x_m, &without_hip.hip_y_m, &without_hip.hip_l_x_m,
                  &without_hip.hip_l_y_m, &one_hip.hip_l_x_m, &one_hip.hip_l_y_m})
    v->clear();
  const GaitKinematics kin_pinned(without_hip, g.events, cutoff_hz);
  const GaitKinematics kin_one_hip(one_hip, g.events, cutoff_hz);
  const GaitKinematics kin_rigid(rigid, g.events, cutoff_hz);
  const GaitKinematics kin_hat_on_right(rigid, g.events, cutoff_hz, HatPath::kRightHip);
  const auto& t = g.angles.time_s;
  const GaitEvents& e = g.events;
  const Interval stance = [&](double x) { return x < e.toe_off_r_s; };
  const Interval swing = [&](double x) { return x >= e.toe_off_r_s; };
  const Interval single = [&](double x) { return x >= e.toe_off_l_s && x < e.heel_strike_l_s; };
  const Interval dbl = [&](double x) {
    return x < e.toe_off_l_s || (x >= e.heel_strike_l_s && x < e.toe_off_r_s);
  };

  std::vector<ValidationFigure> out;
  for (Preset preset : {Preset::kPaper6, Preset::kFoot7}) {
    const Model table_model = make_model(body, preset);
    const auto calibrated = [&](const GaitKinematics& k) {
      return calibrated_model(body, preset, k);
    };
    const Model model = calibrated(kin), rigid_model = calibrated(kin_rigid);
    const auto run = [&](const InverseDynamicsOptions& opt, std::array<std::vector<double>, 3>& m,
                         std::vector<double>& fx, std::vector<double>& fy,
                         const GaitKinematics* k = nullptr, const Model* with = nullptr) {
      for (const auto& s : inverse_dynamics(with ? *with : model, k ? *k : kin, t, opt)) {
        for (int j = 0; j < 3; ++j) m[j].push_back(s.moment_nm[j]);
        fx.push_back(s.grf_n[0].x());
        fy.push_back(s.grf_n[0].y());
      }
    };
    const std::string name = preset_name(preset);
    {  // Winter's force plate supplied: bottom-up.
      InverseDynamicsOptions opt;
      opt.measured = winter_force_plate;
      std::array<std::vector<double>, 3> m;
      std::vector<double> fx, fy;
      run(opt, m, fx, fy);
      compare(out, {name, "bottom_up_measured_grf"}, "right_stance", stance, t, m, fx, fy, false);
    }
    struct Step {
      const char* method;
      const GaitKinematics* kin;
      const Model* model;
    };
    const std::array<Step, 5> steps = {
        {{"kinematics_only_pinned_root", &kin_pinned, &table_model},  // no hip path, as the paper
         {"kinematics_only_one_hip_path", &kin_one_hip, &table_model},
         {"kinematics_only_hat_on_right_hip", &kin_hat_on_right, &table_model},
         {"kinematics_only_uncalibrated_hat", &kin_rigid, &table_model},
         {"kinematics_only_rigid_segments", &kin_rigid, &rigid_model}}};
    for (const auto& [method, k, with] : steps) {
      std::array<std::vector<double>, 3> m;
      std::vector<double> fx, fy;
      run({}, m, fx, fy, k, with);
      const Setting set{name, method};
      compare(out, set, "right_swing", swing, t, m, fx, fy, false);
      compare(out, set, "right_single_support", single, t, m, fx, fy, true);
    }
    for (DoubleSupportSplit split :
         {DoubleSupportSplit::kMinEffort, DoubleSupportSplit::kSmoothTransition}) {
      InverseDynamicsOptions opt;
      opt.split = split;
      std::array<std::vector<double>, 3> m;
      std::vector<double> fx, fy;
      run(opt, m, fx, fy);
      const Setting set{name, "kinematics_only_" + split_name(split)};
      if (split ==
          DoubleSupportSplit::kMinEffort) {  // the split does not act outside double support
        compare(out, set, "right_swing", swing, t, m, fx, fy, false);
        compare(out, set, "right_single_support", single, t, m, fx, fy, true);
      }
      compare(out, set, "double_support", dbl, t, m, fx, fy, true);
    }
    {  // The analysis's default: the foot-contact split on the CoP-prior kinematics.
      const GaitKinematics k = with_default_residual_reduction(model, kin);
      std::array<std::vector<double>, 3> m;
      std::vector<double> fx, fy;
      run(default_policy(), m, fx, fy, &k);
      const Setting set{name, "kinematics_only_default"};
      compare(out, set, "right_swing", swing, t, m, fx, fy, false);
      compare(out, set, "right_single_support", single, t, m, fx, fy, true);
      compare(out, set, "double_support", dbl, t, m, fx, fy, true);
    }
  }
  const Interval single_ss = single;
  data_baseline(out, body, single_ss);
  return out;
}

}  // namespace og::api
