// Winter regression: the model against Winter's published moments and force plate (Appendix A).
// Thresholds marked "issue" are the acceptance figures of the core issue; those marked "guard"
// hold today's measured value (docs/validation.md's validation table) where the goal is not
// reached yet, so that a regression shows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/moment_uncertainty.hpp"
#include "analysis/validated_tables.hpp"
#include "validation/recordings.hpp"
#include "validation/support_validation.hpp"

namespace {

using og::api::ValidationFigure;

const std::vector<ValidationFigure>& figures() {
  static const auto f = og::api::validate();
  return f;
}

double rms(const std::string& model, const std::string& method, const std::string& interval,
           const std::string& quantity) {
  for (const auto& f : figures())
    if (f.model == model && f.method == method && f.interval == interval &&
        f.quantity == quantity) {
      EXPECT_GT(f.samples, 10) << quantity;
      return f.rms;
    }
  ADD_FAILURE() << "no figure " << model << " " << method << " " << interval << " " << quantity;
  return 1e9;
}

class BothPresets : public ::testing::TestWithParam<std::string> {};

TEST_P(BothPresets, MeasuredGrfReproducesWinterStanceMoments) {  // issue: 0.03 / 0.06 / 0.06
  const auto m = GetParam();
  EXPECT_LE(rms(m, "bottom_up_measured_grf", "right_stance", "ankle_r"), 0.03);
  EXPECT_LE(rms(m, "bottom_up_measured_grf", "right_stance", "knee_r"), 0.06);
  EXPECT_LE(rms(m, "bottom_up_measured_grf", "right_stance", "hip_r"), 0.06);
}

TEST_P(BothPresets, SwingMomentsFollowFromTheLegsOwnMotion) {
  const auto m = GetParam();
  EXPECT_LE(rms(m, "kinematics_only_min_effort", "right_swing", "ankle_r"), 0.05);  // issue
  EXPECT_LE(rms(m, "kinematics_only_min_effort", "right_swing", "knee_r"), 0.05);   // issue
  EXPECT_LE(rms(m, "kinematics_only_min_effort", "right_swing", "hip_r"), 0.05);    // issue
}

TEST_P(BothPresets, KinematicsOnlySingleSupportAgainstDataBaseline) {
  const auto m = GetParam();
  const std::string k = "kinematics_only_min_effort", ss = "right_single_support";
  const auto base = [&](const char* q) { return rms("winter_a3_data", "top_down_a3", ss, q); };
  // Issue floor: no joint worse than Winter's own data (0.59 / 0.40 / 0.33 against 0.75 / 0.58 /
  // 0.47).
  for (const char* joint : {"ankle_r", "knee_r", "hip_r"})
    EXPECT_LE(rms(m, k, ss, joint), base(joint)) << joint;
  // Issue floor for the vertical force (paper6 0.070, foot7 0.080 BW; Winter's own data 0.102).
  EXPECT_LE(rms(m, k, ss, "grf_r_fy"), 0.10);
}

TEST_P(BothPresets, EachStanceIdeaBuysWhatReadmeSays) {
  // Both hips (each leg on its own hip, the HAT on the right one) over one hip path for
  // everything, the HAT vertically on the pelvis centre over the right hip, the CoP-on-foot HAT
  // calibration over none: single-support hip moment and vertical force; segments stretching with
  // their markers over rigid ones: the swing hip (docs/validation.md).
  const auto m = GetParam();
  const std::string ss = "right_single_support";
  const double one = rms(m, "kinematics_only_one_hip_path", ss, "hip_r");
  const double both = rms(m, "kinematics_only_hat_on_right_hip", ss, "hip_r");
  const double calibrated = rms(m, "kinematics_only_rigid_segments", ss, "hip_r");
  EXPECT_LT(both, one - 0.08);  // 0.59 -> 0.48
  EXPECT_LT(rms(m, "kinematics_only_uncalibrated_hat", ss, "grf_r_fy"),
            rms(m, "kinematics_only_hat_on_right_hip", ss, "grf_r_fy") - 0.005);  // 0.102 -> 0.092
  EXPECT_LT(calibrated,
            rms(m, "kinematics_only_uncalibrated_hat", ss, "hip_r") - 0.1);  // 0.49 -> 0.34
  EXPECT_LT(
      rms(m, "kinematics_only_min_effort", "right_swing", "hip_r"),
      rms(m, "kinematics_only_rigid_segments", "right_swing", "hip_r") - 0.01);  // 0.056 -> 0.041
  EXPECT_LT(rms(m, "kinematics_only_hat_on_right_hip", ss, "grf_r_fy"),
            rms(m, "kinematics_only_one_hip_path", ss, "grf_r_fy") - 0.04);  // 0.154 -> 0.10
}

INSTANTIATE_TEST_SUITE_P(Presets, BothPresets, ::testing::Values("paper6", "foot7"));

TEST(DataBaseline, ReproducesTheDesignNotesFigures) {
  // An earlier estimate was 0.80 / 0.61 / 0.51 N m/kg and 0.078 BW with Winter's A.3 data; our
  // re-computation of the same balance must land near those (same data, independent code).
  const std::string ss = "right_single_support";
  EXPECT_NEAR(rms("winter_a3_data", "top_down_a3", ss, "ankle_r"), 0.80, 0.08);
  EXPECT_NEAR(rms("winter_a3_data", "top_down_a3", ss, "knee_r"), 0.61, 0.06);
  EXPECT_NEAR(rms("winter_a3_data", "top_down_a3", ss, "hip_r"), 0.51, 0.06);
  EXPECT_NEAR(rms("winter_a3_data", "top_down_a3", ss, "grf_r_fy"), 0.078, 0.03);
}

TEST(DoubleSupport, SmoothTransitionMatchesWinterBetterThanMinEffort) {
  // The finding in docs/validation.md: Ren-style smooth transition tracks Winter's right-foot
  // vertical GRF in double support better than least effort (0.14 against 0.28 BW), and least
  // effort with the unloaded foot carrying nothing is within 0.3 BW (0.40 when it could pull).
  for (const char* m : {"paper6", "foot7"}) {
    EXPECT_LT(rms(m, "kinematics_only_smooth_transition", "double_support", "grf_r_fy"),
              0.6 * rms(m, "kinematics_only_min_effort", "double_support", "grf_r_fy"));
    EXPECT_LE(rms(m, "kinematics_only_min_effort", "double_support", "grf_r_fy"), 0.3);
  }
}

}  // namespace

// The per-phase worst-leg table of the force-plate recordings is the validation's own figures: per
// cell the worst leg of any recording with the lab's moments (`orthogait validate`, "support";
// derived there by another path: the phases from the policy's phases, not leg_phase). Winter's
// figures in it are the ones his own validation gives. What the analysis states is calibrated on
// the whole corpus (test_corpus.cpp) and is never below it.
TEST_P(BothPresets, UncertaintyTableMatchesTheValidation) {
  const auto m = GetParam();
  const auto preset = m == "paper6" ? og::Preset::kPaper6 : og::Preset::kFoot7;
  const auto& w = og::api::validated_tables().patterns[static_cast<int>(preset)];
  const auto& table = w.lab_worst_leg;
  for (int source = 0; source < 2; ++source)
    for (int phase = 0; phase < 3; ++phase)
      for (int j = 0; j < 3; ++j)
        EXPECT_GE(w.table[source][phase][j], table[source][phase][j]) << source << phase << j;
  static const auto support = og::api::support_validation();
  const auto worst = [&](const std::string& split, const std::string& reduction,
                         const std::string& interval, const std::string& joint) {
    double w = 0;
    int legs = 0;
    for (const auto& f : support)
      if (f.model == m && f.split == split && f.residual_reduction == reduction &&
          f.interval == interval && (f.quantity == joint + "_r" || f.quantity == joint + "_l")) {
        w = std::max(w, f.value);
        ++legs;
      }
    EXPECT_EQ(legs, 3) << split << " " << interval << " "
                       << joint;  // Winter's right, the child's two
    return w;
  };
  const auto kin = static_cast<int>(og::api::MomentSource::kKinematicsOnly);
  const auto bu = static_cast<int>(og::api::MomentSource::kBottomUp);
  const auto ss = static_cast<int>(og::api::LegPhase::kSingleSupport);
  const auto ds = static_cast<int>(og::api::LegPhase::kDoubleSupport);
  const auto sw = static_cast<int>(og::api::LegPhase::kSwing);
  const char* joints[3] = {"ankle", "knee", "hip"};
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(table[kin][ss][j], worst("foot_contact", "cop_prior", "single_support", joints[j]),
                1e-9);
    EXPECT_NEAR(table[kin][ds][j], worst("foot_contact", "cop_prior", "double_support", joints[j]),
                1e-9);
    EXPECT_NEAR(table[kin][sw][j], worst("foot_contact", "cop_prior", "swing", joints[j]), 1e-9);
    EXPECT_NEAR(table[bu][ss][j], worst("measured_grf", "none", "single_support", joints[j]), 1e-9);
    EXPECT_NEAR(table[bu][ds][j], worst("measured_grf", "none", "double_support", joints[j]), 1e-9);
    EXPECT_DOUBLE_EQ(table[bu][sw][j], table[kin][sw][j]);  // off the plate: kinematics only
  }
  // Winter's rows are his validation's figures (the HAT calibrated over his samples without the
  // one closing the cycle there: a few 1e-6 N m/kg apart).
  for (const char* interval : {"single_support", "double_support"})
    for (const char* joint : {"ankle_r", "knee_r", "hip_r"})
      for (const auto& f : support) {
        if (f.data_set != "winter_a" || f.model != m || f.split != "foot_contact" ||
            f.residual_reduction != "cop_prior" || f.interval != interval || f.quantity != joint)
          continue;
        const bool single = std::string(interval) == "single_support";
        EXPECT_NEAR(f.value,
                    rms(m, "kinematics_only_default",
                        single ? "right_single_support" : "double_support", joint),
                    1e-4)
            << interval << " " << joint;
      }
}
