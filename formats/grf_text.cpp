#include "grf_text.hpp"

#include <algorithm>
#include <cmath>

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

// "1_ground_force_vx" -> {"1_ground_force", "vx"}; nullopt for any other label.
std::optional<PlateColumn> plate_column(const std::string& label) {
  const auto underscore = label.rfind('_');
  if (underscore == std::string::npos || label.find("ground_force") == std::string::npos)
    return std::nullopt;
  const std::string component = label.substr(underscore + 1);
  static const std::vector<std::string> all = {"vx", "vy", "vz", "px", "py", "pz"};
  if (std::find(all.begin(), all.end(), component) == all.end()) return std::nullopt;
  return PlateColumn{label.substr(0, underscore), component};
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
               "<name>_py, with ground_force in the name (e.g. ground_force_vx or "
               "1_ground_force_vx)",
               "missing_column");
  for (const auto& stem : stems)
    for (const char* component : kComponents)
      if (!of[stem].contains(component))
        text::fail(kField, at_labels,
                   "missing column '" + stem + "_" + component +
                       "': a plate needs _vx, _vy, _px "
                       "and _py",
                   "missing_column");

  text::read_opensim_rows(kField, lines, header, t, *time_column, kMinRows);
  g.time_s = t.columns[*time_column];
  for (const auto& stem : stems) {
    const auto& c = of[stem];
    for (const char* component : {"vx", "vy"}) check_magnitude(t, c.at(component), kMaxForceN, "N");
    for (const char* component : {"px", "py"})
      check_magnitude(t, c.at(component), kMaxPositionM, "m");
    g.plates.push_back({stem, t.columns[c.at("vx")], t.columns[c.at("vy")], t.columns[c.at("px")],
                        t.columns[c.at("py")]});
  }
  return g;
}

}  // namespace og::api
