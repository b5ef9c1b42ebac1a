#include "marker_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "marker_set.hpp"

namespace og::api {
namespace {

constexpr double kFlatWithinM = 0.015;

// The first of the landmark's names the file has; nullptr when none.
const std::string* found_name(const MarkerTrajectories& m, Landmark l, Side side) {
  for (const auto& name : marker_names(l, side))
    if (m.xy_m.contains(name)) return &name;
  return nullptr;
}

// Its path; nullptr when none.
const std::vector<Vec2>* find(const MarkerTrajectories& m, Landmark l, Side side) {
  const std::string* name = found_name(m, l, side);
  return name ? &m.xy_m.at(*name) : nullptr;
}

// Whether the forefoot marker found is a toe marker (the foot's front end), not the 5th
// metatarsal head: only then does heel -> forefoot measure the foot.
bool forefoot_is_toe(const MarkerTrajectories& m, Side side) {
  const std::string* name = found_name(m, Landmark::kForefoot, side);
  return name && (name->find("oe") != std::string::npos || name->find("OE") != std::string::npos);
}

// One leg's landmarks as the joint centres the lengths are measured on (types.hpp).
LegCentres leg_centres(const MarkerTrajectories& m, Side side) {
  const auto path = [&](Landmark l) {
    const std::vector<Vec2>* p = find(m, l, side);
    return p ? *p : std::vector<Vec2>{};
  };
  LegCentres leg;
  leg.hip = path(Landmark::kHip), leg.knee = path(Landmark::kKnee);
  leg.ankle = path(Landmark::kAnkle), leg.heel = path(Landmark::kHeel);
  if (forefoot_is_toe(m, side)) leg.toe = path(Landmark::kForefoot);
  return leg;
}

constexpr const char* kLandmarkCentres =
    "landmark markers (greater trochanter, lateral femoral epicondyle, lateral malleolus, heel, "
    "toe)";

std::string accepted(Landmark l, Side side) {
  std::string out;
  for (const auto& n : marker_names(l, side)) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// A segment line's angle from the vertical, CCW +: positive when its upper (proximal) end lies
// behind its lower one.
double line_angle_deg(const Vec2& distal, const Vec2& proximal) {
  const Vec2 v = proximal - distal;
  return deg(std::atan2(-v.x(), v.y()));
}

// The foot line's angle from the horizontal (toes up +) and its flat-sole zero.
std::vector<double> foot_line_deg(const std::vector<Vec2>& heel, const std::vector<Vec2>& fore) {
  std::vector<double> out;
  for (std::size_t i = 0; i < heel.size(); ++i) {
    const Vec2 v = fore[i] - heel[i];
    out.push_back(deg(std::atan2(v.y(), v.x())));
  }
  return out;
}

double flat_angle_deg(const std::vector<Vec2>& heel, const std::vector<Vec2>& fore,
                      const std::vector<double>& line_deg) {
  double heel_low = 1e9, fore_low = 1e9;
  for (std::size_t i = 0; i < heel.size(); ++i)
    heel_low = std::min(heel_low, heel[i].y()), fore_low = std::min(fore_low, fore[i].y());
  std::vector<double> flat;
  for (std::size_t i = 0; i < heel.size(); ++i)
    if (heel[i].y() < heel_low + kFlatWithinM && fore[i].y() < fore_low + kFlatWithinM)
      flat.push_back(line_deg[i]);
  if (flat.empty()) return 0;
  std::nth_element(flat.begin(), flat.begin() + static_cast<long>(flat.size() / 2), flat.end());
  return flat[flat.size() / 2];
}

double distance(const Vec2& a, const Vec2& b) { return (a - b).norm(); }

using Landmarks = std::array<const std::vector<Vec2>*, kLandmarkCount>;

// One side's landmark paths (null where absent), and the required ones missing, as a message
// lists them.
Landmarks side_landmarks(const MarkerTrajectories& m, Side side, std::string& missing) {
  Landmarks p{};
  for (int l = 0; l < kLandmarkCount; ++l) {
    const auto landmark = static_cast<Landmark>(l);
    p[l] = find(m, landmark, side);
    if (!p[l] && !landmark_optional(landmark, side))
      missing += std::string(missing.empty() ? "" : "; ") + landmark_name(landmark) + " (" +
                 accepted(landmark, side) + ")";
  }
  return p;
}

// One leg's segment angles, marker lengths and hip path (and, on the right, the trunk's angle).
void leg_series(const Landmarks& p, Side side, std::size_t n, MarkerKinematics& out) {
  KinematicsInput& k = out.kinematics;
  const bool right = side == Side::kRight;
  const auto& hip = *p[static_cast<int>(Landmark::kHip)];
  const auto& knee = *p[static_cast<int>(Landmark::kKnee)];
  const auto& ankle = *p[static_cast<int>(Landmark::kAnkle)];
  const auto& shank_top =
      p[static_cast<int>(Landmark::kShankTop)] ? *p[static_cast<int>(Landmark::kShankTop)] : knee;
  const auto& heel = *p[static_cast<int>(Landmark::kHeel)];
  const auto& fore = *p[static_cast<int>(Landmark::kForefoot)];
  const std::string s = right ? "_r" : "_l";
  auto& thigh = k.angles_deg["thigh" + s];
  auto& shank = k.angles_deg["shank" + s];
  auto& foot = k.angles_deg["foot" + s];
  const auto line = foot_line_deg(heel, fore);
  const double zero = flat_angle_deg(heel, fore, line);
  out.foot_zero_deg[right ? 0 : 1] = zero;
  for (std::size_t i = 0; i < n; ++i) {
    thigh.push_back(line_angle_deg(knee[i], hip[i]));
    shank.push_back(line_angle_deg(ankle[i], shank_top[i]));
    foot.push_back(line[i] - zero);
    k.marker_lengths_m["thigh" + s].push_back(distance(hip[i], knee[i]));
    k.marker_lengths_m["shank" + s].push_back(distance(knee[i], ankle[i]));
  }
  auto& hip_x = right ? k.hip_x_m : k.hip_l_x_m;
  auto& hip_y = right ? k.hip_y_m : k.hip_l_y_m;
  for (const Vec2& h : hip) hip_x.push_back(h.x()), hip_y.push_back(h.y());
  if (right) {  // the trunk line runs from the right hip, as Winter's
    const auto& top = *p[static_cast<int>(Landmark::kTrunkTop)];
    for (std::size_t i = 0; i < n; ++i)
      k.angles_deg["trunk"].push_back(line_angle_deg(hip[i], top[i]));
  }
}

}  // namespace

MarkerKinematics kinematics_from_markers(const MarkerTrajectories& m, bool both_sides,
                                         const std::string& field) {
  MarkerKinematics out;
  KinematicsInput& k = out.kinematics;
  k.format = AngleFormat::kSegmentAngles;
  k.recording = true;
  k.time_s = m.time_s;
  k.joint_centres = JointCentres{{}, kLandmarkCentres};
  for (Side side : {Side::kRight, Side::kLeft}) {
    std::string missing;
    const Landmarks p = side_landmarks(m, side, missing);
    const bool right = side == Side::kRight;
    if (!missing.empty()) {
      if (!both_sides && !right) continue;
      throw RequestError("missing_column", field,
                         std::string("the file: no ") + (right ? "right" : "left") +
                             "-side marker for " + missing +
                             "; the planar model needs both legs (README: the marker set)",
                         ErrorKind::kBadRequest);
    }
    leg_series(p, side, m.time_s.size(), out);
    for (int l = 0; l < kLandmarkCount; ++l)
      if (p[l]) k.landmark_markers.push_back(*found_name(m, static_cast<Landmark>(l), side));
    k.joint_centres->legs[right ? 0 : 1] = leg_centres(m, side);
    out.sides.push_back(right ? "right" : "left");
  }
  if (k.hip_x_m.size() > 1 && k.hip_x_m.back() < k.hip_x_m.front())
    throw RequestError("invalid_value", field,
                       "the file: the right hip moves towards -X; the model needs walking along "
                       "+X of the file's frame",
                       ErrorKind::kUnprocessable);
  return out;
}

JointCentres static_trial_centres(const MarkerTrajectories& m,
                                  const std::vector<std::string>& walking_markers,
                                  const std::string& field) {
  for (const auto& name : walking_markers)
    if (!m.xy_m.contains(name))
      throw RequestError("static_marker_mismatch", field,
                         "the static trial has no marker '" + name +
                             "', which the walking trial's landmarks use: both trials must carry "
                             "the same marker set",
                         ErrorKind::kUnprocessable);
  JointCentres c{{}, kLandmarkCentres};
  for (Side side : {Side::kRight, Side::kLeft})
    c.legs[side == Side::kRight ? 0 : 1] = leg_centres(m, side);
  return c;
}

}  // namespace og::api
