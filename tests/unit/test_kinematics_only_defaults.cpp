// Issue 30's HAT COM calibration default on the corpus (docs/subject_model.md, "The two
// kinematics-only defaults on the corpus"): turning it off is not a gain across labs, it gains on
// OpenSim's subject01 and loses on Winter's stride, so it stays on; bottom-up it moves nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "analysis/moment_uncertainty.hpp"
#include "analysis/types.hpp"
#include "validation/force_plate_sets.hpp"
#include "validation/support_validation.hpp"

namespace {

using namespace og;
using namespace og::api;

// Single-support RMS per corpus leg ("set r"/"set l"), ankle / knee / hip, N m/kg.
std::map<std::string, std::array<double, 3>> single_support(bool bottom_up, bool calibrate) {
  const AnalysisOptions d;
  SupportPolicy p = bottom_up ? SupportPolicy{d.double_support, false, true}
                              : SupportPolicy{d.double_support, d.cop_prior, false};
  p.calibrate_hat_com = calibrate;
  std::map<std::string, std::array<double, 3>> out;
  for (const LegResiduals& leg : leg_residuals(corpus_sets(), Preset::kFoot7, p)) {
    out[leg.data_set + (leg.side == Side::kRight ? " r" : " l")] =
        phase_rms_nm_per_kg(leg, LegPhase::kSingleSupport);
  }
  return out;
}

TEST(KinematicsOnlyDefaults, HatComCalibrationOffIsNotAGainAcrossLabs) {
  const auto on = single_support(false, true), off = single_support(false, false);
  // Winter's stride: 0.157 / 0.178 / 0.245 calibrated, 0.221 / 0.276 / 0.375 not.
  for (int j = 0; j < 3; ++j)
    EXPECT_GT(off.at("winter_a r")[j], on.at("winter_a r")[j] + 0.04) << j;
  // OpenSim's subject01: knee 0.284 -> 0.095, hip 0.348 -> 0.204 without it.
  EXPECT_LT(off.at("opensim_subject01_r1 r")[1], on.at("opensim_subject01_r1 r")[1] - 0.1);
  EXPECT_LT(off.at("opensim_subject01_r1 r")[2], on.at("opensim_subject01_r1 r")[2] - 0.1);
}

TEST(KinematicsOnlyDefaults, HatComCalibrationDoesNotMoveBottomUp) {
  const auto on = single_support(true, true), off = single_support(true, false);
  ASSERT_EQ(on.size(), 12u);  // the corpus legs with a CoP and the lab's reference
  for (const auto& [leg, rms] : on)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(off.at(leg)[j], rms[j], 0.002) << leg << " " << j;
}

}  // namespace
