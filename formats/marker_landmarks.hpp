#pragma once
// A marker trial's landmarks in 3-D on its lab frame, whatever file it came in (a C3D's points,
// a .trc's markers): a clinical marker set's joint centres (clinical_landmarks.hpp) where the
// names are one, else the markers the landmark table names (marker_set.hpp); the lab's up and
// forward axes found from them; and their sagittal paths on those axes. The C3D and the .trc
// readers both go through it (c3d_landmarks.cpp, trc_landmarks.cpp).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "analysis/types.hpp"
#include "clinical_landmarks.hpp"
#include "marker_kinematics.hpp"

namespace og::api {

struct LabAxes {
  int forward = 0, up = 2;  // lab axis index: 0 X, 1 Y, 2 Z
  double forward_sign = 1, up_sign = 1;
  std::string text() const;  // "forward +X, up +Z"
};

using Landmarks3 = std::array<std::array<Path3, kLandmarkCount>, 2>;  // [right, left][landmark]

struct TrialLandmarks3 {
  Landmarks3 paths;
  MarkerSetReport report;
  std::optional<ClinicalLandmarks> clinical;  // where the names are a clinical set
};

// The landmarks of `frames` frames and how each was obtained: a clinical set's (is_clinical_set)
// with the subject's measurements `m`, else the first of each landmark's table names `points`
// answers to, each said to stand for its landmark.
TrialLandmarks3 landmarks_3d(const PointLookup& points, const SubjectMeasurements& m,
                             std::size_t frames);

// Whether every landmark a leg needs (landmark_optional aside) is known at frame i, and the
// longest run [a, b) of consecutive frames at which that holds: a long gap on a landmark outside
// that run costs the frames on its far side, not the whole trial.
bool frame_complete(const Landmarks3& p, std::size_t i);
std::pair<std::size_t, std::size_t> kept_span(const Landmarks3& p, std::size_t frames);

// Up: the lab axis along which the hip lies above the heel (or ankle); forward: the other along
// which the forefoot lies ahead of it, averaged over frames [a, b). A missing hip, heel or
// forefoot, or axes that cannot be told, is a RequestError on `field`, its message starting with
// `file` ("C3D file", "the .trc file").
LabAxes find_axes(const Landmarks3& p, std::size_t a, std::size_t b, const std::string& field,
                  const std::string& file);

// The sagittal landmarks of a trial, on its lab axes.
struct SagittalLandmarks {
  std::vector<double> time_s;
  std::array<SideLandmarks, 2> landmarks;  // [right, left], (forward, up) in m
  LabAxes axes;
  MarkerSetReport marker_set;
  JointCentreTracks joint_centres;
  std::vector<Warning> warnings;
};

// Frames [a, b) of the landmarks (time_s: every frame's time) projected onto `out.axes` into
// `out`: the trunk made from the pelvis where the clinical set has no trunk marker, and the joint
// centres and foot points recorded in 3-D on those axes.
void project_landmarks(TrialLandmarks3& p, const std::vector<double>& time_s, std::size_t a,
                       std::size_t b, SagittalLandmarks& out);

// The kinematics of sagittal landmarks (kinematics_from_landmarks, both legs), with the marker
// set, the joint centres, the lab axes and the landmarks' warnings.
KinematicsInput kinematics_of(SagittalLandmarks&& s, const std::string& field);

}  // namespace og::api
