// A CSV file as text cells, for the supervised data sources (csv_data.h):
// read plain or gzip-compressed, split on commas (no quoting), every row
// checked to have the header's number of fields, and numbers parsed with
// messages that name the file, line and column.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace tadell {

// A CSV file split into cells (text views into its bytes), with the file
// line of every row for messages. Blank lines are skipped.
struct CsvTable {
  std::string file;
  std::unique_ptr<std::string> bytes;  // on the heap: the cells point into it
  std::vector<std::string> header;
  int header_line = 0;
  std::vector<std::string_view> cells;  // row-major, header.size() per row
  std::vector<int> lines;               // the file line of each row

  int Rows() const { return static_cast<int>(lines.size()); }
  int Columns() const { return static_cast<int>(header.size()); }
  std::string_view Cell(int row, int col) const {
    return cells[static_cast<std::size_t>(row) * header.size() + static_cast<std::size_t>(col)];
  }
  // "file:line" of a data row.
  std::string Where(int row) const { return file + ":" + std::to_string(lines[row]); }
};

// The decompressed bytes of `file` (zlib's gzread reads gzip-compressed and
// plain files alike); `what` names the file in messages ("data file").
// Throws InputError when it is missing, not valid gzip, or binary.
std::string CsvReadBytes(const std::string& file, const std::string& what);

// `bytes` (the text of `file`) as a table: the first non-blank line is the
// header, blank lines are skipped, fields are trimmed of spaces. Throws
// InputError naming file and line for an empty file, a header without rows,
// an unnamed or repeated column name, or a row with the wrong number of fields.
CsvTable CsvRead(const std::string& file, std::string bytes);

// The index of column `name`; throws InputError naming the file, its
// header line, `role` ("the target"), the closest column and the columns.
int CsvColumn(const CsvTable& t, const std::string& name, const std::string& role);

// The finite number in row `row`, column `col`; throws InputError naming
// file:line and the column otherwise.
double CsvNumber(const CsvTable& t, int row, int col);

// The numbers of columns `cols` for every row (rows x cols), checked in
// file order so the first bad value is the one reported.
Eigen::MatrixXd CsvNumericColumns(const CsvTable& t, const std::vector<int>& cols);

}  // namespace tadell
