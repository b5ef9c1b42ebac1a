#include "marker_landmarks.hpp"

#include <cmath>

#include "text_table.hpp"

namespace og::api {
namespace {

constexpr double kTrunkLineM = 0.5;  // the length of the trunk line made from the pelvis
const char* kAxisNames[] = {"X", "Y", "Z"};

// Landmarks from the table's markers (Winter, gait2392, trochanter sets).
void table_landmarks(const PointLookup& points, Landmarks3& out, MarkerSetReport& report) {
  report.recognised = "landmark markers (trochanter, lateral epicondyle, malleolus, heel, toe)";
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l)
      for (const std::string& name : marker_names(static_cast<Landmark>(l), side))
        if (const Path3* p = points(name)) {
          out[static_cast<int>(side)][l] = *p;
          report.landmarks.push_back({std::string(landmark_name(static_cast<Landmark>(l))) +
                                          (side == Side::kRight ? "_r" : "_l"),
                                      "marker",
                                      "the surface marker stands for it",
                                      {name}});
          break;
        }
}

Eigen::Vector3d mean_offset(const Path3& from, const Path3& to, std::size_t a, std::size_t b) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = a; i < b; ++i) sum += to[i] - from[i];
  return sum / static_cast<double>(b - a);
}

std::pair<int, double> dominant(const Eigen::Vector3d& v, std::initializer_list<int> allowed) {
  int best = *allowed.begin();
  for (int a : allowed)
    if (std::abs(v[a]) > std::abs(v[best])) best = a;
  return {best, v[best] < 0 ? -1.0 : 1.0};
}

// The foot's rear landmark on one side: the heel, or without a heel marker the ankle (a Helen
// Hayes dynamic trial).
Landmark rear_of(const std::array<Path3, kLandmarkCount>& side) {
  return side[static_cast<int>(Landmark::kHeel)].empty() ? Landmark::kAnkle : Landmark::kHeel;
}

// The trunk's top kTrunkLineM above the right hip, along the lab's up turned as the pelvis turns
// about its mean (the trunk upright on average).
Path3 trunk_from_pelvis(const ClinicalLandmarks& c, const Path3& hip, const LabAxes& axes,
                        std::size_t a, std::size_t b) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = a; i < b; ++i) mean += c.pelvis_up[i];
  mean /= static_cast<double>(b - a);
  const Eigen::Vector3d up = axes.up_sign * Eigen::Vector3d::Unit(axes.up);
  Path3 top(hip.size(), Eigen::Vector3d::Constant(std::nan("")));
  for (std::size_t i = a; i < b; ++i)
    top[i] = hip[i] + kTrunkLineM * (c.pelvis_up[i] - mean + up).normalized();
  return top;
}

Eigen::Vector3d sagittal(const Eigen::Vector3d& x, const LabAxes& axes) {
  const Eigen::Vector3d fwd = axes.forward_sign * Eigen::Vector3d::Unit(axes.forward);
  const Eigen::Vector3d up = axes.up_sign * Eigen::Vector3d::Unit(axes.up);
  return {x.dot(fwd), x.dot(up), x.dot(fwd.cross(up))};
}

void record_centres(const Landmarks3& p3, std::size_t a, std::size_t b, SagittalLandmarks& out) {
  const Landmark kinds[5] = {Landmark::kHip, Landmark::kKnee, Landmark::kAnkle, Landmark::kHeel,
                             Landmark::kForefoot};
  for (int k = 0; k < 2; ++k) {
    JointCentreTracks::Leg& leg = out.joint_centres.legs[k];
    std::vector<std::array<double, 3>>* series[5] = {&leg.hip_m, &leg.knee_m, &leg.ankle_m,
                                                     &leg.heel_m, &leg.toe_m};
    for (int j = 0; j < 5; ++j) {
      const Path3& path = p3[k][static_cast<int>(kinds[j])];
      if (path.empty()) continue;
      for (std::size_t i = a; i < b; ++i) {
        const Eigen::Vector3d s = sagittal(path[i], out.axes);
        series[j]->push_back({s[0], s[1], s[2]});
      }
    }
  }
  out.joint_centres.time_s = out.time_s;
}

bool required(Side side, int l, const Landmarks3& p) {
  const auto landmark = static_cast<Landmark>(l);
  return !p[static_cast<int>(side)][l].empty() && !landmark_optional(landmark, side);
}

}  // namespace

bool frame_complete(const Landmarks3& p, std::size_t i) {
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l)
      if (required(side, l, p) && !p[static_cast<int>(side)][l][i].allFinite()) return false;
  return true;
}

std::pair<std::size_t, std::size_t> kept_span(const Landmarks3& p, std::size_t frames) {
  std::size_t best_a = 0, best_b = 0;
  for (std::size_t a = 0; a < frames;) {
    if (!frame_complete(p, a)) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b < frames && frame_complete(p, b)) ++b;
    if (b - a > best_b - best_a) best_a = a, best_b = b;
    a = b;
  }
  return {best_a, best_b};
}

std::string LabAxes::text() const {
  return std::string("forward ") + (forward_sign < 0 ? "-" : "+") + kAxisNames[forward] + ", up " +
         (up_sign < 0 ? "-" : "+") + kAxisNames[up];
}

TrialLandmarks3 landmarks_3d(const PointLookup& points, const SubjectMeasurements& m,
                             std::size_t frames) {
  TrialLandmarks3 out;
  if (is_clinical_set(points)) {
    out.clinical = clinical_landmarks(points, m, frames);
    out.paths = out.clinical->path;
    out.report.recognised = out.clinical->recognised;
    out.report.landmarks = out.clinical->origins;
    out.report.notes = out.clinical->notes;
  } else {
    table_landmarks(points, out.paths, out.report);
  }
  return out;
}

// Up: the lab axis along which the hip lies above the heel (or ankle); forward: the other along
// which the forefoot lies ahead of it (both averaged over the kept frames), over both feet where
// both have a rear landmark and a forefoot: a 5th metatarsal marker lies lateral of the heel, as
// far as it lies ahead of it on a plantarflexed foot (leasanchez/Simu_Marche_Casadi's equinus
// trials: heel -> R_FM5 82 mm ahead and 82 mm lateral on average, which took the lateral axis for
// forward), and the two feet's lateral offsets cancel.
LabAxes find_axes(const Landmarks3& p, std::size_t a, std::size_t b, const std::string& field,
                  const std::string& file) {
  const std::string invalid = file.rfind("C3D", 0) == 0 ? "invalid_c3d" : "invalid_value";
  const auto fail = [&](const std::string& message, const std::string& code = "") {
    throw RequestError(code.empty() ? invalid : code, field, file + ": " + message,
                       ErrorKind::kUnprocessable);
  };
  const auto has = [&](int k, Landmark l) { return !p[k][static_cast<int>(l)].empty(); };
  const int k =
      has(0, Landmark::kHeel) || (!has(1, Landmark::kHeel) && has(0, Landmark::kAnkle)) ? 0 : 1;
  const auto& side = p[k];
  const Landmark rear = rear_of(side);
  for (Landmark l : {Landmark::kHip, rear, Landmark::kForefoot})
    if (side[static_cast<int>(l)].empty()) {
      std::string names;  // what was looked for, so that a lab sees which of its names to add
      for (const std::string& n : marker_names(l, k == 0 ? Side::kRight : Side::kLeft))
        names += (names.empty() ? "" : ", ") + n;
      fail(std::string("no marker for the ") + landmark_name(l) + " (" +
               (k == 0 ? "right" : "left") + " side; names matched, whatever their case: " + names +
               "; the lab's up and forward axes are found from the hip, the heel or ankle, and "
               "the forefoot)",
           "missing_column");
    }
  const auto& heel = side[static_cast<int>(rear)];
  const Eigen::Vector3d up = mean_offset(heel, side[static_cast<int>(Landmark::kHip)], a, b);
  LabAxes axes;
  std::tie(axes.up, axes.up_sign) = dominant(up, {0, 1, 2});
  for (int k = 0; k < 3; ++k)
    if (k != axes.up && !(std::abs(up[k]) < 0.5 * std::abs(up[axes.up])))
      fail("cannot tell the lab's up axis: the hip lies above the heel by " + text::num(up[0]) +
           ", " + text::num(up[1]) + ", " + text::num(up[2]) + " m (X, Y, Z) on average");
  Eigen::Vector3d ahead = mean_offset(heel, side[static_cast<int>(Landmark::kForefoot)], a, b);
  const auto& other = p[1 - k];
  if (!other[static_cast<int>(rear_of(other))].empty() &&
      !other[static_cast<int>(Landmark::kForefoot)].empty())
    ahead += mean_offset(other[static_cast<int>(rear_of(other))],
                         other[static_cast<int>(Landmark::kForefoot)], a, b);
  const int others[2] = {(axes.up + 1) % 3, (axes.up + 2) % 3};
  std::tie(axes.forward, axes.forward_sign) = dominant(ahead, {others[0], others[1]});
  if (std::abs(ahead[axes.forward]) == 0)
    fail("cannot tell the walking direction: the forefoot is not ahead of the heel");
  return axes;
}

void project_landmarks(TrialLandmarks3& p, const std::vector<double>& time_s, std::size_t a,
                       std::size_t b, SagittalLandmarks& out) {
  Landmarks3& p3 = p.paths;
  if (p.clinical && p.clinical->trunk_from_pelvis)
    p3[0][static_cast<int>(Landmark::kTrunkTop)] =
        trunk_from_pelvis(*p.clinical, p3[0][static_cast<int>(Landmark::kHip)], out.axes, a, b);
  out.time_s.assign(time_s.begin() + static_cast<long>(a), time_s.begin() + static_cast<long>(b));
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < kLandmarkCount; ++l) {
      if (p3[k][l].empty()) continue;
      auto& path = out.landmarks[k][l];
      for (std::size_t i = a; i < b; ++i) {
        const Eigen::Vector3d s = sagittal(p3[k][l][i], out.axes);
        path.emplace_back(s[0], s[1]);
      }
    }
  record_centres(p3, a, b, out);
}

KinematicsInput kinematics_of(SagittalLandmarks&& s, const std::string& field) {
  KinematicsInput k =
      kinematics_from_landmarks(s.time_s, s.landmarks, true, field, &s.marker_set).kinematics;
  k.lab_axes = s.axes.text();
  k.warnings.insert(k.warnings.end(), s.warnings.begin(), s.warnings.end());
  k.marker_set = std::move(s.marker_set);
  k.joint_centres = std::move(s.joint_centres);
  return k;
}

}  // namespace og::api
