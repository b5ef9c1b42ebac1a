#pragma once
// Marker paths (trc_text.hpp) named by the marker set (marker_set.hpp) turned into the request's
// kinematics: planar segment angles in degrees (docs/model.md §1), the hip paths and each thigh's
// and shank's marker length. The foot's angle is its heel -> forefoot line's, zeroed where the
// sole is flattest (the median over the frames with heel and forefoot both within 1.5 cm of their
// lowest): the model's foot geometry is that of a flat sole at zero.
#include "analysis/types.hpp"
#include "marker_set.hpp"
#include "trc_text.hpp"

namespace og::api {

struct MarkerKinematics {
  KinematicsInput kinematics;
  std::array<double, 2> foot_zero_deg{};  // [right, left]: the heel -> forefoot line's flat angle
  std::vector<std::string> sides;         // the sides whose markers were found
};

// One side's landmark paths, (forward, up) in m, by Landmark; empty where the file has none.
using SideLandmarks = std::array<std::vector<Vec2>, kLandmarkCount>;

// The kinematics from landmark paths already found ([right, left]); a missing landmark that is
// not optional is a RequestError naming it and `accepted` (the names that would have stood for
// it, per side and landmark; empty: none listed).
// report: the marker set's report (C3D), whose points per landmark become landmark_markers (a
// static trial must carry them) and say whether the forefoot is a toe marker.
MarkerKinematics kinematics_from_landmarks(const std::vector<double>& time_s,
                                           const std::array<SideLandmarks, 2>& landmarks,
                                           bool both_sides, const std::string& field,
                                           const MarkerSetReport* report = nullptr);

// The trajectories in a lab frame turned 180 deg about up (X -> -X): a .trc walked towards -X
// is read so (KinematicsInput::turned_about_up), and its static trial with it.
MarkerTrajectories turned_about_up(const MarkerTrajectories& m);
// The warning that says so: the right hip travelled travel_m (> 0) towards -X.
Warning walking_towards_minus_x(double travel_m, const std::string& field);

// both_sides: a request needs both legs (a RequestError naming the missing markers otherwise);
// false reads what one side gives (e.g. Winter's right-side film). field: the request field that
// held the file (kinematics.text, or kinematics.data_base64 for a C3D trial). A walk towards -X
// is turned (turned_about_up, warning walking_towards_minus_x). Here and from landmarks, a trial
// whose right hip travels under 0.2 m is refused (not_walking), and one whose hip travels against
// the walking direction (for a C3D trial, the one the feet point) is refused (walking_backwards).
MarkerKinematics kinematics_from_markers(const MarkerTrajectories& m, bool both_sides = true,
                                         const std::string& field = "kinematics.text");

// A static trial's landmarks (OpenSim's Scale tool measures on one): every marker the walking
// trial's landmarks used (KinematicsInput::landmark_markers) must be in it, else a RequestError
// ("static_marker_mismatch") on `field` naming the first one missing.
SagittalCentres static_trial_centres(const MarkerTrajectories& m,
                                     const std::vector<std::string>& walking_markers,
                                     const std::string& field);
// The same from landmark paths already found (a C3D static trial: static_markers its point
// labels, report its marker set's).
SagittalCentres static_trial_centres(const std::vector<std::string>& static_markers,
                                     const std::array<SideLandmarks, 2>& landmarks,
                                     const MarkerSetReport* report,
                                     const std::vector<std::string>& walking_markers,
                                     const std::string& field);

}  // namespace og::api
