// Segments that stretch as their markers do (gait_kinematics.hpp, chain_evaluation.hpp): the
// accelerations and end-frame velocity evaluate_chain gives against finite differences of the
// test's own positions, built from the stretched link vectors (1 + e) W.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "chain_configs.hpp"
#include "core/chain_evaluation.hpp"
#include "stretch_cycle.hpp"

namespace og {
namespace {

using test::kEvents;
using test::kStride;
using test::synthetic;

using Config = test::ChainConfig;
constexpr const auto& kConfigs = test::kChainConfigs;

// Position of link i's COM (or, with com false, of its root-side joint) relative to link `from`'s
// root-side joint, with every link vector scaled by 1 + its stretch.
Vec2 stretched(const Chain& c, const KinematicSample& ks, int from, int i, bool com = true) {
  Vec2 p(0, 0);
  const auto scale = [&](int k) { return 1 + ks.stretch[c.links[k].segment]; };
  const auto vec = [&](int k, const Vec2& body) -> Vec2 {
    return scale(k) * rotate(ks.q[c.links[k].segment], body);
  };
  for (int k = from; k < i; ++k) p += vec(k, c.links[k].next_m);
  for (int k = i; k < from; ++k) p -= vec(k, c.links[k].next_m);
  return com ? Vec2(p + vec(i, c.links[i].com_m)) : p;
}

template <class F>
Vec2 d1(F f, double t, double h = 1e-4) {
  return (f(t + h) - f(t - h)) / (2 * h);
}
template <class F>
Vec2 d2(F f, double t, double h = 1e-4) {
  return (f(t + h) - 2 * f(t) + f(t - h)) / (h * h);
}

int hat_of(const Chain& c) {
  int h = 0;
  while (c.links[h].segment != kTrunk) ++h;
  return h;
}

TEST(SegmentStretch, PinnedChainAccelerationsAreThoseOfTheStretchedPositions) {
  const GaitKinematics kin(synthetic(false), kEvents, 6.0);
  const Model model = make_model(scale_body(1.7, 70), Preset::kFoot7);
  const Model paper6 = make_model(scale_body(1.7, 70), Preset::kPaper6);
  for (const auto& k : kConfigs) {
    const Chain& c = (k.preset == Preset::kFoot7 ? model : paper6).chain(k.root, k.pivot);
    for (double t : {0.13, 0.47, 0.81}) {
      ChainEvaluation e;
      evaluate_chain(c, kin.at(t), e);
      EXPECT_LT(e.root_acc.norm(), 1e-12);  // no hip path: the root is pinned
      for (int i = 0; i < c.size(); ++i) {
        const Vec2 fd = d2([&](double s) { return stretched(c, kin.at(s), 0, i); }, t);
        EXPECT_LT((e.acc[i] - fd).norm(), 2e-4 * std::max(1.0, fd.norm())) << "link " << i;
      }
      // The frame the end link moves in, plus the rigid chain's own velocity of the end link's
      // joint, is that joint's velocity.
      ChainState s;
      Vec2 v = end_frame_velocity(c, kin.at(t), s);
      for (int p = 0; p + 1 < c.size(); ++p) v += perp(e.s.W[p]) * e.qd[p];
      const Vec2 fd =
          d1([&](double s2) { return stretched(c, kin.at(s2), 0, c.size() - 1, false); }, t);
      EXPECT_LT((v - fd).norm(), 1e-6 * std::max(1.0, fd.norm()));
    }
  }
}

TEST(SegmentStretch, WithHipPathsEachPartFollowsItsOwnHip) {
  const GaitKinematics kin(synthetic(true), kEvents, 6.0);
  const Model foot7 = make_model(scale_body(1.7, 70), Preset::kFoot7);
  const Model paper6 = make_model(scale_body(1.7, 70), Preset::kPaper6);
  for (const auto& k : kConfigs) {
    const Chain& c = (k.preset == Preset::kFoot7 ? foot7 : paper6).chain(k.root, k.pivot);
    const int h = hat_of(c), root = static_cast<int>(k.root);
    for (double t : {0.2, 0.66}) {
      const KinematicSample ks = kin.at(t);
      ChainEvaluation e;
      evaluate_chain(c, ks, e);
      for (int i = 0; i < c.size(); ++i) {
        const bool foot_on_floor = i == 0 && k.preset == Preset::kFoot7;
        // The root leg hangs below the root hip, the HAT rides on its own point (HatPath) and
        // the other leg hangs from its own hip; foot7's stance foot turns about its fixed pivot.
        const Vec2 base = i < h    ? ks.hip_acc_m_s2[root]
                          : i == h ? ks.hat_acc_m_s2
                                   : ks.hip_acc_m_s2[1 - root];
        const Vec2 fd =
            foot_on_floor
                ? d2([&](double s) { return stretched(c, kin.at(s), 0, 0); }, t)
                : Vec2(base + d2([&](double s) { return stretched(c, kin.at(s), h, i); }, t));
        EXPECT_LT((e.acc[i] - fd).norm(), 2e-4 * std::max(1.0, fd.norm())) << "link " << i;
      }
      ChainState s;
      Vec2 v = end_frame_velocity(c, ks, s);
      for (int p = 0; p + 1 < c.size(); ++p) v += perp(e.s.W[p]) * e.qd[p];
      const Vec2 fd =
          ks.hip_vel_m_s[1 - root] +
          d1([&](double s2) { return stretched(c, kin.at(s2), h, c.size() - 1, false); }, t);
      EXPECT_LT((v - fd).norm(), 1e-6 * std::max(1.0, fd.norm()));
    }
  }
}

TEST(SegmentStretch, HatRidesOnTheRightHipForeAftAndThePelvisCentreVertically) {
  const GaitKinematics centre(synthetic(true), kEvents, 6.0);
  const GaitKinematics right(synthetic(true), kEvents, 6.0, HatPath::kRightHip);
  const double t = 0.37;
  const auto& hips = centre.at(t).hip_acc_m_s2;
  EXPECT_DOUBLE_EQ(centre.at(t).hat_acc_m_s2.x(), hips[0].x());
  EXPECT_DOUBLE_EQ(centre.at(t).hat_acc_m_s2.y(), 0.5 * (hips[0].y() + hips[1].y()));
  EXPECT_GT(std::abs(hips[0].y() - hips[1].y()), 0.1);  // the two hips differ here
  EXPECT_EQ(right.at(t).hat_acc_m_s2, hips[0]);
}

TEST(SegmentStretch, StretchIsRelativeToTheMeanLength) {
  const GaitKinematics kin(synthetic(false), kEvents, 6.0);
  double mean = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) mean += kin.at(kStride * i / n).stretch[kShankR] / n;
  EXPECT_NEAR(mean, 0.0, 1e-9);
  EXPECT_EQ(kin.at(0.3).stretch[kFootR], 0.0);  // segments without marker lengths stay rigid
}

TEST(SegmentStretch, OnlyThighsAndShanksWithPositiveLengths) {
  SegmentAngles a = synthetic(false);
  a.marker_length_m[kFootL] = a.marker_length_m[kShankL];
  EXPECT_THROW(GaitKinematics(a, kEvents, 6.0), std::invalid_argument);
  a = synthetic(false);
  a.marker_length_m[kThighR][5] = 0;
  EXPECT_THROW(GaitKinematics(a, kEvents, 6.0), std::invalid_argument);
}

}  // namespace
}  // namespace og
