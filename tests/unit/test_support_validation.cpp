// The support policy against every recording with force plates (validation/support_validation): the
// default (foot contact on the CoP-prior kinematics) against least effort on the kinematics as
// measured. Thresholds marked "issue" are the acceptance figures; "guard" holds today's measured
// value (docs/validation.md, support table) where the goal is not reached, so a regression shows.
#include <gtest/gtest.h>

#include <string>

#include "validation/support_validation.hpp"

namespace {

using og::api::SupportFigure;

const std::vector<SupportFigure>& figures() {
  static const auto f = og::api::support_validation();
  return f;
}

double value(const std::string& set, const std::string& model, const std::string& split,
             const std::string& reduction, const std::string& interval,
             const std::string& quantity) {
  for (const auto& f : figures())
    if (f.data_set == set && f.model == model && f.split == split &&
        f.residual_reduction == reduction && f.interval == interval && f.quantity == quantity)
      return f.value;
  ADD_FAILURE() << "no figure " << set << " " << model << " " << split << " " << reduction << " "
                << interval << " " << quantity;
  return 1e9;
}

double by_default(const std::string& set, const std::string& model, const std::string& interval,
                  const std::string& q) {
  return value(set, model, "foot_contact", "cop_prior", interval, q);
}
double least_effort(const std::string& set, const std::string& model, const std::string& interval,
                    const std::string& q) {
  return value(set, model, "min_effort", "none", interval, q);
}

class BothModels : public ::testing::TestWithParam<std::string> {};

TEST_P(BothModels, EachFootsCopStaysOnItsFoot) {  // issue: wherever it carries > 5 % BW
  for (const char* set : {"winter_a", "td_child"})
    for (const char* foot : {"cop_r_off_foot_max", "cop_l_off_foot_max"})
      EXPECT_LE(by_default(set, GetParam(), "cycle", foot), 0.02) << set << " " << foot;
}

TEST_P(BothModels, SingleSupportMomentsComeNearerThePlate) {
  // Winter A: 0.59 / 0.41 / 0.33 N m/kg -> 0.16 / 0.18 / 0.25 (foot7); the child: 1.81 / 1.28 /
  // 0.81 -> 0.32 / 0.41 / 0.55 (right). Issue goal 0.25 at every joint: reached on Winter's.
  const auto& m = GetParam();
  for (const char* set : {"winter_a", "td_child"})
    for (const char* j : {"ankle_r", "knee_r", "hip_r"})
      EXPECT_LT(by_default(set, m, "single_support", j),
                0.85 * least_effort(set, m, "single_support", j))
          << set << " " << j;
  for (const char* j : {"ankle_l", "knee_l", "hip_l"})
    EXPECT_LT(by_default("td_child", m, "single_support", j),
              0.85 * least_effort("td_child", m, "single_support", j))
        << j;
  for (const char* j : {"ankle_r", "knee_r", "hip_r"})
    EXPECT_LE(by_default("winter_a", m, "single_support", j), 0.25) << j;  // issue
}

TEST_P(BothModels, TheCorrectionAlsoMendsTheHorizontalForce) {
  // The correction is fitted to the centre of pressure only; the fore-aft GRF it changes is an
  // independent check of it (Winter 0.056 -> 0.043 BW, the child 0.161 -> 0.043).
  const auto& m = GetParam();
  for (const char* set : {"winter_a", "td_child", "winter1991"})
    EXPECT_LT(by_default(set, m, "single_support", "grf_r_fx"),
              least_effort(set, m, "single_support", "grf_r_fx"))
        << set;
}

TEST_P(BothModels, DoubleSupportPerFootAgainstLeastEffort) {
  const auto& m = GetParam();
  // Issue: better than least effort on every foot of every two-plate recording, vertically and
  // horizontally. Met but for Winter 1991's vertical force on foot7 and the child's left foot
  // (guards below).
  EXPECT_LT(by_default("winter_a", m, "double_support", "grf_r_fy"),
            0.75 * least_effort("winter_a", m, "double_support", "grf_r_fy"));
  EXPECT_LE(by_default("winter_a", m, "double_support", "grf_r_fx"),
            least_effort("winter_a", m, "double_support", "grf_r_fx") + 0.005);  // 0.07 both
  for (const char* q : {"grf_r_fy", "grf_r_fx"})
    EXPECT_LT(by_default("td_child", m, "double_support", q),
              least_effort("td_child", m, "double_support", q))
        << q;
  // Guard: the child's left foot, with its trunk turning with the pelvis as its source model
  // had it: 0.20 / 0.13 BW against least effort's 0.08 / 0.12 (the default's were 0.23 / 0.13
  // with the trunk taken upright, least effort's 0.26 / 0.15). The kinematics' total vertical
  // force is 0.17-0.2 BW above the plates' there; the default puts it on the trailing left foot,
  // whose CoP it holds at the toe; least effort spreads it onto the right with that foot's CoP
  // up to 9 cm behind its heel.
  EXPECT_LE(by_default("td_child", m, "double_support", "grf_l_fy"), 0.21);
  EXPECT_LE(by_default("td_child", m, "double_support", "grf_l_fx"), 0.14);
  EXPECT_LT(by_default("winter1991", m, "double_support", "grf_l_fx"),
            least_effort("winter1991", m, "double_support", "grf_l_fx"));
  // Guard: Winter's 1991 mean without a hip path, vertical, foot7: 0.556 against 0.540 BW. Its
  // single-support corrections reach their limit, so the handover prior does not act there.
  EXPECT_LE(by_default("winter1991", m, "double_support", "grf_r_fy"), 0.57);
}

TEST_P(BothModels, PlantarflexorPeak) {
  // Issue: within 15 % of the plate's. Reached on the child's right side (1.04); Winter 1.26
  // (from 1.65), the child's left 1.55 (guards; 1.36 with the child's trunk taken upright:
  // turning with the pelvis it moves the late-stance CoP 4 cm forward, onto the toe point, 2 cm
  // ahead of the plate's, under a vertical force 0.2 BW above it). Winter 1991 has no moments.
  const auto& m = GetParam();
  EXPECT_NEAR(by_default("td_child", m, "stance", "ankle_r_peak_ratio"), 1.0, 0.15);
  EXPECT_LE(by_default("winter_a", m, "stance", "ankle_r_peak_ratio"), 1.30);
  EXPECT_LE(by_default("td_child", m, "stance", "ankle_l_peak_ratio"), 1.56);
}

TEST_P(BothModels, MomentRatesAgainstTheForcePlates) {
  // The physiological rate is the fastest change the labs' own moments show between neighbouring
  // samples (Winter A and the child: ankle 40, knee 17, hip 40 N m/kg/s). The ankle stays within
  // it on both (34, 34 on foot7); the knee's and hip's fastest changes are 1.2-2.8 times it
  // (guards, the limit not reached; docs/validation.md).
  const auto& m = GetParam();
  const auto measured = [&](const char* j) {
    return std::max(by_default("winter_a", m, "cycle", std::string("measured_max_rate_") + j),
                    by_default("td_child", m, "cycle", std::string("measured_max_rate_") + j));
  };
  EXPECT_NEAR(measured("ankle"), 40.0, 1.0);
  EXPECT_NEAR(measured("knee"), 17.1, 1.0);
  for (const char* set : {"winter_a", "td_child"}) {
    EXPECT_LE(by_default(set, m, "cycle", "max_rate_ankle"), measured("ankle")) << set;  // issue
    EXPECT_LE(by_default(set, m, "cycle", "max_rate_knee"), 3.0 * measured("knee")) << set;
    EXPECT_LE(by_default(set, m, "cycle", "max_rate_hip"), 2.2 * measured("hip")) << set;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, BothModels, ::testing::Values("paper6", "foot7"));

}  // namespace
