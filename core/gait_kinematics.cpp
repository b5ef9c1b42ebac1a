#include "gait_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace og {

GaitKinematics::GaitKinematics(const SegmentAngles& a, const GaitEvents& events, double cutoff_hz,
                               HatPath hat)
    : events_(events), hat_(hat) {
  const int n = static_cast<int>(a.time_s.size()) - 1;
  signals_.reserve(kSegmentCount);
  for (const auto& series : a.angle_rad)
    signals_.emplace_back(resample_uniform(a.time_s, series, n), events.stride_time_s, cutoff_hz);
  for (const auto* series : {&a.hip_x_m, &a.hip_y_m, &a.hip_l_x_m, &a.hip_l_y_m})
    if (!series->empty())
      hip_.emplace_back(resample_uniform(a.time_s, *series, n), events.stride_time_s, cutoff_hz);
  for (int seg = 0; seg < kSegmentCount; ++seg) {
    const auto& len = a.marker_length_m[seg];
    if (len.empty()) continue;
    const std::string what = std::string("marker length of ") + kSegmentNames[seg];
    if (seg != kThighR && seg != kShankR && seg != kThighL && seg != kShankL)
      throw std::invalid_argument(what + ": only thighs and shanks stretch");
    auto stretch = resample_uniform(a.time_s, len, n);
    double mean = 0;
    for (int i = 0; i < n; ++i) mean += stretch[i] / n;  // the last sample closes the cycle
    for (double& v : stretch) {
      if (!(v > 0)) throw std::invalid_argument(what + " must be positive");
      v = v / mean - 1;
    }
    stretch_.emplace_back(seg, PeriodicSignal(stretch, events.stride_time_s, cutoff_hz));
  }
}

KinematicSample GaitKinematics::at(double t) const {
  KinematicSample s{};
  for (int i = 0; i < kSegmentCount; ++i) {
    const auto v = signals_[i].at(t);
    s.q[i] = v.value;
    s.qd[i] = v.rate;
    s.qdd[i] = v.accel;
  }
  if (hip_.size() >= 2) {
    s.has_hip = true;
    for (int side = 0; side < 2; ++side) {
      if (side == 1 && hip_.size() == 2) {  // the right hip stands for both
        s.hip_pos_m[1] = s.hip_pos_m[0];
        s.hip_vel_m_s[1] = s.hip_vel_m_s[0];
        s.hip_acc_m_s2[1] = s.hip_acc_m_s2[0];
        break;
      }
      const auto x = hip_[2 * side].at(t), y = hip_[2 * side + 1].at(t);
      s.hip_pos_m[side] = Vec2(x.value, y.value);
      s.hip_vel_m_s[side] = Vec2(x.rate, y.rate);
      s.hip_acc_m_s2[side] = Vec2(x.accel, y.accel);
    }
    const auto& [right, left] = s.hip_acc_m_s2;
    s.hat_acc_m_s2 =
        hat_ == HatPath::kRightHip ? right : Vec2(right.x(), 0.5 * (right.y() + left.y()));
  }
  if (!correction_t_.empty()) s.hat_correction_m_s2 = Vec2(periodic_linear(t), 0);
  for (const auto& [seg, signal] : stretch_) {
    const auto v = signal.at(t);
    s.stretch[seg] = v.value;
    s.stretch_rate_1_s[seg] = v.rate;
    s.stretch_acc_1_s2[seg] = v.accel;
  }
  return s;
}

GaitKinematics GaitKinematics::with_hat_correction(const std::vector<double>& times_s,
                                                   const std::vector<double>& ax_m_s2) const {
  GaitKinematics k = *this;
  k.correction_t_ = times_s;
  k.correction_ax_ = ax_m_s2;
  return k;
}

double GaitKinematics::periodic_linear(double t) const {
  const auto& x = correction_t_;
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
  return correction_ax_[i] + w * (correction_ax_[j] - correction_ax_[i]);
}

}  // namespace og
