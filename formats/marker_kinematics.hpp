#pragma once
// Marker paths (trc_text.hpp) named by the marker set (marker_set.hpp) turned into the request's
// kinematics: planar segment angles in degrees (docs/model.md §1), the hip paths and each thigh's
// and shank's marker length. The foot's angle is its heel -> forefoot line's, zeroed where the
// sole is flattest (the median over the frames with heel and forefoot both within 1.5 cm of their
// lowest): the model's foot geometry is that of a flat sole at zero.
#include "analysis/types.hpp"
#include "trc_text.hpp"

namespace og::api {

struct MarkerKinematics {
  KinematicsInput kinematics;
  std::array<double, 2> foot_zero_deg{};  // [right, left]: the heel -> forefoot line's flat angle
  std::vector<std::string> sides;         // the sides whose markers were found
};

// both_sides: a request needs both legs (a RequestError naming the missing markers otherwise);
// false reads what one side gives (e.g. Winter's right-side film). field: the request field that
// held the file (kinematics.text, or kinematics.data_base64 for a C3D trial).
MarkerKinematics kinematics_from_markers(const MarkerTrajectories& m, bool both_sides = true,
                                         const std::string& field = "kinematics.text");

// A static trial's landmarks (OpenSim's Scale tool measures on one): every marker the walking
// trial's landmarks used (KinematicsInput::landmark_markers) must be in it, else a RequestError
// ("static_marker_mismatch") on `field` naming the first one missing.
JointCentres static_trial_centres(const MarkerTrajectories& m,
                                  const std::vector<std::string>& walking_markers,
                                  const std::string& field);

}  // namespace og::api
