// Visual3D's ASCII export (its pipeline command Export_Data_To_ASCII_File; the layout of
// C-Motion's "Visual3D ASCII Format" page), sent as "kinematics.text" with format visual3d.
// Five header rows, then one row per frame, tab separated:
//   row 1: the file each column came from (its first cell empty);
//   row 2: the signal's name;  row 3: its type (LINK_MODEL_BASED, FRAME_NUMBERS, ...);
//   row 4: its folder (ORIGINAL, PROCESSED, ...);
//   row 5: "ITEM", then each column's component (X, Y, Z; 0 for a scalar);
//   then the rows: the frame number, then the values.
// Read as joint angles in degrees, the sagittal (X) component of the signals named <side> <joint>
// angle(s) for the hips, knees and ankles of both legs, and of the trunk's angle; any case, with
// or without spaces or underscores: "Right Hip Angles", "RHipAngles", "LEFT_KNEE_ANGLE", "Trunk
// Angle". Signs as the service's joint angles (docs/model.md §1): hip flexion +, knee flexion +,
// ankle dorsiflexion +, the trunk tilted back + (the X rotation of a lab whose +X is the
// subject's right and +Y forward); a pipeline whose knee flexion comes out negative negates it
// before exporting. Time: a TIME signal (the time at the POINT rate) makes the file a recording;
// without one the rows are one stride normalised over the gait cycle (the first row 0 %, the last
// 100 %), whose duration is kinematics.stride_time_s. Other signals and components are listed in
// ignored_columns. Errors are RequestErrors naming the field, line and column.
#include <cctype>
#include <map>

#include "analysis/names.hpp"
#include "registry.hpp"
#include "text_table.hpp"

namespace og::api {
namespace {

constexpr std::size_t kHeaderRows = 5;
constexpr std::size_t kMinRows = 20;  // as the other kinematics files
constexpr double kMaxAngleDeg = 360;

std::vector<std::string> tab_cells(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto tab = line.find('\t', start);
    out.push_back(text::trim(std::string_view(line).substr(start, tab - start)));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  if (out.size() > 1 && out.back().empty()) out.pop_back();  // a trailing tab
  return out;
}

// A signal's name without case, spaces or underscores: "Right Hip Angles" -> "righthipangles".
std::string squeezed(const std::string& name) {
  std::string out;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The joint angle (angle_names of the joint set) a squeezed signal name stands for.
const std::map<std::string, std::string>& joint_angle_of() {
  static const std::map<std::string, std::string> names = [] {
    std::map<std::string, std::string> m;
    for (const char* suffix : {"angle", "angles"}) {
      m[std::string("trunk") + suffix] = "trunk";
      for (const auto& [side, ours] : {std::pair<const char*, const char*>{"right", "_r"},
                                       {"r", "_r"},
                                       {"left", "_l"},
                                       {"l", "_l"}})
        for (const char* joint : {"hip", "knee", "ankle"})
          m[std::string(side) + joint + suffix] = std::string(joint) + ours;
    }
    return m;
  }();
  return names;
}

struct Visual3dColumns {
  text::Table table;
  std::map<std::string, std::size_t> angle_column;  // joint angle -> column
  std::optional<std::size_t> time_column;           // the TIME signal
  std::vector<std::string> ignored;
};

Visual3dColumns read_header(const std::string& field, const std::vector<text::Line>& lines) {
  if (lines.size() < kHeaderRows + 1)
    text::fail(field, "the file",
               "a Visual3D export has five header rows (file, signal, type, folder, ITEM and "
               "components) before its frames",
               "missing_column");
  const auto names = tab_cells(lines[1].text);
  const auto components = tab_cells(lines[4].text);
  if (components.empty() || components[0] != "ITEM")
    text::fail(field, text::at_line(lines[4].number),
               "the fifth header row starts with ITEM (then each column's component)",
               "missing_column");
  Visual3dColumns v;
  for (std::size_t c = 0; c < components.size(); ++c) {
    const std::string signal = c < names.size() ? names[c] : "";
    v.table.names.push_back(c == 0 ? "ITEM" : signal + " " + components[c]);
    if (c == 0) continue;
    const auto angle = joint_angle_of().find(squeezed(signal));
    if (squeezed(signal) == "time" && components[c] == "X") {
      v.time_column = c;
    } else if (angle != joint_angle_of().end() && components[c] == "X") {
      if (v.angle_column.contains(angle->second))
        text::fail(field, text::at_cell(lines[1].number, c, signal),
                   "a second signal for " + angle->second + " (also column " +
                       std::to_string(v.angle_column[angle->second] + 1) + ")");
      v.angle_column[angle->second] = c;
    } else {
      v.ignored.push_back(v.table.names.back());
    }
  }
  for (const auto& name : angle_names(AngleFormat::kJointAngles))
    if (!v.angle_column.contains(name))
      text::fail(field, text::at_line(lines[1].number),
                 "no signal for " + name +
                     " (e.g. \"Right Hip Angles\", \"Left Knee Angles\", \"Trunk Angle\", "
                     "component X)",
                 "missing_column");
  return v;
}

// The rows' times: the TIME signal's, or the stride's normalised frames.
void read_times(const Visual3dColumns& v, const KinematicsReadOptions& o, KinematicsInput& k) {
  if (v.time_column) {
    if (o.stride_time_s)
      throw RequestError("invalid_value", "kinematics.stride_time_s",
                         "'kinematics.stride_time_s' goes with a Visual3D export of one "
                         "normalised stride, not one with a TIME signal");
    k.time_s = v.table.columns[*v.time_column];
    k.recording = true;
    return;
  }
  if (!o.stride_time_s)
    throw RequestError("missing_field", "kinematics.stride_time_s",
                       "'kinematics.stride_time_s' is required with a Visual3D export without "
                       "a TIME signal (one stride normalised over the gait cycle)");
  const std::size_t n = v.table.row_lines.size();
  for (std::size_t i = 0; i < n; ++i)
    k.time_s.push_back(*o.stride_time_s * static_cast<double>(i) / static_cast<double>(n - 1));
}

}  // namespace

KinematicsFile read_visual3d(std::string_view content, const KinematicsReadOptions& o) {
  const auto lines = text::lines_of(content);
  Visual3dColumns v = read_header(o.field, lines);
  v.table.columns.resize(v.table.names.size());
  for (std::size_t i = kHeaderRows; i < lines.size(); ++i)
    if (!text::trim(lines[i].text).empty())
      text::add_row(o.field, v.table, tab_cells(lines[i].text), lines[i].number,
                    v.time_column.value_or(0));
  text::check_rows(o.field, v.table, kMinRows);
  KinematicsInput k;
  k.format = AngleFormat::kJointAngles;
  for (const auto& [name, c] : v.angle_column) {
    const auto& values = v.table.columns[c];
    for (std::size_t r = 0; r < values.size(); ++r)
      if (!(std::abs(values[r]) <= kMaxAngleDeg))
        text::fail(o.field, text::at_cell(v.table.row_lines[r], c, v.table.names[c]),
                   text::num(values[r]) + " deg is outside -360 to 360");
    k.angles_deg[name] = values;
  }
  read_times(v, o, k);
  k.ignored_columns = std::move(v.ignored);
  return {std::move(k), std::nullopt};
}

}  // namespace og::api
