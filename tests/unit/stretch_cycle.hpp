#pragma once
// One smooth gait cycle whose thighs and shanks stretch by up to about 6 % (two or three harmonics
// per series, well below the 6 Hz cutoff), for the stretching chain's tests.
#include <cmath>

#include "core/gait_kinematics.hpp"

namespace og::test {

inline constexpr double kStride = 1.1;

// Smooth periodic kinematics: two harmonics per series, well below the 6 Hz cutoff.
inline SegmentAngles synthetic(bool with_hips) {
  SegmentAngles a;
  const int n = 110;
  for (int i = 0; i <= n; ++i) {
    const double w = 2 * kPi * i / n;
    a.time_s.push_back(kStride * i / n);
    for (int s = 0; s < kSegmentCount; ++s)
      a.angle_rad[s].push_back(0.1 * s - 0.3 + 0.4 * std::sin(w + s) + 0.1 * std::cos(2 * w - s));
    for (int s : {kThighR, kShankR, kThighL, kShankL})
      a.marker_length_m[s].push_back(0.4 + 0.015 * std::sin(w + 2 * s) +
                                     0.01 * std::cos(3 * w + s));
    if (!with_hips) continue;
    a.hip_x_m.push_back(1.2 * a.time_s.back() + 0.02 * std::sin(2 * w));
    a.hip_y_m.push_back(0.9 + 0.02 * std::cos(2 * w));
    a.hip_l_x_m.push_back(1.2 * a.time_s.back() + 0.03 + 0.02 * std::sin(2 * w + 1));
    a.hip_l_y_m.push_back(0.9 + 0.02 * std::cos(2 * w + 1));
  }
  return a;
}

inline const GaitEvents kEvents{0, 0.12 * kStride, 0.5 * kStride, 0.62 * kStride, kStride};

}  // namespace og::test
