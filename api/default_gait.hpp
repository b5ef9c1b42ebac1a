#pragma once
// The shipped default gait (data/winter_default_gait.csv: Winter's Appendix A, one stride, left
// side = right shifted half a stride) and Winter's measured values on it.
#include <array>
#include <vector>

#include "core/anthropometry.hpp"
#include "core/gait_kinematics.hpp"

namespace og::api {

struct DefaultGait {
  SegmentAngles angles;
  GaitEvents events;
  double height_m = 0, mass_kg = 0;  // Winter's subject
  SegmentLengthOverrides lengths;    // his shank and thigh, measured from his markers
  MeasuredGeometry geometry;         // his HAT and foot geometry
  // Winter's published ankle angle (A.4) minus the model's foot - shank, mean over the stride:
  // the clinical zero the stiffness study's rest angle is given in.
  double published_ankle_offset_rad = 0;
  std::array<std::vector<double>, 2> published_ankle_rad;  // [right, left] at angles.time_s
  // Winter's measured values at the frame times angles.time_s (NaN where the right foot is off
  // the ground): moments N m (ankle_r, knee_r, hip_r), right-foot GRF N, CoP rel. ankle m.
  std::array<std::vector<double>, 3> ref_moment_nm;
  std::vector<double> ref_fx_n, ref_fy_n, ref_cop_x_m, ref_cop_y_m;
};

const DefaultGait& default_gait();

// The default gait's angles with Winter's hip paths scaled to a subject's height (same stride
// time: accelerations scale with length too).
SegmentAngles default_angles_for(double height_m);

}  // namespace og::api
