// tools/derive_c3d_leg_flags.hpp: the corpus derivation leaves out the leg the response flags.
#include <gtest/gtest.h>

#include "tools/derive_c3d_leg_flags.hpp"

namespace og::tools {
namespace {

using api::Warning;

// As analysis/grf_plausibility and analysis/lab_reference word them on a C3D trial.
const Warning kLeftFootOffPlate{"fy_off_body_weight",
                                "plate 'plate_2' (left foot, nearest foot): the vertical force in "
                                "single support averages 0.57 body weights, where about 1 is "
                                "expected",
                                "kinematics.data_base64"};
const Warning kRoughRightHip{"lab_moment_rough",
                             "the lab's own moment swings from one frame to the next by about "
                             "hip_r 0.31 (ours - lab 0.40, 0.25 without it) N m/kg RMS over the "
                             "compared stance",
                             "reference.lab"};

TEST(DeriveC3dLegFlags, APlateThatDoesNotCarryTheFootLeavesOutThatLegOnly) {
  EXPECT_EQ(leg_left_out_for({kLeftFootOffPlate}, Side::kLeft, true), "fy_off_body_weight");
  EXPECT_EQ(leg_left_out_for({kLeftFootOffPlate}, Side::kLeft, false), "fy_off_body_weight");
  EXPECT_EQ(leg_left_out_for({kLeftFootOffPlate}, Side::kRight, true), "");
}

TEST(DeriveC3dLegFlags, ARoughLabMomentLeavesOutItsLegOnlyWhenTheLabIsTheReference) {
  EXPECT_EQ(leg_left_out_for({kRoughRightHip}, Side::kRight, true), "lab_moment_rough");
  EXPECT_EQ(leg_left_out_for({kRoughRightHip}, Side::kLeft, true), "");
  EXPECT_EQ(leg_left_out_for({kRoughRightHip}, Side::kRight, false), "");
}

TEST(DeriveC3dLegFlags, OtherWarningsKeepTheLeg) {
  const Warning other{"cop_off_foot", "plate 'plate_1' (right foot, nearest foot): ...", "x"};
  EXPECT_EQ(leg_left_out_for({other}, Side::kRight, true), "");
  EXPECT_EQ(leg_left_out_for({}, Side::kLeft, true), "");
}

}  // namespace
}  // namespace og::tools
