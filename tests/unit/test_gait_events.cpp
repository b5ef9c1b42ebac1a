// Gait events from kinematics (Zeni et al. 2008) on Winter's gait, whose true events come from his
// force plate: accuracy, strides cut by the ends of the series, noise, stride choice.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "analysis/default_gait.hpp"
#include "core/gait_events.hpp"

namespace {

using og::BothFeetEvents;
using og::SegmentAngles;

constexpr double kFrame = 1.501 / 105;  // Winter's frame interval, s (69.9 Hz)

const og::api::DefaultGait& winter() { return og::api::default_gait(); }

og::Body winter_body() {
  const auto& g = winter();
  return og::scale_body(g.height_m, g.mass_kg, g.lengths, g.geometry);
}

// The samples of a within [t0, t1].
SegmentAngles window(const SegmentAngles& a, double t0, double t1) {
  SegmentAngles out;
  for (std::size_t i = 0; i < a.time_s.size(); ++i) {
    if (a.time_s[i] < t0 || a.time_s[i] > t1) continue;
    out.time_s.push_back(a.time_s[i]);
    for (int s = 0; s < og::kSegmentCount; ++s) out.angle_rad[s].push_back(a.angle_rad[s][i]);
  }
  return out;
}

// The events of `times` more than `margin` inside [t0, t1].
std::vector<double> inside(const std::vector<double>& times, double t0, double t1, double margin) {
  std::vector<double> out;
  for (double t : times)
    if (t > t0 + margin && t < t1 - margin) out.push_back(t);
  return out;
}

// The detected event of `times` nearest to t (NaN when there is none).
double nearest(const std::vector<double>& times, double t) {
  double best = std::nan("");
  for (double v : times)
    if (!(std::abs(v - t) >= std::abs(best - t))) best = v;
  return best;
}

TEST(GaitEvents, ThreeStridesOfWinterGaitMatchHisForcePlateEvents) {
  const auto& g = winter();
  const double T = g.events.stride_time_s;
  const BothFeetEvents ev = og::detect_gait_events(og::repeat_stride(g.angles, 3), winter_body());
  // One heel strike and one toe-off per foot and stride; none is lost or doubled.
  ASSERT_EQ(ev[0].heel_strike_s.size(), 3u);  // the 4th (t = 3T) is the last sample
  EXPECT_EQ(ev[0].toe_off_s.size(), 3u);
  EXPECT_EQ(ev[1].heel_strike_s.size(), 3u);
  EXPECT_EQ(ev[1].toe_off_s.size(), 3u);
  struct Check {
    const char* name;
    const std::vector<double>& detected;
    double truth_s, tolerance_frames;
  };
  // Toe-offs: within 2 frames as asked. Heel strikes: Zeni's heel maximum precedes Winter's
  // force-plate contact by 2.7 frames (the heel retracts 2.7 cm in terminal swing, frames 25-28),
  // so the check there is 3 frames and the bias itself is pinned below.
  const Check checks[] = {{"heel_strike_r", ev[0].heel_strike_s, T, 3},
                          {"toe_off_l", ev[1].toe_off_s, g.events.toe_off_l_s, 2},
                          {"heel_strike_l", ev[1].heel_strike_s, g.events.heel_strike_l_s, 3},
                          {"toe_off_r", ev[0].toe_off_s, g.events.toe_off_r_s, 2}};
  for (const auto& c : checks) {
    for (int stride = 0; stride < 3; ++stride) {
      const double truth = c.truth_s + stride * T;
      const double d = nearest(c.detected, truth);
      std::printf("%-14s stride %d: detected %.4f s, true %.4f s, error %+.4f s = %+.2f frames\n",
                  c.name, stride, d, truth, d - truth, (d - truth) / kFrame);
      EXPECT_LE(std::abs(d - truth), c.tolerance_frames * kFrame) << c.name << " stride " << stride;
    }
  }
  EXPECT_NEAR(nearest(ev[0].heel_strike_s, T) - T, -2.7 * kFrame, 0.5 * kFrame);
}

TEST(GaitEvents, StridesCutByTheEndsOfTheSeriesGiveNoEvents) {
  const auto& g = winter();
  const double T = g.events.stride_time_s;
  const SegmentAngles three = og::repeat_stride(g.angles, 3);
  const BothFeetEvents all = og::detect_gait_events(three, winter_body());
  // Start in right mid-stance and end in left mid-stance: partial strides at both ends.
  const double t0 = 0.3, t1 = 2.5;
  const BothFeetEvents cut = og::detect_gait_events(window(three, t0, t1), winter_body());
  for (int side = 0; side < 2; ++side) {
    for (auto member : {&og::FootEvents::heel_strike_s, &og::FootEvents::toe_off_s}) {
      const auto expected = inside(all[side].*member, t0, t1, 0.0);
      const auto& got = cut[side].*member;
      ASSERT_EQ(got.size(), expected.size()) << "side " << side;
      for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], expected[i], 0.002);
    }
  }
  // Right heel strikes at 0.95 and 1.93 s (2.92 s is past the end): one complete stride; the
  // right toe-off at 0.61 s has no heel strike before it.
  const auto strides = og::complete_strides(cut);
  ASSERT_EQ(strides.size(), 1u);
  EXPECT_NEAR(strides[0].next_heel_strike_r_s - strides[0].heel_strike_r_s, T, 1e-6);
  EXPECT_FALSE(og::pick_stride(cut, 1).has_value());
}

TEST(GaitEvents, PicksTheStrideByIndex) {
  const auto& g = winter();
  const double T = g.events.stride_time_s;
  const BothFeetEvents ev = og::detect_gait_events(og::repeat_stride(g.angles, 3), winter_body());
  // Right heel strikes 0.04 s before T, 2T and 3T: two complete strides.
  ASSERT_EQ(og::complete_strides(ev).size(), 2u);
  const auto first = og::pick_stride(ev);
  const auto second = og::pick_stride(ev, 1);
  ASSERT_TRUE(first && second);
  EXPECT_NEAR(second->heel_strike_r_s - first->heel_strike_r_s, T, 1e-6);
  EXPECT_FALSE(og::pick_stride(ev, 2).has_value());
  EXPECT_FALSE(og::pick_stride(ev, -1).has_value());
  const og::GaitEvents e = og::cycle_events(*second);
  EXPECT_EQ(e.heel_strike_r_s, 0.0);
  EXPECT_NEAR(e.stride_time_s, T, 1e-6);
  EXPECT_TRUE(og::check_events(e).empty()) << og::check_events(e);
  // The second stride starts at the detected heel strike 0.04 s before 2T.
  EXPECT_NEAR(second->toe_off_r_s, 2 * T + g.events.toe_off_r_s, 2 * kFrame);
}

// White noise on every angle sample (marker-based angles carry about 0.5-1 deg): no event is lost
// or doubled away from the ends (an event a few frames from an end may go either way).
TEST(GaitEvents, NoiseMakesNoExtraEvents) {
  const auto& g = winter();
  const SegmentAngles clean = og::repeat_stride(g.angles, 10);
  const double t0 = clean.time_s.front(), t1 = clean.time_s.back();
  const BothFeetEvents ref = og::detect_gait_events(clean, winter_body());
  for (double sigma_deg : {0.5, 1.0, 2.0}) {
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, og::rad(sigma_deg));
    SegmentAngles noisy = clean;
    for (auto& series : noisy.angle_rad)
      for (double& v : series) v += noise(rng);
    const BothFeetEvents ev = og::detect_gait_events(noisy, winter_body());
    double worst = 0;
    for (int side = 0; side < 2; ++side) {
      for (auto member : {&og::FootEvents::heel_strike_s, &og::FootEvents::toe_off_s}) {
        const auto got = inside(ev[side].*member, t0, t1, 0.1);
        const auto want = inside(ref[side].*member, t0, t1, 0.1);
        ASSERT_EQ(got.size(), want.size()) << "noise " << sigma_deg << " deg, side " << side;
        for (std::size_t i = 0; i < got.size(); ++i)
          worst = std::max(worst, std::abs(got[i] - want[i]));
      }
    }
    std::printf("noise %.1f deg: worst event shift %.4f s = %.2f frames\n", sigma_deg, worst,
                worst / kFrame);
    EXPECT_LE(worst, 2 * kFrame) << "noise " << sigma_deg << " deg";
  }
}

TEST(GaitEvents, UnevenSamplingFindsTheSameEvents) {
  const auto& g = winter();
  const SegmentAngles even = og::repeat_stride(g.angles, 3);
  SegmentAngles uneven;  // every third sample dropped
  for (std::size_t i = 0; i < even.time_s.size(); ++i) {
    if (i % 3 == 1 && i + 1 < even.time_s.size()) continue;
    uneven.time_s.push_back(even.time_s[i]);
    for (int s = 0; s < og::kSegmentCount; ++s) uneven.angle_rad[s].push_back(even.angle_rad[s][i]);
  }
  const BothFeetEvents a = og::detect_gait_events(even, winter_body());
  const BothFeetEvents b = og::detect_gait_events(uneven, winter_body());
  for (int side = 0; side < 2; ++side) {
    for (auto member : {&og::FootEvents::heel_strike_s, &og::FootEvents::toe_off_s}) {
      ASSERT_EQ((b[side].*member).size(), (a[side].*member).size());
      for (std::size_t i = 0; i < (a[side].*member).size(); ++i)
        EXPECT_NEAR((b[side].*member)[i], (a[side].*member)[i], kFrame);
    }
  }
}

TEST(GaitEvents, OneStrideAsTheArraysGiveIt) {
  const auto& g = winter();
  const auto e = og::detect_cycle_events(g.angles, winter_body());
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->heel_strike_r_s, 0.0);
  EXPECT_DOUBLE_EQ(e->stride_time_s, g.events.stride_time_s);
  EXPECT_NEAR(e->toe_off_l_s, g.events.toe_off_l_s, 2 * kFrame);
  EXPECT_NEAR(e->heel_strike_l_s, g.events.heel_strike_l_s, 3 * kFrame);
  EXPECT_NEAR(e->toe_off_r_s, g.events.toe_off_r_s, 2 * kFrame);
  // A stride in which the feet hardly move has no events.
  SegmentAngles still = g.angles;
  for (auto& series : still.angle_rad)
    for (double& v : series) v = 0.0;
  EXPECT_FALSE(og::detect_cycle_events(still, winter_body()).has_value());
}

}  // namespace
