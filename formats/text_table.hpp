#pragma once
// What every text file of the request shares (kinematics CSV and .mot/.sto, force-plate .mot):
// numbered lines, cells, numbers, a table of numeric columns over a strictly increasing time, and
// OpenSim's "endheader" header. Every error is a RequestError on the caller's field whose message
// names the line (1-based, counting every line of the text) and, for a cell, the column.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/types.hpp"
#include "core/csv_table.hpp"

namespace og::api::text {

struct Line {
  int number;  // 1-based
  std::string text;
};

// The text's lines (without '\r'), numbered, and without a leading UTF-8 byte order mark.
std::vector<Line> lines_of(std::string_view text);
using og::trim;                                                  // core/csv_table
std::vector<std::string> split_blanks(const std::string& line);  // tabs or spaces
std::string num(double v);                                       // shortest text that reads back
std::string at_line(int line);
std::string at_cell(int line, std::size_t column, const std::string& name);

[[noreturn]] void fail(const std::string& field, const std::string& where,
                       const std::string& message, const std::string& code = "invalid_value");

// A finite number, or a RequestError naming `where`.
double cell_number(const std::string& field, const std::string& cell, const std::string& where);

// A table of numbers read row by row: as many cells as names, time strictly increasing. A row
// that repeats the one before it (its time exactly, every value to 1e-6: OpenSim's RRA and CMC
// write their last state twice) is dropped and its line kept in repeated_lines; a repeated time
// with other values is an error.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::vector<int> row_lines;
  std::vector<int> repeated_lines;
};
void add_row(const std::string& field, Table& t, const std::vector<std::string>& cells, int line,
             std::size_t time_column);
// The warning "repeated_rows" on `field` naming the dropped rows' lines; nullopt when none were.
std::optional<Warning> repeated_rows_warning(const std::string& field, const Table& t);
// A well-formed file that is too short: 422, as a file without a complete stride.
void check_rows(const std::string& field, const Table& t, std::size_t min_rows);

// An OpenSim .mot/.sto header: lines up to "endheader", then the row of labels.
struct OpenSimHeader {
  std::optional<bool> in_degrees;  // inDegrees=yes/no, when stated
  std::optional<long> n_rows;
  std::vector<std::string> lines;  // before endheader, trimmed
  int endheader_line = 0;
  std::size_t label_index = 0;  // into the lines
};
OpenSimHeader read_opensim_header(const std::string& field, const std::vector<Line>& lines);
// The data rows after the labels, blank lines skipped, checked against the header's nRows (which
// counts the repeated rows: OpenSim counts them too). A count that disagrees is not refused, as
// OpenSim 4 reads such files: the rows present are read, and the warning says both counts.
std::optional<Warning> read_opensim_rows(const std::string& field, const std::vector<Line>& lines,
                                         const OpenSimHeader& h, Table& t, std::size_t time_column,
                                         std::size_t min_rows);

}  // namespace og::api::text
