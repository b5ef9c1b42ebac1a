#include "marker_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "marker_set.hpp"

namespace og::api {
namespace {

constexpr double kFlatWithinM = 0.015;

// The path of the first of the landmark's names the file has; nullptr when none.
const std::vector<Vec2>* find(const MarkerTrajectories& m, Landmark l, Side side) {
  for (const auto& name : marker_names(l, side))
    if (const auto it = m.xy_m.find(name); it != m.xy_m.end()) return &it->second;
  return nullptr;
}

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

// The required landmarks missing from one side's paths (null where absent), as a message lists
// them.
std::string missing_landmarks(const Landmarks& p, Side side) {
  std::string missing;
  for (int l = 0; l < kLandmarkCount; ++l) {
    const auto landmark = static_cast<Landmark>(l);
    if (!p[l] && !landmark_optional(landmark, side))
      missing += std::string(missing.empty() ? "" : "; ") + landmark_name(landmark) + " (" +
                 accepted(landmark, side) + ")";
  }
  return missing;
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

// Both sides' landmark paths (null where absent) into the kinematics.
MarkerKinematics from_landmarks(const std::vector<double>& time_s,
                                const std::array<Landmarks, 2>& sides, bool both_sides,
                                const std::string& field) {
  MarkerKinematics out;
  KinematicsInput& k = out.kinematics;
  k.format = AngleFormat::kSegmentAngles;
  k.recording = true;
  k.time_s = time_s;
  for (Side side : {Side::kRight, Side::kLeft}) {
    const Landmarks& p = sides[static_cast<int>(side)];
    const std::string missing = missing_landmarks(p, side);
    const bool right = side == Side::kRight;
    if (!missing.empty()) {
      if (!both_sides && !right) continue;
      throw RequestError("missing_column", field,
                         std::string("the file: no ") + (right ? "right" : "left") +
                             "-side marker for " + missing +
                             "; the planar model needs both legs (README: the marker set)",
                         ErrorKind::kBadRequest);
    }
    leg_series(p, side, time_s.size(), out);
    out.sides.push_back(right ? "right" : "left");
  }
  if (k.hip_x_m.size() > 1 && k.hip_x_m.back() < k.hip_x_m.front())
    throw RequestError("invalid_value", field,
                       "the file: the right hip moves towards -X; the model needs walking along "
                       "+X of the file's frame",
                       ErrorKind::kUnprocessable);
  return out;
}

}  // namespace

MarkerKinematics kinematics_from_markers(const MarkerTrajectories& m, bool both_sides,
                                         const std::string& field) {
  std::array<Landmarks, 2> sides{};
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l)
      sides[static_cast<int>(side)][l] = find(m, static_cast<Landmark>(l), side);
  return from_landmarks(m.time_s, sides, both_sides, field);
}

MarkerKinematics kinematics_from_landmarks(const std::vector<double>& time_s,
                                           const std::array<SideLandmarks, 2>& landmarks,
                                           bool both_sides, const std::string& field) {
  std::array<Landmarks, 2> sides{};
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < kLandmarkCount; ++l)
      sides[k][l] = landmarks[k][l].empty() ? nullptr : &landmarks[k][l];
  return from_landmarks(time_s, sides, both_sides, field);
}

}  // namespace og::api
