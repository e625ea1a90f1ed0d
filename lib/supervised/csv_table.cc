#include "supervised/csv_table.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "config/loader.h"
#include "core/check.h"
#include "core/text.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;

std::string_view CsvTrim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

void CsvSplit(std::string_view row, std::vector<std::string_view>& fields) {
  fields.clear();
  for (std::size_t start = 0;;) {
    const std::size_t comma = row.find(',', start);
    fields.push_back(CsvTrim(row.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

void CsvReadHeader(const std::vector<std::string_view>& fields, CsvTable& t) {
  for (std::string_view f : fields) {
    if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
    const std::string name(f);
    const std::string where = t.file + ":" + std::to_string(t.header_line);
    if (name.empty())
      throw InputError(where + ": column " + std::to_string(t.header.size() + 1) +
                       " of the header has no name");
    for (const auto& other : t.header)
      if (other == name) throw InputError(where + ": the header names column '" + name + "' twice");
    t.header.push_back(name);
  }
}

}  // namespace

std::string CsvReadBytes(const std::string& file, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw InputError(what + " '" + file + "' does not exist (relative paths are from " +
                     fs::current_path(ec).string() + ")");
  if (!fs::is_regular_file(file, ec))
    throw InputError(what + " '" + file + "' is not a regular file");
  gzFile gz = gzopen(file.c_str(), "rb");
  if (gz == nullptr)
    throw InputError("cannot open " + what + " '" + file + "': " + std::strerror(errno));
  std::string bytes;
  std::vector<char> buffer(1 << 16);
  int n = 0;
  while ((n = gzread(gz, buffer.data(), static_cast<unsigned>(buffer.size()))) > 0)
    bytes.append(buffer.data(), static_cast<std::size_t>(n));
  int status = Z_OK;
  const std::string message = gzerror(gz, &status);
  gzclose(gz);
  if (n < 0 || status != Z_OK)
    throw InputError(file + ": not a valid gzip-compressed file (" + message + ")");
  if (const std::size_t nul = bytes.find('\0'); nul != std::string::npos) {
    const auto line = 1 + std::count(bytes.begin(), bytes.begin() + static_cast<long>(nul), '\n');
    throw InputError(file + ":" + std::to_string(line) +
                     ": not a CSV file (binary content); expected text or gzip-compressed text");
  }
  return bytes;
}

CsvTable CsvRead(const std::string& file, std::string bytes) {
  CsvTable t;
  t.file = file;
  t.bytes = std::make_unique<std::string>(std::move(bytes));
  const std::string_view text = *t.bytes;
  std::vector<std::string_view> fields;
  int line = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view row = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (CsvTrim(row).empty()) continue;
    CsvSplit(row, fields);
    if (t.header.empty()) {
      t.header_line = line;
      CsvReadHeader(fields, t);
      continue;
    }
    if (fields.size() != t.header.size())
      throw InputError(file + ":" + std::to_string(line) + ": " + std::to_string(fields.size()) +
                       " fields, but the header (line " + std::to_string(t.header_line) + ") has " +
                       std::to_string(t.header.size()));
    t.cells.insert(t.cells.end(), fields.begin(), fields.end());
    t.lines.push_back(line);
  }
  if (t.header.empty()) throw InputError(file + ": empty file (no header line)");
  if (t.lines.empty()) throw InputError(file + ": a header but no data rows");
  return t;
}

int CsvColumn(const CsvTable& t, const std::string& name, const std::string& role) {
  for (int c = 0; c < t.Columns(); ++c)
    if (t.header[c] == name) return c;
  std::string msg = t.file + ":" + std::to_string(t.header_line) + ": the header has no column '" +
                    Printable(name) + "' (" + role + ")";
  // A column differing only in case first, else the closest by edit distance.
  const auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  std::string near;
  for (const auto& column : t.header)
    if (near.empty() && lower(column) == lower(name)) near = column;
  if (near.empty()) near = config::ClosestMatch(name, t.header);
  if (!near.empty()) msg += "; did you mean '" + near + "'?";
  throw InputError(msg + " (its columns: " + JoinList(t.header, 12) + ")");
}

double CsvNumber(const CsvTable& t, int row, int col) {
  std::string_view s = t.Cell(row, col);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  const std::string where = t.Where(row) + ", column '" + t.header[col] + "': ";
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    throw InputError(where + "'" + Printable(std::string(t.Cell(row, col))) + "' is not a number");
  if (!std::isfinite(v)) throw InputError(where + "'" + std::string(s) + "' is not finite");
  return v;
}

Eigen::MatrixXd CsvNumericColumns(const CsvTable& t, const std::vector<int>& cols) {
  Eigen::MatrixXd values(t.Rows(), static_cast<Eigen::Index>(cols.size()));
  for (int r = 0; r < t.Rows(); ++r)
    for (std::size_t j = 0; j < cols.size(); ++j)
      values(r, static_cast<Eigen::Index>(j)) = CsvNumber(t, r, cols[j]);
  return values;
}

}  // namespace tadell
