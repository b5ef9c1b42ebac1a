#include "gait_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace og {

namespace {
constexpr double kWindowTolS = 1e-9;  // a stride's own ends, on its clock
}  // namespace

GaitKinematics::GaitKinematics(const SegmentAngles& a, const GaitEvents& events, double cutoff_hz,
                               HatPath hat)
    : events_(events), hat_(hat) {
  const int n = static_cast<int>(a.time_s.size()) - 1;
  const bool window = a.time_s.front() < 0 || a.time_s.back() > events.stride_time_s + kWindowTolS;
  if (window) window_start_s_ = a.time_s.front();
  const double period_s = window ? a.time_s.back() - a.time_s.front() : events.stride_time_s;
  // The resampled samples of the stride's own cycle (the last one closes it), also in a window.
  std::vector<int> in_stride;
  for (int i = 0; i < n; ++i) {
    const double t_s = window_start_s_ + period_s * i / n;
    if (t_s > -kWindowTolS && t_s < events.stride_time_s - kWindowTolS) in_stride.push_back(i);
  }
  std::vector<PeriodicSignal> signals;
  for (const auto& series : a.angle_rad)
    signals.emplace_back(resample_uniform(a.time_s, series, n), period_s, cutoff_hz);
  for (const auto* series : {&a.hip_x_m, &a.hip_y_m, &a.hip_l_x_m, &a.hip_l_y_m})
    if (!series->empty()) {
      signals.emplace_back(resample_uniform(a.time_s, *series, n), period_s, cutoff_hz);
      ++hip_signals_;
    }
  for (int seg = 0; seg < kSegmentCount; ++seg) {
    const auto& len = a.marker_length_m[seg];
    if (len.empty()) continue;
    const std::string what = std::string("marker length of ") + kSegmentNames[seg];
    if (seg != kThighR && seg != kShankR && seg != kThighL && seg != kShankL)
      throw std::invalid_argument(what + ": only thighs and shanks stretch");
    auto stretch = resample_uniform(a.time_s, len, n);
    double mean = 0;  // over the stride's own cycle
    for (int i : in_stride) mean += stretch[i] / static_cast<double>(in_stride.size());
    for (double& v : stretch) {
      if (!(v > 0)) throw std::invalid_argument(what + " must be positive");
      v = v / mean - 1;
    }
    signals.emplace_back(stretch, period_s, cutoff_hz);
    stretch_segments_.push_back(seg);
  }
  bank_ = PeriodicSignalBank(signals);
}

KinematicSample GaitKinematics::at(double t) const {
  std::array<SignalSample, kSegmentCount + 4 + kSegmentCount> v;
  bank_.at(t - window_start_s_, v.data());
  KinematicSample s{};
  for (int i = 0; i < kSegmentCount; ++i) {
    s.q[i] = v[i].value;
    s.qd[i] = v[i].rate;
    s.qdd[i] = v[i].accel;
  }
  if (hip_signals_ >= 2) {
    s.has_hip = true;
    for (int side = 0; side < 2; ++side) {
      if (side == 1 && hip_signals_ == 2) {  // the right hip stands for both
        s.hip_pos_m[1] = s.hip_pos_m[0];
        s.hip_vel_m_s[1] = s.hip_vel_m_s[0];
        s.hip_acc_m_s2[1] = s.hip_acc_m_s2[0];
        break;
      }
      const SignalSample& x = v[kSegmentCount + 2 * side];
      const SignalSample& y = v[kSegmentCount + 2 * side + 1];
      s.hip_pos_m[side] = Vec2(x.value, y.value);
      s.hip_vel_m_s[side] = Vec2(x.rate, y.rate);
      s.hip_acc_m_s2[side] = Vec2(x.accel, y.accel);
    }
    const auto& [right, left] = s.hip_acc_m_s2;
    s.hat_acc_m_s2 =
        hat_ == HatPath::kRightHip ? right : Vec2(right.x(), 0.5 * (right.y() + left.y()));
  }
  if (!correction_t_.empty())
    s.hat_correction_m_s2.x() = periodic_linear(t, correction_t_, correction_ax_);
  if (!vertical_t_.empty())
    s.hat_correction_m_s2.y() = periodic_linear(t, vertical_t_, vertical_ay_);
  for (std::size_t k = 0; k < stretch_segments_.size(); ++k) {
    const int seg = stretch_segments_[k];
    const SignalSample& e = v[kSegmentCount + hip_signals_ + k];
    s.stretch[seg] = e.value;
    s.stretch_rate_1_s[seg] = e.rate;
    s.stretch_acc_1_s2[seg] = e.accel;
  }
  return s;
}

std::vector<KinematicSample> GaitKinematics::sample(const std::vector<double>& times_s) const {
  std::vector<KinematicSample> out;
  out.reserve(times_s.size());
  for (double t : times_s) out.push_back(at(t));
  return out;
}

GaitKinematics GaitKinematics::with_hat_correction(const std::vector<double>& times_s,
                                                   const std::vector<double>& ax_m_s2) const {
  GaitKinematics k = *this;
  k.correction_t_ = times_s;
  k.correction_ax_ = ax_m_s2;
  return k;
}

GaitKinematics GaitKinematics::with_hat_vertical_correction(
    const std::vector<double>& times_s, const std::vector<double>& ay_m_s2) const {
  GaitKinematics k = *this;
  k.vertical_t_ = times_s;
  k.vertical_ay_ = ay_m_s2;
  return k;
}

double GaitKinematics::periodic_linear(double t, const std::vector<double>& x,
                                       const std::vector<double>& y) const {
  const double T = events_.stride_time_s;
  t = std::fmod(t, T);
  if (t < 0) t += T;
  const auto hi = std::upper_bound(x.begin(), x.end(), t);
  const std::size_t n = x.size();
  const std::size_t j = hi == x.end() ? 0 : static_cast<std::size_t>(hi - x.begin());
  const std::size_t i = j == 0 ? n - 1 : j - 1;
  const double t0 = x[i], t1 = j == 0 ? x[0] + T : x[j];
  const double tt = t < t0 ? t + T : t;
  const double w = t1 > t0 ? (tt - t0) / (t1 - t0) : 0.0;
  return y[i] + w * (y[j] - y[i]);
}

}  // namespace og
