// A stride low-passed within a window of its recording (gait_kinematics.hpp; the plug_in_gait
// preset, analysis/pipeline.cpp): the filter's wrap then lies at the window's ends, so a series
// that does not repeat over the stride keeps its acceleration at the stride's ends, where the
// stride low-passed alone joins its end to its start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/gait_kinematics.hpp"

namespace og {
namespace {

constexpr double kStrideS = 1.1, kRateHz = 100, kCutoffHz = 30;
constexpr double kAmplitudeRad = 0.3, kFrequencyHz = 1.3, kDriftRadPerS = 0.1;
const double kOmega = 2 * std::numbers::pi * kFrequencyHz;

double angle_rad(double t_s) {
  return kAmplitudeRad * std::sin(kOmega * t_s) + kDriftRadPerS * t_s;
}
double accel_rad_s2(double t_s) {
  return -kAmplitudeRad * kOmega * kOmega * std::sin(kOmega * t_s);
}

// Frames from t0 to t1 on the stride's clock, every segment on the same angle.
SegmentAngles frames(double t0_s, double t1_s) {
  SegmentAngles a;
  const int n = static_cast<int>(std::lround((t1_s - t0_s) * kRateHz));
  for (int i = 0; i <= n; ++i) {
    const double t = t0_s + (t1_s - t0_s) * i / n;
    a.time_s.push_back(t);
    for (auto& s : a.angle_rad) s.push_back(angle_rad(t));
  }
  return a;
}

// The worst acceleration error over the stride's samples, of the series' peak acceleration.
double worst_accel_error(const GaitKinematics& k) {
  double worst = 0;
  for (int i = 0; i <= 110; ++i) {
    const double t = kStrideS * i / 110;
    worst = std::max(worst, std::abs(k.at(t).qdd[kShankR] - accel_rad_s2(t)));
  }
  return worst / (kAmplitudeRad * kOmega * kOmega);
}

TEST(StrideWindow, AStrideWithinItsRecordingKeepsItsAccelerationAtTheEnds) {
  const GaitEvents events{0.0, 0.12 * kStrideS, 0.5 * kStrideS, 0.62 * kStrideS, kStrideS};
  const GaitKinematics alone(frames(0, kStrideS), events, kCutoffHz);
  const GaitKinematics within(frames(-0.5, kStrideS + 0.5), events, kCutoffHz);
  const double e_alone = worst_accel_error(alone), e_within = worst_accel_error(within);
  std::printf("worst acceleration error over the stride, of the peak: alone %.4f, within %.4f\n",
              e_alone, e_within);
  // Measured 0.028 within (the window's own wrap, 0.5 s from the stride, still leaks into its
  // ends) against 20 alone.
  EXPECT_LT(e_within, 0.05);
  EXPECT_GT(e_alone, 100 * e_within);
  // The angle itself, on the stride's clock, at a frame inside the stride.
  EXPECT_NEAR(within.at(0.5).q[kTrunk], angle_rad(0.5), 1e-3);
}

}  // namespace
}  // namespace og
