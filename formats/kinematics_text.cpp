#include "kinematics_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include "analysis/names.hpp"
#include "core/vec2.hpp"
#include "opensim_convention.hpp"
#include "text_table.hpp"

namespace og::api {
namespace {

constexpr const char* kField = "kinematics.text";
constexpr std::size_t kMinRows = 20;
constexpr double kMaxAngleDeg = 360;  // as the array forms
constexpr double kMaxPositionM = 1e4;

const std::vector<std::string>& kSegmentSet = angle_names(AngleFormat::kSegmentAngles);
const std::vector<std::string>& kJointSet = angle_names(AngleFormat::kJointAngles);

using text::at_cell;
using text::at_line;
using text::Line;
using text::num;
using text::Table;
using text::trim;

[[noreturn]] void fail(const std::string& where, const std::string& message,
                       const std::string& code = "invalid_value") {
  text::fail(kField, where, message, code);
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
  return out;
}

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(std::string_view(line).substr(start, comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// Every value of a column within [lo, hi], named by line and column when not.
void check_range(const Table& t, std::size_t c, double lo, double hi, const char* unit) {
  for (std::size_t i = 0; i < t.columns[c].size(); ++i)
    if (!(t.columns[c][i] >= lo && t.columns[c][i] <= hi))
      fail(at_cell(t.row_lines[i], c, t.names[c]),
           num(t.columns[c][i]) + " " + unit + " is outside " + num(lo) + " to " + num(hi));
}

// Optional columns beyond the angles: the hip paths and the marker lengths (m).
const std::vector<std::string> kHipColumns = {"hip_x_m", "hip_y_m", "hip_l_x_m", "hip_l_y_m"};
const std::vector<std::string> kMarkerLengthSegments = {"thigh_r", "shank_r", "thigh_l", "shank_l"};
std::string marker_length_column(const std::string& segment) {
  return segment + "_marker_length_m";
}

// What the columns of a CSV header are.
struct CsvHeader {
  std::vector<std::string> names;  // as written
  std::size_t time_column = 0;
  bool percent = false;                           // percent_gait_cycle rather than time_s
  const std::vector<std::string>* set = nullptr;  // kSegmentSet or kJointSet
  std::map<std::string, std::size_t> column_of;   // angle (without _deg) or hip name -> column
};

const std::string& columns_help() {
  static const std::string help =
      "the columns are time_s or percent_gait_cycle, the segment angles (" + joined(kSegmentSet) +
      ") or the joint angles (" + joined(kJointSet) +
      ") in degrees, optionally with _deg, and optionally hip_x_m, hip_y_m (right hip), "
      "hip_l_x_m, hip_l_y_m (left hip) and thigh_r_marker_length_m, shank_r_marker_length_m, "
      "thigh_l_marker_length_m, shank_l_marker_length_m";
  return help;
}

CsvHeader read_csv_header(const Line& line) {
  CsvHeader h;
  std::optional<std::size_t> time_column;
  for (std::string name : split_commas(line.text)) {
    if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
      name = name.substr(1, name.size() - 2);
    const std::size_t c = h.names.size();
    h.names.push_back(name);
    const std::string where = at_cell(line.number, c, name);
    if (name == "time_s" || name == "percent_gait_cycle") {
      if (time_column)
        fail(where, "a second time column (column " + std::to_string(*time_column + 1) + " is '" +
                        h.names[*time_column] + "')");
      time_column = c;
      h.percent = name == "percent_gait_cycle";
      continue;
    }
    std::string canonical = name;
    if (canonical.size() > 4 && canonical.ends_with("_deg")) canonical.resize(canonical.size() - 4);
    const bool is_extra = contains(kHipColumns, name) ||
                          std::ranges::any_of(kMarkerLengthSegments, [&](const std::string& s) {
                            return name == marker_length_column(s);
                          });
    const bool in_segments = contains(kSegmentSet, canonical);
    if (!is_extra && !in_segments && !contains(kJointSet, canonical))
      fail(where, "unknown column '" + name + "'; " + columns_help(), "unknown_column");
    if (!is_extra && canonical != "trunk") {  // trunk is in both sets
      const auto* mine = in_segments ? &kSegmentSet : &kJointSet;
      if (h.set && h.set != mine)
        fail(where,
             "'" + name + "' is a " + (in_segments ? "segment" : "joint") +
                 " angle, but earlier columns are " + (in_segments ? "joint" : "segment") +
                 " angles: use one set",
             "unknown_column");
      h.set = mine;
    }
    if (const auto it = h.column_of.find(canonical); it != h.column_of.end())
      fail(where, "'" + canonical + "' appears twice (also column " +
                      std::to_string(it->second + 1) + ")");
    h.column_of[canonical] = c;
  }
  const std::string where = at_line(line.number);
  if (!time_column)
    fail(where, "no time column: name one time_s or percent_gait_cycle", "missing_column");
  h.time_column = *time_column;
  if (!h.set) h.set = &kSegmentSet;  // only trunk given: name the segment set's missing angles
  for (const auto& n : *h.set)
    if (!h.column_of.contains(n)) fail(where, "missing column '" + n + "'", "missing_column");
  for (const auto& [x, y] : {std::pair<std::string, std::string>{"hip_x_m", "hip_y_m"},
                             std::pair<std::string, std::string>{"hip_l_x_m", "hip_l_y_m"}})
    if (h.column_of.contains(x) != h.column_of.contains(y))
      fail(where,
           "missing column '" + (h.column_of.contains(x) ? y : x) + "': the hip path needs both",
           "missing_column");
  if (h.column_of.contains("hip_l_x_m") && !h.column_of.contains("hip_x_m"))
    fail(where, "missing column 'hip_x_m': the left hip path goes with the right one",
         "missing_column");
  return h;
}

// The header, which must say the angle unit: guessing would be off by a factor of 57 in every
// angle.
text::OpenSimHeader read_mot_header(const std::vector<Line>& lines) {
  text::OpenSimHeader h = text::read_opensim_header(kField, lines);
  if (!h.in_degrees)
    fail("the header (lines 1-" + std::to_string(h.endheader_line) + ")",
         "no inDegrees=yes or inDegrees=no line, so the angle unit is unknown", "missing_column");
  return h;
}

// The coordinate a label names: newer OpenSim writes paths, /jointset/hip_r/hip_flexion_r/value
// (and .../speed, which is not a coordinate's value and stays as it is, to be ignored).
std::string coordinate_name(const std::string& label) {
  const auto last = label.rfind('/');
  if (last == std::string::npos || last == 0 || !label.ends_with("/value")) return label;
  const auto before = label.rfind('/', last - 1);
  return before == std::string::npos ? label : label.substr(before + 1, last - before - 1);
}

// A .mot's label line read: the columns the conversion uses (each once), those it ignores, and
// every label's coordinate name (the convention's evidence).
struct MotColumns {
  Table table;
  std::map<std::string, std::size_t> column_of;
  std::vector<std::string> ignored, coordinates;
};

MotColumns read_mot_labels(const Line& labels) {
  const std::vector<std::string> required = {"time",         "pelvis_tilt",   "hip_flexion_r",
                                             "knee_angle_r", "ankle_angle_r", "hip_flexion_l",
                                             "knee_angle_l", "ankle_angle_l"};
  const std::vector<std::string> optional = {"lumbar_extension", "pelvis_tx",   "pelvis_ty",
                                             "pelvis_rotation",  "pelvis_list", "pelvis_tz"};
  MotColumns m;
  for (const std::string& label : text::split_blanks(labels.text)) {
    const std::size_t c = m.table.names.size();
    m.table.names.push_back(label);
    const std::string name = coordinate_name(label);
    m.coordinates.push_back(name);
    if (!contains(required, name) && !contains(optional, name)) {
      m.ignored.push_back(label);
      continue;
    }
    // The planar angles do not use these; they only place the hip centres (analysis/hip_centres).
    if (name == "pelvis_rotation" || name == "pelvis_list" || name == "pelvis_tz")
      m.ignored.push_back(label);
    if (const auto it = m.column_of.find(name); it != m.column_of.end())
      fail(at_cell(labels.number, c, label),
           "'" + name + "' appears twice (also column " + std::to_string(it->second + 1) + ")");
    m.column_of[name] = c;
  }
  for (const auto& n : required)
    if (!m.column_of.contains(n))
      fail(at_line(labels.number), "missing column '" + n + "'", "missing_column");
  if (m.column_of.contains("pelvis_tx") != m.column_of.contains("pelvis_ty"))
    fail(at_line(labels.number),
         std::string("missing column '") +
             (m.column_of.contains("pelvis_tx") ? "pelvis_ty" : "pelvis_tx") +
             "': the pelvis path needs both",
         "missing_column");
  return m;
}

// A rotation column in degrees (translations stay in m), each value within one turn either way.
struct MotDegrees {
  const MotColumns& m;
  double to_deg;
  std::vector<double> operator()(const std::string& name) const {
    const std::size_t c = m.column_of.at(name);
    std::vector<double> v = m.table.columns[c];
    for (double& x : v) x *= to_deg;
    for (std::size_t r = 0; r < v.size(); ++r)
      if (std::abs(v[r]) > kMaxAngleDeg)
        fail(at_cell(m.table.row_lines[r], c, m.table.names[c]),
             num(v[r]) + " deg is outside -360 to 360");
    return v;
  }
};

// pelvis_tilt is about the ground's z axis: its sign flips for a subject who walks towards -x,
// which is refused. Walking along another horizontal line is read, with a warning: the hip path
// (pelvis_tx) and a plate file's CoP are taken along +x and shrink by the cosine of the heading,
// and an .osim's posed joint centres are seen in the x-y plane.
std::optional<Warning> check_forward_walking(const std::vector<double>& pelvis_rotation_deg,
                                             int label_line) {
  double mean = 0;
  for (double v : pelvis_rotation_deg) mean += v / static_cast<double>(pelvis_rotation_deg.size());
  if (std::abs(mean) > 90)
    fail(at_line(label_line) + " (pelvis_rotation)",
         "the pelvis faces backwards (mean pelvis_rotation " + num(std::round(mean)) +
             " deg): the conversion needs walking along +x of the OpenSim ground",
         "invalid_value");
  constexpr double kOffAxisDeg = 15;  // cos 15 deg = 0.966: a 3.4 % shorter forward path
  if (std::abs(mean) <= kOffAxisDeg) return std::nullopt;
  return Warning{"walking_off_axis",
                 "the pelvis faces " + num(std::round(mean)) +
                     " deg from the OpenSim ground's +x on average (pelvis_rotation): the "
                     "conversion takes +x as the walking direction, so the forward hip path and "
                     "a plate file's centre of pressure shrink by about cos(" +
                     num(std::round(mean)) +
                     " deg); rotate the recording to walk along +x for a true sagittal view",
                 kField};
}

// OpenSim rotations are all about +z, counter-clockwise + in our sagittal view, as our angles:
// trunk = pelvis_tilt + lumbar_extension, thigh = pelvis_tilt + hip_flexion, shank = thigh -
// knee flexion, foot = shank + ankle_angle (+ = dorsiflexion). flexion_sign: the knee's flexion
// sign in the file's model family.
KinematicsInput sagittal_segment_angles(const MotColumns& m, const MotDegrees& deg_column,
                                        double flexion_sign) {
  const auto pelvis = deg_column("pelvis_tilt");
  const auto lumbar = m.column_of.contains("lumbar_extension")
                          ? deg_column("lumbar_extension")
                          : std::vector<double>(pelvis.size(), 0.0);
  KinematicsInput k;
  k.format = AngleFormat::kSegmentAngles;
  k.recording = true;
  k.time_s = m.table.columns[m.column_of.at("time")];
  auto& trunk = k.angles_deg["trunk"];
  for (std::size_t r = 0; r < pelvis.size(); ++r) trunk.push_back(pelvis[r] + lumbar[r]);
  for (const char* side : {"_r", "_l"}) {
    const auto hip = deg_column(std::string("hip_flexion") + side);
    const auto knee = deg_column(std::string("knee_angle") + side);
    const auto ankle = deg_column(std::string("ankle_angle") + side);
    auto& thigh = k.angles_deg[std::string("thigh") + side];
    auto& shank = k.angles_deg[std::string("shank") + side];
    auto& foot = k.angles_deg[std::string("foot") + side];
    for (std::size_t r = 0; r < hip.size(); ++r) {
      thigh.push_back(pelvis[r] + hip[r]);
      shank.push_back(thigh.back() - flexion_sign * knee[r]);
      foot.push_back(shank.back() + ankle[r]);
    }
  }
  // The pelvis origin is not the hip joint centre (gait2392: the centre is about 7 cm behind and
  // below it, turning with the pelvis): the paths hold the origin until the analysis places the
  // centres from the pelvis pose (analysis/hip_centres.hpp).
  if (m.column_of.contains("pelvis_tx")) {
    k.hip_x_m = m.table.columns[m.column_of.at("pelvis_tx")];
    k.hip_y_m = m.table.columns[m.column_of.at("pelvis_ty")];
    PelvisPose p;
    p.tx_m = k.hip_x_m;
    p.ty_m = k.hip_y_m;
    const std::vector<double> zeros(pelvis.size(), 0.0);
    p.tz_m =
        m.column_of.contains("pelvis_tz") ? m.table.columns[m.column_of.at("pelvis_tz")] : zeros;
    p.tilt_deg = pelvis;
    p.list_deg = m.column_of.contains("pelvis_list") ? deg_column("pelvis_list") : zeros;
    p.rotation_deg =
        m.column_of.contains("pelvis_rotation") ? deg_column("pelvis_rotation") : zeros;
    k.pelvis = std::move(p);
  }
  return k;
}

// A CSV's series, each within its range: the angle set, the hip paths and the marker lengths.
KinematicsInput csv_series(const CsvHeader& h, const Table& t) {
  KinematicsInput k;
  k.format = h.set == &kSegmentSet ? AngleFormat::kSegmentAngles : AngleFormat::kJointAngles;
  for (const auto& n : *h.set) {
    check_range(t, h.column_of.at(n), -kMaxAngleDeg, kMaxAngleDeg, "deg");
    k.angles_deg[n] = t.columns[h.column_of.at(n)];
  }
  const std::pair<const char*, std::vector<double>*> hips[4] = {{"hip_x_m", &k.hip_x_m},
                                                                {"hip_y_m", &k.hip_y_m},
                                                                {"hip_l_x_m", &k.hip_l_x_m},
                                                                {"hip_l_y_m", &k.hip_l_y_m}};
  for (const auto& [name, series] : hips) {
    if (!h.column_of.contains(name)) continue;
    check_range(t, h.column_of.at(name), -kMaxPositionM, kMaxPositionM, "m");
    *series = t.columns[h.column_of.at(name)];
  }
  for (const auto& segment : kMarkerLengthSegments) {
    const auto it = h.column_of.find(marker_length_column(segment));
    if (it == h.column_of.end()) continue;
    check_range(t, it->second, kMinMarkerLengthM, kMaxMarkerLengthM, "m");
    k.marker_lengths_m[segment] = t.columns[it->second];
  }
  return k;
}

// A CSV's times: time_s as given (a recording), or percent_gait_cycle of stride_time_s.
void csv_times(const CsvHeader& h, const Table& t, std::optional<double> stride_time_s,
               KinematicsInput& k) {
  const auto& time = t.columns[h.time_column];
  if (!h.percent) {
    if (stride_time_s)
      throw RequestError("invalid_value", "kinematics.stride_time_s",
                         "'kinematics.stride_time_s' goes with a percent_gait_cycle column, not "
                         "time_s");
    k.time_s = time;
    k.recording = true;
    return;
  }
  // One stride in percent of the cycle, as the array form.
  if (!stride_time_s)
    throw RequestError("missing_field", "kinematics.stride_time_s",
                       "'kinematics.stride_time_s' is required with a percent_gait_cycle column");
  if (time.front() != 0 || time.back() != 100)
    fail(at_line(time.front() != 0 ? t.row_lines.front() : t.row_lines.back()),
         "percent_gait_cycle must run from 0 to 100");
  for (double p : time) k.time_s.push_back(p / 100 * *stride_time_s);
}

}  // namespace

KinematicsInput parse_kinematics_csv(std::string_view text, std::optional<double> stride_time_s) {
  const auto lines = text::lines_of(text);
  const auto skippable = [](const std::string& l) {
    const std::string s = trim(l);
    return s.empty() || s[0] == '#';
  };
  std::size_t i = 0;
  while (i < lines.size() && skippable(lines[i].text)) ++i;
  if (i == lines.size())
    fail("the file", "no header row (time_s or percent_gait_cycle and the angle columns)",
         "missing_column");
  const CsvHeader h = read_csv_header(lines[i]);

  // The rows.
  Table t;
  t.names = h.names;
  t.columns.resize(t.names.size());
  for (++i; i < lines.size(); ++i)
    if (!skippable(lines[i].text))
      text::add_row(kField, t, split_commas(lines[i].text), lines[i].number, h.time_column);
  text::check_rows(kField, t, kMinRows);

  KinematicsInput k = csv_series(h, t);
  csv_times(h, t, stride_time_s, k);
  if (auto w = text::repeated_rows_warning(kField, t)) k.warnings.push_back(*w);
  return k;
}

KinematicsInput parse_kinematics_mot(std::string_view text,
                                     std::optional<OpenSimConvention> convention) {
  const auto lines = text::lines_of(text);
  const text::OpenSimHeader header = read_mot_header(lines);
  const int label_line = lines[header.label_index].number;
  MotColumns m = read_mot_labels(lines[header.label_index]);
  const std::optional<Warning> n_rows =
      text::read_opensim_rows(kField, lines, header, m.table, m.column_of["time"], kMinRows);
  const MotDegrees deg_column{m, *header.in_degrees ? 1.0 : 180.0 / kPi};
  std::optional<Warning> off_axis;
  if (m.column_of.contains("pelvis_rotation"))
    off_axis = check_forward_walking(deg_column("pelvis_rotation"), label_line);

  // The knees tell gait2392 (flexion negative) from Rajagopal (flexion positive) files apart.
  std::vector<KneeColumn> knees;
  for (const char* name : {"knee_angle_r", "knee_angle_l"})
    knees.push_back({m.table.names[m.column_of[name]], static_cast<int>(m.column_of[name]) + 1,
                     deg_column(name)});
  const ConventionChoice choice =
      decide_convention(convention, header.lines, m.coordinates, knees, kField);

  KinematicsInput k = sagittal_segment_angles(m, deg_column, knee_flexion_sign(choice.convention));
  k.convention_used = convention_name(choice.convention);
  k.convention_decided_by = convention_source_name(choice.source);
  k.convention_evidence = choice.evidence;
  k.warnings = choice.warnings;
  if (n_rows) k.warnings.push_back(*n_rows);
  if (off_axis) k.warnings.push_back(*off_axis);
  if (auto w = text::repeated_rows_warning(kField, m.table)) k.warnings.push_back(*w);
  k.ignored_columns = std::move(m.ignored);
  for (std::size_t c = 0; c < m.coordinates.size(); ++c)
    if (c != m.column_of.at("time")) k.mot_coordinates[m.coordinates[c]] = m.table.columns[c];
  k.mot_to_deg = deg_column.to_deg;
  return k;
}

}  // namespace og::api
