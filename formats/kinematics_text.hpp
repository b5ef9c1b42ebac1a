#pragma once
// Clinic kinematics files, sent as the request's "kinematics.text", read into the request's own
// kinematics series (degrees, the file's time base). Every error is a RequestError on
// "kinematics.text" whose message names the line (1-based, counting every line of the text) and,
// for a cell, the column: 400, except a well-formed file of fewer than 20 rows (422, as a file
// without a complete stride).
#include <optional>
#include <string_view>

#include "analysis/types.hpp"
#include "opensim_convention.hpp"

namespace og::api {

// CSV: one header row of names, comma separated, then one row per sample ('#' lines and blank
// lines are skipped). Columns, exactly one of each, no others:
//   time_s (a recording of any number of strides) or percent_gait_cycle (one stride, 0 to 100,
//   with stride_time_s from the request);
//   the segment angles trunk, thigh_r, shank_r, foot_r, thigh_l, shank_l, foot_l, or the joint
//   angles trunk, hip_r, knee_r, ankle_r, hip_l, knee_l, ankle_l (docs/model.md §1 signs), in
//   degrees, each optionally with a "_deg" suffix; optionally hip_x_m and hip_y_m, the right hip
//   path, and hip_l_x_m and hip_l_y_m, the left; optionally thigh_r_marker_length_m,
//   shank_r_marker_length_m, thigh_l_marker_length_m and shank_l_marker_length_m, the distance
//   between each of those segments' markers.
KinematicsInput parse_kinematics_csv(std::string_view text, std::optional<double> stride_time_s);

// OpenSim inverse-kinematics .mot/.sto: header lines up to "endheader" (one of them
// "inDegrees=yes" or "inDegrees=no"), a row of labels separated by tabs or spaces, then one row per
// sample. Needs time, pelvis_tilt, hip_flexion_r/l, knee_angle_r/l and ankle_angle_r/l; uses
// lumbar_extension, pelvis_tx and pelvis_ty when present; other coordinates (out of the sagittal
// plane, or not in the model) are ignored and listed in ignored_columns. Gives segment angles.
// The knee's sign follows the model family (opensim_convention.hpp): `convention` when given,
// else what the file says; the choice and its reason are in convention_used/_decided_by.
KinematicsInput parse_kinematics_mot(std::string_view text,
                                     std::optional<OpenSimConvention> convention = std::nullopt);

}  // namespace og::api
