#pragma once
// A small reader for the project's own CSV data files: '# key: value' header lines, one row of
// column names, then numeric rows (an empty cell is NaN).
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace og {

struct CsvTable {
  std::map<std::string, std::string> meta;  // from '# key: value' lines
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> cells;  // row-major, as text

  // Throws std::runtime_error naming the column when it is missing.
  std::size_t column_index(const std::string& name) const;
  std::vector<double> numbers(const std::string& column) const;
  double meta_number(const std::string& key) const;
};

CsvTable parse_csv(std::string_view text);
// The text without its leading and trailing blanks (spaces, tabs, '\r'); the file readers in
// formats/ use it too.
std::string trim(std::string_view s);

}  // namespace og
