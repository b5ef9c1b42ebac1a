#include "grf_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string_view>

#include "plate_sign.hpp"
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

// OpenSim's external loads are in its ground frame, y up: the vertical force, about a body weight
// in stance, outweighs the others. A lab frame written as it is (z up, or x up) would put the
// weight in another column and the plates' loads under no foot: refused, naming the axis.
void check_vertical_is_y(const text::Table& t, const std::string& stem, std::size_t vx,
                         std::size_t vy, std::optional<std::size_t> vz) {
  // Only a plate a foot stood on tells: an idle plate's drift or cross-talk (tens of N on any
  // axis) says nothing of the frame, and such a plate may be mapped to none.
  constexpr double kFootOnItN = 100;
  double sx = 0, sy = 0, sz = 0, largest = 0;
  for (std::size_t i = 0; i < t.columns[vy].size(); ++i) {
    const double x = t.columns[vx][i], y = t.columns[vy][i], z = vz ? t.columns[*vz][i] : 0;
    const double norm = std::sqrt(x * x + y * y + z * z);
    largest = std::max(largest, norm);
    if (norm <= kPlateLoadedN) continue;
    sx += std::abs(x), sy += std::abs(y), sz += std::abs(z);
  }
  if (largest < kFootOnItN || (sy >= sx && sy >= sz)) return;
  const char axis = sz > sx ? 'z' : 'x';
  throw RequestError("plate_frame", kField,
                     "plate '" + stem + "': while loaded its force is mostly along " + axis +
                         " (mean |" + stem + "_v" + axis + "| " +
                         text::num(std::round(std::max(sx, sz) / std::max(sy, 1e-9) * 100) / 100) +
                         " times |" + stem +
                         "_vy|): OpenSim's external loads are in its ground frame, y up "
                         "(x forward); rotate the file into it",
                     ErrorKind::kUnprocessable);
}

// A plate whose vertical force points down while loaded gives the force on the plate, not on
// the body: reversed (plate_sign.hpp) with a warning, as the C3D path does; the point (and
// Tz/fy) does not depend on it.
std::optional<Warning> reverse_if_on_the_plate(PlateSeries& p) {
  if (!reverse_if_downward(p)) return std::nullopt;
  return Warning{"plate_force_reversed",
                 "plate '" + p.name + "': " + p.name + "_vy points down while loaded: taken as " +
                     "the force on the plate, its sign reversed (OpenSim's external loads give "
                     "the ground's force on the body, vy up)",
                 kField};
}

// The label row read: the time column, each plate's columns (its vz and Tz where the file has
// them), and the columns the analysis does not use.
struct GrfColumns {
  std::optional<std::size_t> time;
  std::vector<std::string> stems;                                // in the file's order
  std::map<std::string, std::map<std::string, std::size_t>> of;  // stem -> component -> column
  std::map<std::string, std::size_t> vz, tz;                     // stem -> column
  std::vector<std::string> ignored;
};

GrfColumns read_labels(const text::Line& labels, text::Table& t) {
  GrfColumns g;
  for (const std::string& label : text::split_blanks(labels.text)) {
    const std::size_t c = t.names.size();
    t.names.push_back(label);
    const std::string where = text::at_cell(labels.number, c, label);
    if (label == "time") {
      if (g.time) text::fail(kField, where, "a second time column");
      g.time = c;
      continue;
    }
    const auto pc = plate_column(label);
    if (!pc || pc->component == "vz" || pc->component == "pz") {
      g.ignored.push_back(label);
      if (pc && pc->component == "vz") g.vz[pc->stem] = c;  // only for the frame's check
      continue;
    }
    auto& components = g.of[pc->stem];
    if (components.empty()) g.stems.push_back(pc->stem);
    if (components.contains(pc->component))
      text::fail(kField, where, "'" + label + "' appears twice");
    components[pc->component] = c;
  }
  const std::string at_labels = text::at_line(labels.number);
  if (!g.time) text::fail(kField, at_labels, "missing column 'time'", "missing_column");
  if (g.stems.empty())
    text::fail(kField, at_labels,
               "no force plate: a plate is the columns <name>_vx, <name>_vy, <name>_px and "
               "<name>_py, with force in the name (e.g. ground_force_vx, 1_ground_force_vx or "
               "ground_force_r_vx)",
               "missing_column");
  for (const auto& stem : g.stems) {
    for (const char* component : kComponents)
      if (!g.of[stem].contains(component))
        text::fail(
            kField, at_labels,
            "missing column '" + stem + "_" + component + "': a plate needs _vx, _vy, _px and _py",
            "missing_column");
    const auto at = std::find(t.names.begin(), t.names.end(), torque_z_label(stem));
    if (at == t.names.end()) continue;
    g.tz[stem] = static_cast<std::size_t>(at - t.names.begin());
    std::erase(g.ignored, *at);
  }
  return g;
}

// One plate's series from the rows: checked, its Tz folded in, its sign made the body's.
PlateSeries read_plate(const text::Table& t, const GrfColumns& g, const std::string& stem,
                       std::vector<Warning>& warnings) {
  const auto& c = g.of.at(stem);
  for (const char* component : {"vx", "vy"}) check_magnitude(t, c.at(component), kMaxForceN, "N");
  for (const char* component : {"px", "py"})
    check_magnitude(t, c.at(component), kMaxPositionM, "m");
  const auto vz = g.vz.find(stem);
  check_vertical_is_y(t, stem, c.at("vx"), c.at("vy"),
                      vz == g.vz.end() ? std::nullopt : std::optional(vz->second));
  PlateSeries p{stem, t.columns[c.at("vx")], t.columns[c.at("vy")], t.columns[c.at("px")],
                t.columns[c.at("py")]};
  if (const auto tz = g.tz.find(stem); tz != g.tz.end()) {
    check_magnitude(t, tz->second, kMaxForceN, "N m");
    fold_torque_z(p.cop_x_m, p.fy_n, t.columns[tz->second]);
  }
  if (auto w = reverse_if_on_the_plate(p)) warnings.push_back(*w);
  return p;
}

}  // namespace

PlateGrfInput parse_grf_mot(std::string_view content) {
  const auto lines = text::lines_of(content);
  const text::OpenSimHeader header = text::read_opensim_header(kField, lines);
  text::Table t;
  const GrfColumns columns = read_labels(lines[header.label_index], t);
  const std::optional<Warning> n_rows =
      text::read_opensim_rows(kField, lines, header, t, *columns.time, kMinRows);
  PlateGrfInput g;
  if (n_rows) g.warnings.push_back(*n_rows);
  g.time_s = t.columns[*columns.time];
  g.ignored_columns = columns.ignored;
  if (auto w = text::repeated_rows_warning(kField, t)) g.warnings.push_back(*w);
  for (const auto& stem : columns.stems)
    g.plates.push_back(read_plate(t, columns, stem, g.warnings));
  return g;
}

}  // namespace og::api
