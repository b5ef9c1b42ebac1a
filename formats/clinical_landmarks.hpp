#pragma once
// The planar model's landmarks (marker_set.hpp) of a clinical marker set, in 3-D on the lab's
// frame, frame by frame: the joint centres the lab's software wrote into the file where it did,
// else computed as the clinical models compute them (joint_centres.hpp), else the lateral marker
// the landmark table names. The sets read (their right-side names; left: L for R):
//  - Plug-in Gait / Helen Hayes / CGM1–2 (Vicon Nexus, pyCGM2, Motion Analysis): RASI, RPSI or
//    SACR/VSAC, RTHI, RKNE, RTIB/RSHA, RANK, RHEE, RTOE; the centres Nexus' Plug-in Gait writes
//    (RFEP hip, RFEO knee, RTIO ankle) or pyCGM2's (RHJC, RKJC, RAJC);
//  - Codamotion gait wands (R.ASIS, R.PSIS, R.Knee, R.Ankle, R.Heel, R.Toe);
//  - BTS' Davis protocol (SMART: r asis, sacrum, r bar 1 / r bar 2 wands, r knee 1, r mall,
//    r heel, r met);
//  - Qualisys / CAST (R_IAS, R_IPS, R_FTC, R_FLE, R_FAL, R_FCC, R_FM5) and C-Motion's names
//    (RGRT, RLFC, RLMA, RCAL).
// The trunk: a shoulder or C7 marker where the file has one; without, upright on average and
// turning with the pelvis (its sagittal tilt about the trial's mean), said in the origins.
#include <Eigen/Dense>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/types.hpp"
#include "marker_set.hpp"

namespace og::api {

using Path3 = std::vector<Eigen::Vector3d>;  // one position per frame, m; NaN where unknown

// A marker's path by its bare name (gaps already filled), nullptr where the file has none.
using PointLookup = std::function<const Path3*(const std::string& name)>;

// The subject's measurements the lab entered (C3D PROCESSING, or the request's
// subject.measurements_m), m; nullopt where not given. [right, left].
struct SubjectMeasurements {
  std::array<std::optional<double>, 2> leg_length, knee_width, ankle_width, asis_trochanter;
  std::optional<double> inter_asis, marker_diameter;
};

// Each of `given`'s measurements where it has one, else `file`'s.
SubjectMeasurements given_or(const SubjectMeasurements& given, const SubjectMeasurements& file);

struct ClinicalLandmarks {
  std::string recognised;                                 // the set the names belong to, in words
  std::array<std::array<Path3, kLandmarkCount>, 2> path;  // [right, left][landmark]; empty: none
  std::vector<LandmarkSource> origins;                    // analysis/types.hpp
  std::vector<std::string> notes;  // assumptions made (a default marker diameter, ...)
  bool trunk_from_pelvis = false;  // the trunk's path is to be made once the lab's up is known
  Path3 pelvis_up;                 // then: the pelvis' up axis per frame (unit vectors)
};

// Whether the names look like one of the clinical sets above (its pelvis markers or centres).
bool is_clinical_set(const PointLookup& points);

ClinicalLandmarks clinical_landmarks(const PointLookup& points, const SubjectMeasurements& m,
                                     std::size_t frames);

}  // namespace og::api
