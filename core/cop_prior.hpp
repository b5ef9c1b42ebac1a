#pragma once
// Residual reduction without force plates (docs/model.md §4). In single support the stance foot's
// centre of pressure (CoP) follows from the whole body's angular balance, and a fore-aft error of
// about 1 m/s^2 in the HAT's acceleration (2 mm of marker motion at 4 Hz) moves it by about 7 cm.
// The foot's own geometry says where a CoP can be: under the heel while the foot rolls on it,
// under the toe once the heel is off, progressing between them while the foot is flat. The
// estimate combines the two: the HAT's fore-aft acceleration gets the correction that best
// reconciles the kinematic CoP with that prior, each weighted by its uncertainty, in single
// support; across double support the correction is interpolated. The correction is kinematic
// (the HAT's acceleration, nothing else), so every joint moment and the GRF stay consistent.
#include <vector>

#include "gait_kinematics.hpp"
#include "model.hpp"

namespace og {

struct CopPriorOptions {
  double cop_sd_m = 0.03;        // the prior CoP's uncertainty
  double hat_acc_sd_m_s2 = 1.0;  // the HAT's fore-aft acceleration uncertainty from markers
};

// The prior CoP of a stance foot relative to its ankle (world x, m): heel point rolling on the
// heel, toe point rolling on the toe, heel to toe linearly over the flat part (flat_fraction 0..1).
double cop_prior_rel_ankle_m(const Foot& foot, double foot_angle_rad, double flat_fraction);

struct HatCorrection {
  std::vector<double> time_s, ax_m_s2;  // at the single-support samples used
  double rms_m_s2 = 0;
  double cop_shift_rms_m = 0;  // how far it moved the single-support CoP
};

// times_s: the analysis's samples over one stride; only its single-support samples are used.
HatCorrection estimate_hat_correction(const Model& model, const GaitKinematics& kin,
                                      const std::vector<double>& times_s,
                                      const CopPriorOptions& options = {});

}  // namespace og
