#include "text_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

namespace og::api::text {

std::vector<Line> lines_of(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<Line> out;
  std::size_t pos = 0;
  for (int n = 1; pos <= text.size(); ++n) {
    auto end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    out.push_back({n, std::string(l)});
    pos = end + 1;
  }
  return out;
}

std::vector<std::string> split_blanks(const std::string& line) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (true) {
    const auto b = line.find_first_not_of(" \t", pos);
    if (b == std::string::npos) return out;
    const auto e = line.find_first_of(" \t", b);
    out.push_back(line.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return out;
    pos = e;
  }
}

std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string at_line(int line) { return "line " + std::to_string(line); }

std::string at_cell(int line, std::size_t column, const std::string& name) {
  return at_line(line) + ", column " + std::to_string(column + 1) + " (" + name + ")";
}

void fail(const std::string& field, const std::string& where, const std::string& message,
          const std::string& code) {
  throw RequestError(code, field, where + ": " + message);
}

double cell_number(const std::string& field, const std::string& cell, const std::string& where) {
  if (cell.empty()) fail(field, where, "the cell is empty");
  const char* first = cell.data() + (cell[0] == '+' ? 1 : 0);
  const char* last = cell.data() + cell.size();
  double v = 0;
  const auto [end, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || end != last || !std::isfinite(v))
    fail(field, where, "'" + cell + "' is not a number");
  return v;
}

void add_row(const std::string& field, Table& t, const std::vector<std::string>& cells, int line,
             std::size_t time_column) {
  if (cells.size() != t.names.size())
    fail(field, at_line(line),
         std::to_string(cells.size()) + " cells, but the header has " +
             std::to_string(t.names.size()) + " columns");
  for (std::size_t c = 0; c < cells.size(); ++c)
    t.columns[c].push_back(cell_number(field, cells[c], at_cell(line, c, t.names[c])));
  const auto& time = t.columns[time_column];
  // Repeated to within the printing's last digits (RRA's two copies of its last state differ in
  // the tenth decimal): 1e-6 of the file's unit is far below a marker's 0.1 mm or 0.01 deg.
  constexpr double kSameValue = 1e-6;
  if (time.size() > 1 && time.back() == time.end()[-2] &&
      std::all_of(t.columns.begin(), t.columns.end(), [](const std::vector<double>& c) {
        return std::abs(c.back() - c.end()[-2]) <= kSameValue;
      })) {
    for (auto& c : t.columns) c.pop_back();
    t.repeated_lines.push_back(line);
    return;
  }
  if (time.size() > 1 && !(time.back() > time[time.size() - 2]))
    fail(field, at_cell(line, time_column, t.names[time_column]),
         "time must be strictly increasing: " + num(time.back()) + " follows " +
             num(time.end()[-2]) + " (line " + std::to_string(t.row_lines.back()) + ")");
  t.row_lines.push_back(line);
}

std::optional<Warning> repeated_rows_warning(const std::string& field, const Table& t) {
  if (t.repeated_lines.empty()) return std::nullopt;
  std::string where;
  for (std::size_t i = 0; i < t.repeated_lines.size() && i < 5; ++i)
    where += (i ? ", " : "") + std::to_string(t.repeated_lines[i]);
  if (t.repeated_lines.size() > 5) where += ", ...";
  return Warning{
      "repeated_rows",
      std::to_string(t.repeated_lines.size()) +
          " data row(s) repeat the row before them (the time exactly, every value to 1e-6) "
          "(line " +
          where + "; OpenSim's RRA and CMC write their last state twice): read once",
      field};
}

void check_rows(const std::string& field, const Table& t, std::size_t min_rows) {
  if (t.row_lines.size() < min_rows)
    throw RequestError("too_few_samples", field,
                       "the file: " + std::to_string(t.row_lines.size()) + " data rows; at least " +
                           std::to_string(min_rows) + " are needed",
                       ErrorKind::kUnprocessable);
}

OpenSimHeader read_opensim_header(const std::string& field, const std::vector<Line>& lines) {
  OpenSimHeader h;
  std::optional<bool> unit_in_words;
  std::size_t i = 0;
  for (; i < lines.size() && trim(lines[i].text) != "endheader"; ++i) {
    const std::string l = trim(lines[i].text);
    h.lines.push_back(l);
    const auto eq = l.find('=');
    if (eq == std::string::npos) {  // free text, e.g. "Units are S.I. units ..."
      // OpenSim 3's IK tool says the unit in words instead of an inDegrees line.
      if (!h.in_degrees && (l == "Angles are in degrees." || l == "Angles are in radians."))
        unit_in_words = l == "Angles are in degrees.";
      continue;
    }
    const std::string key = trim(std::string_view(l).substr(0, eq));
    std::string value = trim(std::string_view(l).substr(eq + 1));
    for (char& ch : value) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (key == "inDegrees") {
      if (value != "yes" && value != "no")
        fail(field, at_line(lines[i].number), "inDegrees must be yes or no, not '" + value + "'");
      h.in_degrees = value == "yes";
    } else if (key == "nRows") {
      h.n_rows =
          static_cast<long>(cell_number(field, value, at_line(lines[i].number) + " (nRows)"));
    }
  }
  if (i == lines.size())
    fail(field, "the file",
         "no 'endheader' line: an OpenSim .mot/.sto file starts with a header that ends with "
         "'endheader'",
         "missing_column");
  if (!h.in_degrees) h.in_degrees = unit_in_words;
  h.endheader_line = lines[i].number;
  for (++i; i < lines.size() && trim(lines[i].text).empty(); ++i) {
  }
  if (i == lines.size())
    fail(field, "the file", "no row of labels after 'endheader'", "missing_column");
  h.label_index = i;
  return h;
}

std::optional<Warning> read_opensim_rows(const std::string& field, const std::vector<Line>& lines,
                                         const OpenSimHeader& h, Table& t, std::size_t time_column,
                                         std::size_t min_rows) {
  t.columns.resize(t.names.size());
  for (std::size_t i = h.label_index + 1; i < lines.size(); ++i)
    if (!trim(lines[i].text).empty())
      add_row(field, t, split_blanks(lines[i].text), lines[i].number, time_column);
  check_rows(field, t, min_rows);
  const auto rows = static_cast<long>(t.row_lines.size() + t.repeated_lines.size());
  if (!h.n_rows || *h.n_rows == rows) return std::nullopt;
  return Warning{"n_rows_mismatch",
                 "the header says nRows=" + std::to_string(*h.n_rows) + " but the file has " +
                     std::to_string(rows) + " data rows: the " + std::to_string(rows) +
                     " rows present were read, as OpenSim 4 reads them (" +
                     (*h.n_rows > rows ? "truncated, or the header written before the last rows "
                                         "were cut?"
                                       : "rows added after the header was written?") +
                     ")",
                 field};
}

}  // namespace og::api::text
