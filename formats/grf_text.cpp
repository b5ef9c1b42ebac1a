#include "grf_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

#include "text_table.hpp"

namespace og::api {
namespace {

constexpr const char* kField = "grf.text";
constexpr std::size_t kMinRows = 20;
constexpr double kMaxForceN = 1e4, kMaxPositionM = 1e4;

// The four in-plane components of a plate, in this order.
constexpr const char* kComponents[] = {"vx", "vy", "px", "py"};

struct PlateColumn {
  std::string stem, component;
};

// Where `word` occurs in `label`, ignoring case (npos: nowhere); the last occurrence.
std::size_t find_word(const std::string& label, std::string_view word) {
  std::string lower = label;
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return lower.rfind(word);
}

// "1_ground_force_vx" -> {"1_ground_force", "vx"}; nullopt for any other label. Any stem naming
// a force is a plate, as OpenSim's ExternalForce takes any identifier: ground_force (OpenSim's
// own examples), r.gr_force (BTS's OpenSim export), calcn_r_force (AddBiomechanics).
std::optional<PlateColumn> plate_column(const std::string& label) {
  const auto underscore = label.rfind('_');
  if (underscore == std::string::npos ||
      find_word(label.substr(0, underscore), "force") == std::string::npos)
    return std::nullopt;
  const std::string component = label.substr(underscore + 1);
  static const std::vector<std::string> all = {"vx", "vy", "vz", "px", "py", "pz"};
  if (std::find(all.begin(), all.end(), component) == all.end()) return std::nullopt;
  return PlateColumn{label.substr(0, underscore), component};
}

// The plate's torque about the lab's z axis (out of the walking plane): its stem with "force"
// turned into "torque", then "_z" (ground_force -> ground_torque_z, ground_force_r ->
// ground_torque_r_z, 1_ground_force -> 1_ground_torque_z, r.gr_force -> r.gr_torque_z).
std::string torque_z_label(const std::string& stem) {
  const auto at = find_word(stem, "force");
  const bool upper = std::isupper(static_cast<unsigned char>(stem[at]));
  return stem.substr(0, at) + (upper ? "Torque" : "torque") + stem.substr(at + 5) + "_z";
}

// OpenSim's ID applies a plate's torque at its point with the force, so a file may give the point
// anywhere with the torque making up the moment (the plate's centre, or the CoP with a residual
// Tz). In the plane only Tz matters, and moving the point along x by Tz/fy carries it: the
// moment about z, px fy - py fx + Tz, is unchanged. Below 1 N the point is left as read (the
// plate is unloaded there, and Tz/fy would only be noise).
void fold_torque_z(std::vector<double>& px, const std::vector<double>& fy,
                   const std::vector<double>& tz) {
  constexpr double kMinForceN = 1;
  for (std::size_t i = 0; i < px.size(); ++i)
    if (std::abs(fy[i]) >= kMinForceN) px[i] += tz[i] / fy[i];
}

// Every value of a column within [-limit, limit], named by line and column when not.
void check_magnitude(const text::Table& t, std::size_t c, double limit, const char* unit) {
  for (std::size_t i = 0; i < t.columns[c].size(); ++i)
    if (std::abs(t.columns[c][i]) > limit)
      text::fail(kField, text::at_cell(t.row_lines[i], c, t.names[c]),
                 text::num(t.columns[c][i]) + " " + unit + " is outside -" + text::num(limit) +
                     " to " + text::num(limit));
}

}  // namespace

PlateGrfInput parse_grf_mot(std::string_view content) {
  const auto lines = text::lines_of(content);
  const text::OpenSimHeader header = text::read_opensim_header(kField, lines);
  const int label_line = lines[header.label_index].number;

  text::Table t;
  std::optional<std::size_t> time_column;
  std::vector<std::string> stems;                                // in the file's order
  std::map<std::string, std::map<std::string, std::size_t>> of;  // stem -> component -> column
  PlateGrfInput g;
  for (const std::string& label : text::split_blanks(lines[header.label_index].text)) {
    const std::size_t c = t.names.size();
    t.names.push_back(label);
    const std::string where = text::at_cell(label_line, c, label);
    if (label == "time") {
      if (time_column) text::fail(kField, where, "a second time column");
      time_column = c;
      continue;
    }
    const auto pc = plate_column(label);
    if (!pc || pc->component == "vz" || pc->component == "pz") {
      g.ignored_columns.push_back(label);
      continue;
    }
    auto& components = of[pc->stem];
    if (components.empty()) stems.push_back(pc->stem);
    if (components.contains(pc->component))
      text::fail(kField, where, "'" + label + "' appears twice");
    components[pc->component] = c;
  }
  const std::string at_labels = text::at_line(label_line);
  if (!time_column) text::fail(kField, at_labels, "missing column 'time'", "missing_column");
  if (stems.empty())
    text::fail(kField, at_labels,
               "no force plate: a plate is the columns <name>_vx, <name>_vy, <name>_px and "
               "<name>_py, with force in the name (e.g. ground_force_vx, 1_ground_force_vx or "
               "ground_force_r_vx)",
               "missing_column");
  for (const auto& stem : stems)
    for (const char* component : kComponents)
      if (!of[stem].contains(component))
        text::fail(kField, at_labels,
                   "missing column '" + stem + "_" + component +
                       "': a plate needs _vx, _vy, _px "
                       "and _py",
                   "missing_column");

  std::map<std::string, std::size_t> torque_z;  // stem -> its Tz column, where the file has one
  for (const auto& stem : stems) {
    const auto at = std::find(t.names.begin(), t.names.end(), torque_z_label(stem));
    if (at == t.names.end()) continue;
    torque_z[stem] = static_cast<std::size_t>(at - t.names.begin());
    std::erase(g.ignored_columns, *at);
  }

  text::read_opensim_rows(kField, lines, header, t, *time_column, kMinRows);
  g.time_s = t.columns[*time_column];
  if (auto w = text::repeated_rows_warning(kField, t)) g.warnings.push_back(*w);
  for (const auto& stem : stems) {
    const auto& c = of[stem];
    for (const char* component : {"vx", "vy"}) check_magnitude(t, c.at(component), kMaxForceN, "N");
    for (const char* component : {"px", "py"})
      check_magnitude(t, c.at(component), kMaxPositionM, "m");
    std::vector<double> px = t.columns[c.at("px")];
    if (torque_z.contains(stem)) {
      check_magnitude(t, torque_z.at(stem), kMaxForceN, "N m");
      fold_torque_z(px, t.columns[c.at("vy")], t.columns[torque_z.at(stem)]);
    }
    g.plates.push_back(
        {stem, t.columns[c.at("vx")], t.columns[c.at("vy")], std::move(px), t.columns[c.at("py")]});
  }
  return g;
}

}  // namespace og::api
