#include "csv_table.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace og {
namespace {

std::vector<std::string> split(std::string_view line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// The cell's number (NaN when empty); nullopt when it is not one.
std::optional<double> to_number(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0;
  const char* end = s.data() + s.size();
  const auto [stop, error] = std::from_chars(s.data(), end, v);
  if (error != std::errc() || stop != end) return std::nullopt;
  return v;
}

double number_or_throw(const std::string& s, const std::string& what) {
  const auto v = to_number(s);
  if (!v) throw std::runtime_error("not a number in " + what + ": '" + s + "'");
  return *v;
}

}  // namespace

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

CsvTable parse_csv(std::string_view text) {
  CsvTable t;
  std::size_t pos = 0;
  while (pos < text.size()) {
    auto end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto colon = line.find(':');
      const auto key =
          trim(std::string_view(line).substr(1, colon == std::string::npos ? 0 : colon - 1));
      if (colon != std::string::npos && !key.empty() && key.find(' ') == std::string::npos)
        t.meta[key] = trim(std::string_view(line).substr(colon + 1));
      continue;
    }
    auto row = split(line);
    if (t.columns.empty()) {
      t.columns = std::move(row);
    } else {
      if (row.size() != t.columns.size())
        throw std::runtime_error("row " + std::to_string(t.cells.size() + 1) + " has " +
                                 std::to_string(row.size()) + " cells, expected " +
                                 std::to_string(t.columns.size()));
      t.cells.push_back(std::move(row));
    }
  }
  return t;
}

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return i;
  throw std::runtime_error("missing column '" + name + "'");
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  const auto c = column_index(column);
  std::vector<double> out;
  out.reserve(cells.size());
  for (const auto& row : cells) {
    const auto v = to_number(row[c]);
    out.push_back(v ? *v : number_or_throw(row[c], "column " + column));
  }
  return out;
}

double CsvTable::meta_number(const std::string& key) const {
  const auto it = meta.find(key);
  if (it == meta.end()) throw std::runtime_error("missing header value '" + key + "'");
  return number_or_throw(it->second, "header " + key);
}

}  // namespace og
