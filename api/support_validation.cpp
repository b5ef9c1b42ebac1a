#include "support_validation.hpp"

#include <algorithm>
#include <cmath>

#include "core/cop_prior.hpp"
#include "core/hat_com_calibration.hpp"
#include "core/inverse_dynamics.hpp"
#include "force_plate_sets.hpp"
#include "names.hpp"

namespace og::api {
namespace {

constexpr const char* kJoints[3] = {"ankle", "knee", "hip"};

struct Rms {
  double sum = 0;
  int n = 0;
  void add(double model, double measured) {
    if (!std::isfinite(model) || !std::isfinite(measured)) return;
    sum += (model - measured) * (model - measured);
    ++n;
  }
  double value() const { return n ? std::sqrt(sum / n) : std::nan(""); }
};

// The largest change between neighbouring samples, per unit time.
double max_rate(const std::vector<double>& t, const std::vector<double>& x) {
  double r = 0;
  for (std::size_t i = 1; i < x.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(x[i - 1]))
      r = std::max(r, std::abs(x[i] - x[i - 1]) / (t[i] - t[i - 1]));
  return r;
}

void evaluate(std::vector<SupportFigure>& out, const ForcePlateSet& set, Preset preset,
              DoubleSupportSplit split, bool cop_prior, double cutoff_hz) {
  std::vector<double> t = set.angles.time_s;
  t.pop_back();  // the last sample closes the cycle
  const GaitKinematics measured_kin(set.angles, set.events, cutoff_hz);
  const Body body = with_hat_com_offset(
      set.body, calibrate_hat_com(set.body, preset, measured_kin, t).offset_x_m);
  const Model model = make_model(body, preset);
  GaitKinematics kin = measured_kin;
  if (cop_prior) {
    const HatCorrection c = estimate_hat_correction(model, measured_kin, t);
    kin = measured_kin.with_hat_correction(c.time_s, c.ax_m_s2);
  }
  InverseDynamicsOptions opt;
  opt.split = split;
  const auto id = inverse_dynamics(model, kin, t, opt);
  const double mass = body.mass_kg, bw = mass * kGravity;
  const auto add = [&](const std::string& interval, const std::string& quantity, double value,
                       const char* unit, int samples) {
    out.push_back({set.name, preset_name(preset), split_name(split),
                   cop_prior ? "cop_prior" : "none", interval, quantity, value, unit, samples});
  };
  const auto ph = phases(set.events);
  for (const Side side : {Side::kRight, Side::kLeft}) {
    const int f = static_cast<int>(side);
    const std::string sx = suffix(side);
    if (!set.fy_n[f].empty()) {
      for (const bool in_ds : {true, false}) {
        Rms fx, fy;
        for (std::size_t i = 0; i < t.size(); ++i) {
          const Phase& p = phase_at(ph, t[i]);
          const bool ds = p.kind == PhaseKind::kDoubleSupport;
          if (ds != in_ds || (!ds && p.root != side)) continue;
          fx.add(id[i].grf_n[f].x() / bw, set.fx_n[f][i] / bw);
          fy.add(id[i].grf_n[f].y() / bw, set.fy_n[f][i] / bw);
        }
        const char* interval = in_ds ? "double_support" : "single_support";
        add(interval, "grf_" + sx + "_fx", fx.value(), "BW", fx.n);
        add(interval, "grf_" + sx + "_fy", fy.value(), "BW", fy.n);
      }
    }
    if (!set.moment_nm[f][0].empty()) {
      for (const bool in_ds : {true, false}) {
        for (int j = 0; j < 3; ++j) {
          Rms m;
          for (std::size_t i = 0; i < t.size(); ++i) {
            const Phase& p = phase_at(ph, t[i]);
            const bool ds = p.kind == PhaseKind::kDoubleSupport;
            if (ds != in_ds || (!ds && p.root != side)) continue;
            m.add(id[i].moment_nm[3 * f + j] / mass, set.moment_nm[f][j][i] / mass);
          }
          add(in_ds ? "double_support" : "single_support", std::string(kJoints[j]) + "_" + sx,
              m.value(), "N m/kg", m.n);
        }
      }
      double model_peak = 0, measured_peak = 0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        model_peak = std::max(model_peak, id[i].moment_nm[3 * f]);
        if (std::isfinite(set.moment_nm[f][0][i]))
          measured_peak = std::max(measured_peak, set.moment_nm[f][0][i]);
      }
      add("stance", "ankle_" + sx + "_peak_ratio", model_peak / measured_peak, "model / measured",
          static_cast<int>(t.size()));
    }
    double off_foot = 0;
    int loaded = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (!(id[i].grf_n[f].y() > 0.05 * bw) || !std::isfinite(id[i].cop_rel_ankle_x_m[f])) continue;
      ++loaded;
      const double th = kin.at(t[i]).q[foot_of(side)];
      const double heel = rotate(th, body.foot.heel_m).x(), toe = rotate(th, body.foot.toe_m).x();
      const double cop = id[i].cop_rel_ankle_x_m[f];
      off_foot = std::max({off_foot, heel - cop, cop - toe});
    }
    add("cycle", "cop_" + sx + "_off_foot_max", off_foot, "m", loaded);
  }
  for (int j = 0; j < 3; ++j) {
    double model_rate = 0, measured_rate = 0;
    for (int f = 0; f < 2; ++f) {
      std::vector<double> m;
      for (const auto& s : id) m.push_back(s.moment_nm[3 * f + j] / mass);
      model_rate = std::max(model_rate, max_rate(t, m));
      if (set.moment_nm[f][j].empty()) continue;
      std::vector<double> ref(set.moment_nm[f][j].begin(), set.moment_nm[f][j].end() - 1);
      for (double& x : ref) x /= mass;
      measured_rate = std::max(measured_rate, max_rate(t, ref));
    }
    add("cycle", std::string("max_rate_") + kJoints[j], model_rate, "N m/kg/s",
        static_cast<int>(t.size()));
    if (measured_rate > 0)
      add("cycle", std::string("measured_max_rate_") + kJoints[j], measured_rate, "N m/kg/s",
          static_cast<int>(t.size()));
  }
}

}  // namespace

std::vector<SupportFigure> support_validation(double cutoff_hz) {
  std::vector<SupportFigure> out;
  for (const auto& set : force_plate_sets())
    for (const Preset preset : {Preset::kPaper6, Preset::kFoot7})
      for (const DoubleSupportSplit split :
           {DoubleSupportSplit::kMinEffort, DoubleSupportSplit::kSmoothTransition,
            DoubleSupportSplit::kFootContact})
        for (const bool cop_prior : {false, true})
          evaluate(out, set, preset, split, cop_prior, cutoff_hz);
  return out;
}

}  // namespace og::api
