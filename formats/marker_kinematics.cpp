#include "marker_kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "marker_set.hpp"
#include "text_table.hpp"

namespace og::api {
namespace {

constexpr double kFlatWithinM = 0.015;

// The first of the landmark's names the file has; nullptr when none.
// The file's marker a landmark's name matches (marker_key: case and spaces aside); two of the
// file's markers matching one name is an error naming both.
const std::string* found_name(const MarkerTrajectories& m, Landmark l, Side side) {
  for (const auto& name : marker_names(l, side)) {
    const std::string key = marker_key(name);
    const std::string* found = nullptr;
    for (const auto& [file_name, path] : m.xy_m) {
      if (marker_key(file_name) != key) continue;
      if (found)
        throw RequestError("ambiguous_marker", "kinematics.text",
                           "the file: the marker name '" + key + "' matches two markers, '" +
                               *found + "' and '" + file_name +
                               "': rename or remove one (names match whatever their case)",
                           ErrorKind::kUnprocessable);
      found = &file_name;
    }
    if (found) return found;
  }
  return nullptr;
}

// Its path; nullptr when none.
const std::vector<Vec2>* find(const MarkerTrajectories& m, Landmark l, Side side) {
  const std::string* name = found_name(m, l, side);
  return name ? &m.xy_m.at(*name) : nullptr;
}

// Whether the forefoot marker is a toe marker (the foot's front end), not the 5th metatarsal
// head: only then does heel -> forefoot measure the foot.
bool is_toe_name(const std::string& name) {
  return name.find("oe") != std::string::npos || name.find("OE") != std::string::npos;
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
// Per side and landmark, the file's points it came from (empty: none known).
using LandmarkPoints = std::array<std::array<std::vector<std::string>, kLandmarkCount>, 2>;

// One leg's landmarks as the joint centres the lengths are measured on (types.hpp).
// clinical: a clinical marker set (Plug-in Gait, Helen Hayes, CGM, Codamotion, CAST), whose
// protocols place the TOE marker on the 2nd metatarsal head (its 5th-metatarsal markers on the 5th
// head): heel -> forefoot is then shorter than the foot by the toes, and only a marker named as
// the toe's tip measures it.
bool measures_foot(const std::vector<std::string>& forefoot_points, bool clinical) {
  if (forefoot_points.size() != 1 || !is_toe_name(forefoot_points[0])) return false;
  return !clinical || forefoot_points[0].find("Tip") != std::string::npos;
}

constexpr const char* kMetatarsalNote =
    "the foot's length is not measured: the clinical marker sets place the forefoot marker on a "
    "metatarsal head, not at the toe's tip";

LegCentres leg_centres(const Landmarks& p, const std::vector<std::string>& forefoot_points,
                       bool clinical) {
  const auto path = [&](Landmark l) {
    const std::vector<Vec2>* q = p[static_cast<int>(l)];
    return q ? *q : std::vector<Vec2>{};
  };
  LegCentres leg;
  leg.hip = path(Landmark::kHip), leg.knee = path(Landmark::kKnee);
  leg.ankle = path(Landmark::kAnkle), leg.heel = path(Landmark::kHeel);
  leg.forefoot = path(Landmark::kForefoot);
  if (measures_foot(forefoot_points, clinical)) leg.toe = leg.forefoot;
  return leg;
}

// What a clinical set's hip centre is computed or read from, where no trochanter marker is.
constexpr const char* kHipCentreFrom =
    "; or, for the hip's centre, a clinical set's pelvis markers: RASI and LASI with RPSI and LPSI "
    "or SACR (R.ASIS, R_IAS, ...), or the lab's hip centres RHJC/LHJC (RFEP/LFEP)";

// The required landmarks missing from one side's paths (null where absent), as a message lists
// them.
// A missing heel is not missing: the foot's line then runs from the ankle (foot_rear).
std::string missing_landmarks(const Landmarks& p, Side side) {
  std::string missing;
  for (int l = 0; l < kLandmarkCount; ++l) {
    const auto landmark = static_cast<Landmark>(l);
    if (landmark == Landmark::kHeel && p[static_cast<int>(Landmark::kAnkle)]) continue;
    if (!p[l] && !landmark_optional(landmark, side))
      missing += std::string(missing.empty() ? "" : "; ") + landmark_name(landmark) + " (" +
                 accepted(landmark, side) + (landmark == Landmark::kHip ? kHipCentreFrom : "") +
                 ")";
  }
  return missing;
}

// The foot line's rear end: the heel marker, or without one the ankle, as Plug-in Gait's foot runs
// from the ankle centre to TOE (Helen Hayes dynamic trials often carry no heel marker). Either
// line is zeroed where the foot is flattest, so only the angle's offset differs, and that is
// removed by the zero.
const std::vector<Vec2>& foot_rear(const Landmarks& p) {
  const auto* heel = p[static_cast<int>(Landmark::kHeel)];
  return heel ? *heel : *p[static_cast<int>(Landmark::kAnkle)];
}

constexpr const char* kNoHeelNote =
    "marker set: no heel marker; the foot's angle is the ankle -> forefoot line's, zeroed where "
    "the foot is flattest, and the foot's heel comes from the height";

// One leg's segment angles, marker lengths and hip path (and, on the right, the trunk's angle).
void leg_series(const Landmarks& p, Side side, std::size_t n, MarkerKinematics& out) {
  KinematicsInput& k = out.kinematics;
  const bool right = side == Side::kRight;
  const auto& hip = *p[static_cast<int>(Landmark::kHip)];
  const auto& knee = *p[static_cast<int>(Landmark::kKnee)];
  const auto& ankle = *p[static_cast<int>(Landmark::kAnkle)];
  const auto& shank_top =
      p[static_cast<int>(Landmark::kShankTop)] ? *p[static_cast<int>(Landmark::kShankTop)] : knee;
  const auto& heel = foot_rear(p);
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

// A stride moves the hip a metre or so; one of 0.2 m is a shuffle at the slowest.
constexpr double kMinHipTravelM = 0.2;

// The right hip's travel along the walking direction over the trial.
double hip_travel_m(const std::vector<double>& hip_x) {
  return hip_x.size() > 1 ? hip_x.back() - hip_x.front() : 0.0;
}

// A heel that swings at least this far fore and aft of its hip, cycle after cycle, steps.
constexpr double kMinHeelSwingM = 0.3;

// How many times a leg's heel swings fore and aft of the hip (forward past the top quarter of its
// range after it was behind the bottom quarter), and that range; zero where it swings less than
// kMinHeelSwingM.
std::pair<int, double> heel_swings(const Landmarks& p, const std::vector<double>& hip_x) {
  if (!p[static_cast<int>(Landmark::kHeel)] && !p[static_cast<int>(Landmark::kAnkle)])
    return {0, 0.0};
  const auto& heel = foot_rear(p);
  std::vector<double> d;
  for (std::size_t i = 0; i < heel.size() && i < hip_x.size(); ++i)
    if (std::isfinite(heel[i].x()) && std::isfinite(hip_x[i])) d.push_back(heel[i].x() - hip_x[i]);
  if (d.empty()) return {0, 0.0};
  const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
  const double range = *hi - *lo;
  if (range < kMinHeelSwingM) return {0, range};
  int swings = 0;
  bool behind = false;
  for (double x : d) {
    if (x < *lo + 0.25 * range) behind = true;
    if (behind && x > *hi - 0.25 * range) ++swings, behind = false;
  }
  return {swings, range};
}

// A trial in which the hip does not travel (standing, a calibration or functional trial, walking
// in place) has no stride to analyse; one in which it travels against the walking direction (the
// feet's forward, for a C3D trial) is walked backwards. A hip that stays put while both heels
// swing fore and aft of it, two strides or more, walks on a treadmill: its mechanics in the lab's
// frame are those of walking over the floor at the belt's speed (the frame moving with a belt of
// constant speed is as inertial as the lab's), so it is analysed, with a warning saying so.
std::optional<Warning> require_walking(const std::vector<double>& hip_x,
                                       const std::array<Landmarks, 2>& sides,
                                       const std::vector<double>& time_s,
                                       const std::string& field) {
  const double travel = hip_travel_m(hip_x);
  const std::string over =
      " m along the walking direction in the trial's " +
      text::num(std::round((time_s.empty() ? 0.0 : time_s.back() - time_s.front()) * 100) / 100) +
      " s";
  const double shown_m = std::round(travel * 1000) / 1000 + 0.0;  // + 0.0: never "-0"
  if (std::abs(travel) < kMinHipTravelM) {
    const auto [right, right_m] = heel_swings(sides[0], hip_x);
    const auto [left, left_m] = heel_swings(sides[1], hip_x);
    if (right >= 2 && left >= 2)
      return Warning{"treadmill_walking",
                     "the file: the right hip travels " + text::num(shown_m) + over +
                         " while the heels swing " + text::num(std::round(right_m * 100) / 100) +
                         " m (right) and " + text::num(std::round(left_m * 100) / 100) +
                         " m (left) fore and aft of it, " + std::to_string(std::min(right, left)) +
                         " times or more: walking on a treadmill, analysed in the lab's frame "
                         "as walking over the floor at the belt's speed (the same mechanics "
                         "while the belt's speed is constant)",
                     field};
    throw RequestError("not_walking", field,
                       "the file: the subject does not walk: the right hip travels " +
                           text::num(shown_m) + over +
                           " (a stride covers a metre or so) and the heels do not swing fore and "
                           "aft of it as on a treadmill: a standing, calibration or functional "
                           "trial, or walking in place, has no stride to analyse",
                       ErrorKind::kUnprocessable);
  }
  if (travel < 0)
    throw RequestError("walking_backwards", field,
                       "the file: the right hip moves backwards, " +
                           text::num(std::round(-travel * 1000) / 1000) + over +
                           " the other way from the one the feet point (heel to forefoot): a "
                           "walk backwards is not analysed",
                       ErrorKind::kUnprocessable);
  return std::nullopt;
}

// Both sides' landmark paths (null where absent) into the kinematics.
MarkerKinematics from_landmarks(const std::vector<double>& time_s,
                                const std::array<Landmarks, 2>& sides, const LandmarkPoints& points,
                                const std::string& source, bool clinical, bool both_sides,
                                const std::string& field) {
  MarkerKinematics out;
  KinematicsInput& k = out.kinematics;
  k.format = AngleFormat::kSegmentAngles;
  k.recording = true;
  k.time_s = time_s;
  k.sagittal_centres = SagittalCentres{{}, source, ""};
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
    if (!p[static_cast<int>(Landmark::kHeel)])
      k.warnings.push_back({"no_heel_marker",
                            std::string(kNoHeelNote) + " (" + (right ? "right" : "left") + ")",
                            field});
    const auto& names = points[static_cast<int>(side)];
    for (int l = 0; l < kLandmarkCount; ++l)
      if (p[l])
        for (const auto& name : names[l])
          if (std::find(k.landmark_markers.begin(), k.landmark_markers.end(), name) ==
              k.landmark_markers.end())
            k.landmark_markers.push_back(name);
    k.sagittal_centres->legs[right ? 0 : 1] =
        leg_centres(p, names[static_cast<int>(Landmark::kForefoot)], clinical);
    if (clinical && p[static_cast<int>(Landmark::kForefoot)] &&
        k.sagittal_centres->legs[right ? 0 : 1].toe.empty())
      k.sagittal_centres->foot_note = kMetatarsalNote;
    out.sides.push_back(right ? "right" : "left");
  }
  if (auto treadmill = require_walking(k.hip_x_m, sides, time_s, field))
    k.warnings.push_back(std::move(*treadmill));
  return out;
}

// The landmark paths as pointers (null where empty) and, from the report, the points each came
// from; returns the centres' source in words.
std::string landmark_points(const std::array<SideLandmarks, 2>& landmarks,
                            const MarkerSetReport* report, std::array<Landmarks, 2>& sides,
                            LandmarkPoints& points, bool& clinical) {
  clinical = false;
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < kLandmarkCount; ++l) {
      sides[k][l] = landmarks[k][l].empty() ? nullptr : &landmarks[k][l];
      const std::string key =
          std::string(landmark_name(static_cast<Landmark>(l))) + (k == 0 ? "_r" : "_l");
      if (report)
        for (const LandmarkSource& src : report->landmarks)
          if (src.landmark == key) {
            points[k][l] = src.points;
            // a hip centre read or computed, not a trochanter marker: a clinical set
            if (l == static_cast<int>(Landmark::kHip) && src.source != "marker") clinical = true;
          }
    }
  return clinical ? report->recognised + " landmarks" : std::string(kLandmarkCentres);
}

// A gap on a marker a landmark uses (the table's first name the file has): the error naming its
// cell; gaps on the file's other markers are no matter.
void require_no_gaps(const MarkerTrajectories& m, const std::string& field) {
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l)
      if (const std::string* name = found_name(m, static_cast<Landmark>(l), side))
        if (const auto gap = m.gap_at.find(*name); gap != m.gap_at.end())
          text::fail(field, gap->second,
                     "marker '" + *name + "' has no position (a gap): fill gaps first");
}

}  // namespace

Warning walking_towards_minus_x(double travel_m, const std::string& field) {
  return {"walking_towards_minus_x",
          "the file: the right hip travels " + text::num(std::round(travel_m * 1000) / 1000) +
              " m towards -X: the lab frame was turned 180 deg about up (X -> -X), so that the "
              "walk is along +X, and a force-plate file recorded with it is turned the same way "
              "(its centres of pressure and fore-aft forces)",
          field};
}

MarkerTrajectories turned_about_up(const MarkerTrajectories& m) {
  MarkerTrajectories turned = m;
  for (auto& [name, path] : turned.xy_m)
    for (Vec2& p : path) p.x() = -p.x();
  for (auto& [name, path] : turned.z_m)  // a turn, not a mirror: Z -> -Z too
    for (double& z : path) z = -z;
  return turned;
}

MarkerKinematics kinematics_from_markers(const MarkerTrajectories& m, bool both_sides,
                                         const std::string& field) {
  require_no_gaps(m, field);
  // A .trc's frame has X forward by convention, but labs walk both ways: a walk towards -X is
  // turned 180 deg about up (X -> -X; Z, across the plane, is unused), not refused.
  if (const auto* hip = find(m, Landmark::kHip, Side::kRight)) {
    std::vector<double> x;
    for (const Vec2& p : *hip) x.push_back(p.x());
    if (hip_travel_m(x) <= -kMinHipTravelM) {
      MarkerKinematics out = kinematics_from_markers(turned_about_up(m), both_sides, field);
      out.kinematics.turned_about_up = true;
      out.kinematics.warnings.push_back(walking_towards_minus_x(-hip_travel_m(x), field));
      return out;
    }
  }
  std::array<Landmarks, 2> sides{};
  LandmarkPoints points;
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l) {
      const int k = static_cast<int>(side);
      sides[k][l] = find(m, static_cast<Landmark>(l), side);
      if (const std::string* name = found_name(m, static_cast<Landmark>(l), side))
        points[k][l] = {*name};
    }
  return from_landmarks(m.time_s, sides, points, kLandmarkCentres, false, both_sides, field);
}

MarkerKinematics kinematics_from_landmarks(const std::vector<double>& time_s,
                                           const std::array<SideLandmarks, 2>& landmarks,
                                           bool both_sides, const std::string& field,
                                           const MarkerSetReport* report) {
  std::array<Landmarks, 2> sides{};
  LandmarkPoints points;
  bool clinical = false;
  const std::string source = landmark_points(landmarks, report, sides, points, clinical);
  return from_landmarks(time_s, sides, points, source, clinical, both_sides, field);
}

SagittalCentres static_trial_centres(const std::vector<std::string>& static_markers,
                                     const std::array<SideLandmarks, 2>& landmarks,
                                     const MarkerSetReport* report,
                                     const std::vector<std::string>& walking_markers,
                                     const std::string& field) {
  std::vector<std::string> keys;  // names match as the C3D points do: by marker_key
  for (const auto& name : static_markers) keys.push_back(marker_key(name));
  for (const auto& name : walking_markers)
    if (std::find(keys.begin(), keys.end(), marker_key(name)) == keys.end())
      throw RequestError("static_marker_mismatch", field,
                         "the static trial has no marker '" + name +
                             "', which the walking trial's landmarks use: both trials must carry "
                             "the same marker set",
                         ErrorKind::kUnprocessable);
  std::array<Landmarks, 2> sides{};
  LandmarkPoints points;
  bool clinical = false;
  const std::string source = landmark_points(landmarks, report, sides, points, clinical);
  SagittalCentres c{{}, source, ""};
  for (int k = 0; k < 2; ++k) {
    c.legs[k] = leg_centres(sides[k], points[k][static_cast<int>(Landmark::kForefoot)], clinical);
    if (clinical && sides[k][static_cast<int>(Landmark::kForefoot)] && c.legs[k].toe.empty())
      c.foot_note = kMetatarsalNote;
  }
  return c;
}

SagittalCentres static_trial_centres(const MarkerTrajectories& m,
                                     const std::vector<std::string>& walking_markers,
                                     const std::string& field) {
  require_no_gaps(m, field);
  std::array<SideLandmarks, 2> landmarks;
  MarkerSetReport report;
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l)
      if (const std::string* name = found_name(m, static_cast<Landmark>(l), side)) {
        const int k = static_cast<int>(side);
        landmarks[k][l] = m.xy_m.at(*name);
        report.landmarks.push_back(
            {std::string(landmark_name(static_cast<Landmark>(l))) + (k == 0 ? "_r" : "_l"),
             "marker",
             "",
             {*name}});
      }
  std::vector<std::string> names;
  for (const auto& [name, path] : m.xy_m) names.push_back(name);
  return static_trial_centres(names, landmarks, &report, walking_markers, field);
}

}  // namespace og::api
