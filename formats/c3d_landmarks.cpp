// markers_from_c3d (c3d_input.hpp): a C3D trial's landmarks, from a clinical marker set's joint
// centres or from the landmark table's markers, on the sagittal axes found from them.
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

#include "c3d_input.hpp"
#include "c3d_marker_refusals.hpp"
#include "c3d_points.hpp"
#include "c3d_subject.hpp"
#include "clinical_landmarks.hpp"
#include "text_table.hpp"

namespace og::api {
namespace {

constexpr std::size_t kMinFrames = kC3dMinFrames;

[[noreturn]] void fail(const std::string& field, const std::string& message,
                       const std::string& code = "invalid_c3d") {
  throw RequestError(code, field, "C3D file: " + message, ErrorKind::kUnprocessable);
}

// A request measurement that differs from the file's own PROCESSING value is used, and said: the
// lab entered the file's at the session, so a difference is more likely a mistyped or another
// session's value than a correction. Differences under 1 mm are rounding.
void warn_where_request_differs(const SubjectMeasurements& given, const FileMeasurements& file,
                                std::vector<Warning>& warnings) {
  const auto check = [&](const std::optional<double>& g, const std::optional<double>& f,
                         const std::string& name) {
    if (!g || !f || std::abs(*g - *f) < 1e-3) return;
    char text[200];
    std::snprintf(text, sizeof text, "%.3f m from the request is used; the file's %s gives %.3f m",
                  *g, file.parameter.at(name).c_str(), *f);
    warnings.push_back({"measurement_differs_from_file", text, "subject.measurements_m." + name});
  };
  const SubjectMeasurements& v = file.values;
  for (int k = 0; k < 2; ++k) {
    const auto sided = [&](const char* name) {
      return std::string(name) + (k == 0 ? ".right" : ".left");
    };
    check(given.leg_length[k], v.leg_length[k], sided("leg_length"));
    check(given.knee_width[k], v.knee_width[k], sided("knee_width"));
    check(given.ankle_width[k], v.ankle_width[k], sided("ankle_width"));
    check(given.asis_trochanter[k], v.asis_trochanter[k], sided("asis_trochanter"));
  }
  check(given.inter_asis, v.inter_asis, "inter_asis");
  check(given.marker_diameter, v.marker_diameter, "marker_diameter");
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

std::string frames_text(long first, long last) {
  return first == last ? "frame " + std::to_string(first)
                       : "frames " + std::to_string(first) + "-" + std::to_string(last);
}

// One warning for the points set aside as medial, one for every gap filled within the kept frames,
// one for the frames left out (naming the gap that bounds them where one does).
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
  if (!points.set_aside().empty()) {
    std::string list;
    for (const std::string& m : points.set_aside()) list += (list.empty() ? "" : ", ") + m;
    out.push_back({"medial_marker_set_aside",
                   "C3D file: " + list +
                       " not taken for the lateral knee or ankle its label stands for: the file "
                       "describes it as medial (the landmark's next name was taken where the file "
                       "has one)",
                   field});
  }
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

}  // namespace

C3dMarkers markers_from_c3d(const C3dFile& f, const std::string& field,
                            const SubjectMeasurements& given) {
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
  const FileMeasurements from_file = measurements_from_c3d(f);
  warn_where_request_differs(given, from_file, out.warnings);
  TrialLandmarks3 p = landmarks_3d(points.lookup(), given_or(given, from_file.values), f.frames);
  out.marker_set = p.report;
  if (!from_file.subject_group_note.empty())
    out.marker_set.notes.push_back(from_file.subject_group_note);
  if (const C3dParameter* sets = f.parameter("SUBJECTS:MARKER_SETS");
      sets && !sets->strings.empty())
    out.marker_set.lab_name = sets->strings[0];
  const Landmarks3& p3 = p.paths;
  const auto [a, b] = kept_span(p3, f.frames);
  if (b - a < kMinFrames) refuse_gap(f, points, p3, out.marker_set, field);
  try {
    out.axes = find_axes(p3, a, b, field, "C3D file");
  } catch (const RequestError&) {
    require_legs(f, p3, field);  // where that is why, said instead
    throw;
  }
  require_legs(f, p3, field, true);
  std::vector<double> time_s(f.frames);
  for (std::size_t i = 0; i < f.frames; ++i)
    time_s[i] = (f.first_frame - 1 + static_cast<double>(i)) / f.point_rate_hz;
  project_landmarks(p, time_s, a, b, out);
  gap_warnings(f, points, out.marker_set, a, b, field, out.warnings);
  out.ignored_labels = points.unread_labels();
  out.subject = subject_from_c3d(f);
  return out;
}

}  // namespace og::api
