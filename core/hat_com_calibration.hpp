#pragma once
// The HAT's fore-aft centre of mass from kinematics alone. Winter's table and two skin markers
// place it only roughly, and top-down stance moments are most sensitive to it (docs/model.md §4,
// HAT COM calibration, says how much). The calibrated value is the fore-aft offset in the HAT frame
// that keeps the predicted centre of pressure of each stance foot between its heel and toe over
// single support (least squares of the excursion beyond them), nearest the table's value when
// several do.
#include <vector>

#include "anthropometry.hpp"
#include "chain.hpp"
#include "gait_kinematics.hpp"

namespace og {

struct HatComCalibration {
  double offset_x_m = 0;  // added to the HAT's COM x (forward when upright), HAT frame
  double excursion_rms_before_m = 0, excursion_rms_after_m = 0;  // CoP beyond heel/toe, RMS
};

// Searched over +-6 % of height (about +-0.1 m) by golden section (the excursion is convex in
// the offset where the CoP is close to affine in it).
HatComCalibration calibrate_hat_com(const Body& body, Preset preset, const GaitKinematics& kin,
                                    const std::vector<double>& times_s);

// The body with the calibration applied.
Body with_hat_com_offset(Body body, double offset_x_m);

}  // namespace og
