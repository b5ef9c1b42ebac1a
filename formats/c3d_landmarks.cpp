// markers_from_c3d (c3d_input.hpp): a C3D trial's landmarks, from a clinical marker set's joint
// centres or from the landmark table's markers, on the sagittal axes found from them.
#include <cctype>
#include <cmath>
#include <map>

#include "c3d_input.hpp"
#include "c3d_marker_refusals.hpp"
#include "c3d_points.hpp"
#include "clinical_landmarks.hpp"
#include "text_table.hpp"

namespace og::api {
namespace {

constexpr std::size_t kMinFrames = kC3dMinFrames;
constexpr double kTrunkLineM = 0.5;  // the length of the trunk line made from the pelvis

using Landmarks3 = std::array<std::array<Path3, kLandmarkCount>, 2>;

[[noreturn]] void fail(const std::string& field, const std::string& message,
                       const std::string& code = "invalid_c3d") {
  throw RequestError(code, field, "C3D file: " + message, ErrorKind::kUnprocessable);
}

std::optional<double> processing_mm(const C3dFile& f, const std::string& name) {
  const C3dParameter* p = f.parameter("PROCESSING:" + name);
  if (!p || p->numbers.empty() || !(p->numbers[0] > 0) || !std::isfinite(p->numbers[0]))
    return std::nullopt;
  return p->numbers[0] * 1e-3;
}

// PROCESSING's lengths are in mm, as Vicon Nexus and pyCGM2 write them.
SubjectMeasurements measurements(const C3dFile& f) {
  SubjectMeasurements m;
  for (int k = 0; k < 2; ++k) {
    const std::string s = k == 0 ? "R" : "L";
    m.leg_length[k] = processing_mm(f, s + "LEGLENGTH");
    m.knee_width[k] = processing_mm(f, s + "KNEEWIDTH");
    m.ankle_width[k] = processing_mm(f, s + "ANKLEWIDTH");
    m.asis_trochanter[k] = processing_mm(f, s + "ASISTROCANTERDISTANCE");
  }
  m.inter_asis = processing_mm(f, "INTERASISDISTANCE");
  m.marker_diameter = processing_mm(f, "MARKERDIAMETER");
  return m;
}

bool known(const Eigen::Vector3d& v) { return v.allFinite(); }

// Landmarks from the table's markers (Winter, gait2392, trochanter sets).
void table_landmarks(C3dPoints& points, Landmarks3& out, MarkerSetReport& report) {
  report.recognised = "landmark markers (trochanter, lateral epicondyle, malleolus, heel, toe)";
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l)
      for (const std::string& name : marker_names(static_cast<Landmark>(l), side))
        if (const Path3* p = points.get(name)) {
          out[static_cast<int>(side)][l] = *p;
          report.landmarks.push_back({std::string(landmark_name(static_cast<Landmark>(l))) +
                                          (side == Side::kRight ? "_r" : "_l"),
                                      "marker",
                                      "the surface marker stands for it",
                                      {name}});
          break;
        }
}

bool required(Side side, int l, const Landmarks3& p) {
  const auto landmark = static_cast<Landmark>(l);
  return !p[static_cast<int>(side)][l].empty() && !landmark_optional(landmark, side);
}

bool frame_complete(const Landmarks3& p, std::size_t i) {
  for (Side side : {Side::kRight, Side::kLeft})
    for (int l = 0; l < kLandmarkCount; ++l)
      if (required(side, l, p) && !known(p[static_cast<int>(side)][l][i])) return false;
  return true;
}

// The longest run of consecutive frames at which every landmark is known: a long gap on a
// landmark outside that run costs the frames on its far side, not the whole trial.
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

// The unfilled gap that leaves a landmark unknown at frame i, as a message names it; empty when
// the frame's landmark could not be placed for another reason.
std::string gap_at(const C3dFile& f, C3dPoints& points, const MarkerSetReport& report,
                   std::size_t i) {
  for (const auto& src : report.landmarks)
    for (const std::string& name : src.points)
      for (const MarkerGap& g :
           points.gaps_of(name) ? *points.gaps_of(name) : std::vector<MarkerGap>{})
        if (!g.filled && g.first <= i && i < g.first + g.frames)
          return "marker '" + points.label(name) + "' (point " +
                 std::to_string(points.point_index(name) + 1) + ") at frame " +
                 std::to_string(f.first_frame + static_cast<long>(g.first)) +
                 " has no position (a gap of " + std::to_string(g.frames) + " frames; gaps up to " +
                 std::to_string(kMaxFilledGapFrames) + " frames are filled)";
  return "";
}

// Too few complete frames: the error names the file's point and its gap.
[[noreturn]] void refuse_gap(const C3dFile& f, C3dPoints& points, const Landmarks3& p,
                             const MarkerSetReport& report, const std::string& field) {
  std::optional<std::size_t> unplaced;  // a computed centre that failed, not a gap
  for (std::size_t i = 0; i < f.frames; ++i) {
    if (frame_complete(p, i)) continue;
    const std::string gap = gap_at(f, points, report, i);
    if (!gap.empty()) fail(field, gap + ": fill it first");
    if (!unplaced) unplaced = i;
  }
  if (unplaced)
    fail(field, "frame " + std::to_string(f.first_frame + static_cast<long>(*unplaced)) +
                    ": a landmark could not be placed (its markers in line)");
  fail(field,
       "fewer than " + std::to_string(kMinFrames) +
           " frames in which every landmark's markers are present",
       "too_few_samples");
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

// Up: the lab axis along which the hip lies above the heel (or ankle); forward: the other along
// which the forefoot lies ahead of it (both averaged over the kept frames), over both feet where
// both have a rear landmark and a forefoot: a 5th metatarsal marker lies lateral of the heel, as
// far as it lies ahead of it on a plantarflexed foot (leasanchez/Simu_Marche_Casadi's equinus
// trials: heel -> R_FM5 82 mm ahead and 82 mm lateral on average, which took the lateral axis for
// forward), and the two feet's lateral offsets cancel.
LabAxes find_axes(const Landmarks3& p, std::size_t a, std::size_t b, const std::string& field) {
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
      fail(field,
           std::string("no marker for the ") + landmark_name(l) + " (" +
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
      fail(field, "cannot tell the lab's up axis: the hip lies above the heel by " +
                      text::num(up[0]) + ", " + text::num(up[1]) + ", " + text::num(up[2]) +
                      " m (X, Y, Z) on average");
  Eigen::Vector3d ahead = mean_offset(heel, side[static_cast<int>(Landmark::kForefoot)], a, b);
  const auto& other = p[1 - k];
  if (!other[static_cast<int>(rear_of(other))].empty() &&
      !other[static_cast<int>(Landmark::kForefoot)].empty())
    ahead += mean_offset(other[static_cast<int>(rear_of(other))],
                         other[static_cast<int>(Landmark::kForefoot)], a, b);
  const int others[2] = {(axes.up + 1) % 3, (axes.up + 2) % 3};
  std::tie(axes.forward, axes.forward_sign) = dominant(ahead, {others[0], others[1]});
  if (std::abs(ahead[axes.forward]) == 0)
    fail(field, "cannot tell the walking direction: the forefoot is not ahead of the heel");
  return axes;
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

std::string frames_text(long first, long last) {
  return first == last ? "frame " + std::to_string(first)
                       : "frames " + std::to_string(first) + "-" + std::to_string(last);
}

// One warning for every gap filled within the kept frames, one for the frames left out (naming
// the gap that bounds them where one does).
void gap_warnings(const C3dFile& f, C3dPoints& points, const MarkerSetReport& report, std::size_t a,
                  std::size_t b, const std::string& field, std::vector<Warning>& out) {
  std::string filled;
  for (const auto& [name, gaps] : points.gaps())
    for (const MarkerGap& g : gaps)
      if (g.filled && g.first + g.frames > a && g.first < b)
        filled += std::string(filled.empty() ? "" : "; ") + "'" + points.label(name) + "' " +
                  frames_text(f.first_frame + static_cast<long>(g.first),
                              f.first_frame + static_cast<long>(g.first + g.frames - 1)) +
                  " (" + std::to_string(g.frames) + ")";
  if (!filled.empty())
    out.push_back({"marker_gaps_filled",
                   "C3D file: marker gaps of up to " + std::to_string(kMaxFilledGapFrames) +
                       " frames filled with a cubic through the two recorded frames either side "
                       "(as the labs' spline fill): " +
                       filled,
                   field});
  if (a > 0 || b < f.frames) {
    const std::string before = a > 0 ? gap_at(f, points, report, a - 1) : "";
    const std::string after = b < f.frames ? gap_at(f, points, report, b) : "";
    const std::string why = before + (before.empty() || after.empty() ? "" : "; ") + after;
    out.push_back({"frames_left_out",
                   "C3D file: only " +
                       frames_text(f.first_frame + static_cast<long>(a),
                                   f.first_frame + static_cast<long>(b) - 1) +
                       " of " +
                       frames_text(f.first_frame, f.first_frame + static_cast<long>(f.frames) - 1) +
                       " are analysed: a landmark's markers are missing before or after them" +
                       (why.empty() ? "" : " (" + why + ")"),
                   field});
  }
}

}  // namespace

namespace {

// The landmarks in 3-D, frame by frame, and how each was obtained.
Landmarks3 landmarks_3d(const C3dFile& f, C3dPoints& points, MarkerSetReport& report,
                        std::optional<ClinicalLandmarks>& clinical) {
  Landmarks3 p;
  const PointLookup lookup = points.lookup();
  if (is_clinical_set(lookup)) {
    clinical = clinical_landmarks(lookup, measurements(f), f.frames);
    p = clinical->path;
    report.recognised = clinical->recognised;
    report.landmarks = clinical->origins;
    report.notes = clinical->notes;
  } else {
    table_landmarks(points, p, report);
  }
  if (const C3dParameter* sets = f.parameter("SUBJECTS:MARKER_SETS");
      sets && !sets->strings.empty())
    report.lab_name = sets->strings[0];
  return p;
}

// The file's tracking clusters, as the refusal names them: numbered points that come three or
// more at a time ("R_THIGH_1..." of R_THIGH_1..4), or a thigh's or shank's points named by their
// place on it ("RThigh(Superior, Inferior, Lateral)": modenaxe's PS_ngait trials). Placed on a
// segment anywhere, not on a landmark.
std::vector<std::string> cluster_stems(const std::vector<std::string>& keys) {
  std::map<std::string, int> count;
  std::map<std::string, std::vector<std::string>> placed;
  static const char* places[] = {"superior",  "inferior", "lateral",  "medial", "anterior",
                                 "posterior", "upper",    "lower",    "front",  "back",
                                 "top",       "down",     "proximal", "distal"};
  for (const std::string& k : keys) {
    std::size_t end = k.size();
    while (end > 0 && std::isdigit(static_cast<unsigned char>(k[end - 1]))) --end;
    if (end != k.size() && end != 0) {
      while (end > 0 && (k[end - 1] == '_' || k[end - 1] == ' ')) --end;
      if (end > 0) ++count[k.substr(0, end) + "_1..."];
      continue;
    }
    std::string low = k;
    for (char& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* place : places) {
      const std::string w = place;
      if (low.size() <= w.size() || low.compare(low.size() - w.size(), w.size(), w) != 0) continue;
      std::string stem = k.substr(0, k.size() - w.size());
      while (!stem.empty() && (stem.back() == '_' || stem.back() == ' ')) stem.pop_back();
      const std::string ls = low.substr(0, stem.size());
      for (const char* segment : {"thigh", "shank", "femur", "tibia"})
        if (ls.find(segment) != std::string::npos)
          placed[stem].push_back(k.substr(k.size() - w.size()));
      break;
    }
  }
  std::vector<std::string> out;
  for (const auto& [stem, n] : count)
    if (n >= 3) out.push_back(stem);
  for (const auto& [stem, where] : placed) {
    if (where.size() < 3) continue;
    std::string list;
    for (const std::string& w : where) list += (list.empty() ? "" : ", ") + w;
    out.push_back(stem + "(" + list + ")");
  }
  return out;
}

// Neither leg has a knee or an ankle (and so the lab's axes cannot be found): the refusal says what
// the file carries instead (an upper-body set, or tracking clusters whose landmarks only the lab's
// static calibration knows).
// only_clusters: refuse only where the file has tracking clusters (the lab's axes were found
// from its hip, heel and forefoot; the legs' missing landmarks are otherwise said later).
void require_legs(const C3dFile& f, const Landmarks3& p, const std::string& field,
                  bool only_clusters = false) {
  for (int k = 0; k < 2; ++k)
    if (!p[k][static_cast<int>(Landmark::kKnee)].empty() ||
        !p[k][static_cast<int>(Landmark::kAnkle)].empty())
      return;
  std::vector<std::string> keys;  // the file's labels without a "Subject:" prefix
  for (const std::string& l : f.point_labels)
    if (const std::string k = l.substr(l.rfind(':') == std::string::npos ? 0 : l.rfind(':') + 1);
        !k.empty())
      keys.push_back(k);
  std::string listed;
  for (std::size_t i = 0; i < keys.size() && i < 12; ++i) listed += (i ? ", " : "") + keys[i];
  if (keys.size() > 12) listed += ", ...";
  if (keys.empty()) listed = "none labelled";
  const std::vector<std::string> stems = cluster_stems(keys);
  if (only_clusters && stems.empty()) return;
  // Without clusters, what the file shows of its legs (its labels, their descriptions) is said
  // where it shows something: "No leg marker at all" would mislead.
  if (stems.empty()) refuse_unmatched_landmarks(f, landmarks_found(p), kMinFrames, field);
  std::string clusters;
  for (const std::string& s : stems) clusters += (clusters.empty() ? "" : ", ") + s;
  bool feet = false;
  for (int k = 0; k < 2; ++k)
    feet = feet || !p[k][static_cast<int>(Landmark::kHeel)].empty() ||
           !p[k][static_cast<int>(Landmark::kForefoot)].empty();
  fail(field,
       "no knee or ankle marker (nor a lab's knee or ankle centre) on either leg; its " +
           std::to_string(f.point_labels.size()) + " points: " + listed +
           (!stems.empty() ? ". The legs carry tracking clusters (" + clusters +
                                 "), whose knee and ankle only the lab's static calibration "
                                 "locates: send the trial with its knee and ankle markers "
                                 "(RKNE/RANK, R_FLE/R_FAL, ...) or centres (RKJC/RAJC)"
            : feet ? ""
                   : ". No leg marker at all: an upper-body or other set, not a gait marker "
                     "set"),
       "missing_column");
}

void record_centres(const Landmarks3& p3, const LabAxes& axes, std::size_t a, std::size_t b,
                    C3dMarkers& out) {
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
        const Eigen::Vector3d s = sagittal(path[i], axes);
        series[j]->push_back({s[0], s[1], s[2]});
      }
    }
  }
  out.joint_centres.time_s = out.time_s;
}

}  // namespace

C3dMarkers markers_from_c3d(const C3dFile& f, const std::string& field) {
  if (f.point_labels.empty()) fail(field, "no points (POINT:USED is 0)", "missing_column");
  if (f.frames < kMinFrames)
    throw RequestError("too_few_samples", field,
                       "C3D file: " + std::to_string(f.frames) + " frames; at least " +
                           std::to_string(kMinFrames) + " are needed",
                       ErrorKind::kUnprocessable);
  refuse_without_positions(f, kMinFrames, field);
  C3dPoints points(f, metres_per_unit(f.point_units, field), kMinFrames, field);
  C3dMarkers out;
  out.warnings = f.warnings;
  std::optional<ClinicalLandmarks> clinical;
  Landmarks3 p3 = landmarks_3d(f, points, out.marker_set, clinical);
  const auto [a, b] = kept_span(p3, f.frames);
  if (b - a < kMinFrames) refuse_gap(f, points, p3, out.marker_set, field);
  try {
    out.axes = find_axes(p3, a, b, field);
  } catch (const RequestError&) {
    require_legs(f, p3, field);  // where that is why, said instead
    throw;
  }
  require_legs(f, p3, field, true);
  if (clinical && clinical->trunk_from_pelvis)
    p3[0][static_cast<int>(Landmark::kTrunkTop)] =
        trunk_from_pelvis(*clinical, p3[0][static_cast<int>(Landmark::kHip)], out.axes, a, b);
  for (std::size_t i = a; i < b; ++i)
    out.time_s.push_back((f.first_frame - 1 + static_cast<double>(i)) / f.point_rate_hz);
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < kLandmarkCount; ++l) {
      if (p3[k][l].empty()) continue;
      auto& path = out.landmarks[k][l];
      for (std::size_t i = a; i < b; ++i) {
        const Eigen::Vector3d s = sagittal(p3[k][l][i], out.axes);
        path.emplace_back(s[0], s[1]);
      }
    }
  record_centres(p3, out.axes, a, b, out);
  gap_warnings(f, points, out.marker_set, a, b, field, out.warnings);
  out.ignored_labels = points.unread_labels();
  if (const C3dParameter* p = f.parameter("PROCESSING:BODYMASS");
      p && !p->numbers.empty() && p->numbers[0] > 0)
    out.mass_kg = p->numbers[0];
  if (const auto h = processing_mm(f, "HEIGHT")) out.height_m = *h;
  return out;
}

}  // namespace og::api
