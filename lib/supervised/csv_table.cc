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
#include "core/files.h"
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
    if (const std::size_t bad = InvalidUtf8At(name); bad != std::string::npos)
      throw InputError(where + ": column " + std::to_string(t.header.size() + 1) +
                       " of the header, '" + PrintableCut(name) + "', is not UTF-8 (byte " +
                       std::to_string(bad + 1) + "); re-encode the file as UTF-8");
    for (const auto& other : t.header)
      if (other == name)
        throw InputError(where + ": the header names column '" + PrintableCut(name) + "' twice");
    t.header.push_back(name);
  }
}

// A gzip stream starts with the magic bytes 1f 8b (RFC 1952).
bool CsvIsGzip(const std::string& raw) {
  return raw.size() >= 2 && static_cast<unsigned char>(raw[0]) == 0x1f &&
         static_cast<unsigned char>(raw[1]) == 0x8b;
}

// The bytes of the one gzip stream that `raw` (the content of `file`) holds.
// Anything after the end of that stream (a second gzip member, or bytes
// appended) is refused rather than read or ignored: `gzip -dc` would read a
// second member, other tools stop at the first, so such a file means
// different data to different readers.
std::string CsvGunzip(const std::string& file, const std::string& raw) {
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK)
    throw InputError(file + ": cannot start the gzip decompression");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data()));
  std::string out;
  std::vector<char> buffer(1 << 16);
  int status = Z_OK;
  std::size_t fed = 0;  // bytes of `raw` handed to zlib so far
  while (status == Z_OK) {
    if (z.avail_in == 0 && fed < raw.size()) {
      const std::size_t chunk = std::min<std::size_t>(raw.size() - fed, 1u << 30);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data() + fed));
      z.avail_in = static_cast<uInt>(chunk);
      fed += chunk;
    }
    z.next_out = reinterpret_cast<Bytef*>(buffer.data());
    z.avail_out = static_cast<uInt>(buffer.size());
    status = inflate(&z, Z_NO_FLUSH);
    out.append(buffer.data(), buffer.size() - z.avail_out);
    if (status == Z_BUF_ERROR && z.avail_in == 0 && fed == raw.size()) break;  // truncated
    if (status == Z_BUF_ERROR) status = Z_OK;  // no progress this round: feed more
  }
  const std::string message = z.msg != nullptr ? z.msg : "";
  const std::size_t end = fed - z.avail_in;  // the offset after the stream
  inflateEnd(&z);
  if (status != Z_STREAM_END)
    throw InputError(
        file + ": not a valid gzip-compressed file (" +
        (message.empty() ? std::string("it ends before its gzip stream does") : message) + ")");
  if (end < raw.size())
    throw InputError(file + ": " + std::to_string(raw.size() - end) +
                     " bytes after the end of its gzip stream (at byte " + std::to_string(end) +
                     " of " + std::to_string(raw.size()) + ": " +
                     (CsvIsGzip(raw.substr(end, 2)) ? "a second gzip member" : "appended data") +
                     "); tadell reads one stream: recompress the whole file (gzip -dc " + file +
                     " | gzip > new.csv.gz)");
  return out;
}

}  // namespace

std::string CsvReadBytes(const std::string& file, const std::string& what) {
  std::error_code ec;
  if (!fs::exists(file, ec))
    throw InputError(what + " '" + file + "' does not exist (relative paths are from " +
                     fs::current_path(ec).string() + ")");
  if (!fs::is_regular_file(file, ec))
    throw InputError(what + " '" + file + "' is not a regular file");
  std::string raw;
  try {
    raw = ReadFile(file);
  } catch (const std::exception& e) {
    throw InputError("cannot read " + what + " '" + file + "': " + e.what());
  }
  std::string bytes = CsvIsGzip(raw) ? CsvGunzip(file, raw) : std::move(raw);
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
  // CR-only (classic Mac) line endings would make the file one line.
  for (std::size_t i = text.find('\r'); i != std::string_view::npos; i = text.find('\r', i + 1))
    if (i + 1 < text.size() && text[i + 1] != '\n')
      throw InputError(file + ":" +
                       std::to_string(1 + std::count(text.begin(), text.begin() + i, '\n')) +
                       ": a line ends in a carriage return alone (CR-only line endings); "
                       "convert the file to LF line endings");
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
  if (!near.empty()) msg += "; did you mean '" + PrintableCut(near) + "'?";
  std::vector<std::string> shown;
  for (const auto& column : t.header) shown.push_back(PrintableCut(column));
  if (!t.header.empty() && t.header.front().rfind("\xef\xbb\xbf", 0) == 0)
    msg += "; the file starts with a UTF-8 byte-order mark (\\ufeff): save it without one";
  throw InputError(msg + " (its columns: " + JoinList(shown, 12) + ")");
}

double CsvNumber(const CsvTable& t, int row, int col) {
  std::string_view s = t.Cell(row, col);
  // One sign: a leading '+' is dropped for from_chars, which reads only '-',
  // but not before another sign ("+-1" is no number).
  if (s.size() > 1 && s.front() == '+' && s[1] != '-' && s[1] != '+') s.remove_prefix(1);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  const std::string where = t.Where(row) + ", column '" + Printable(t.header[col]) + "': ";
  const std::string shown = "'" + PrintableCut(std::string(t.Cell(row, col))) + "'";
  if (!s.empty() && ec == std::errc::result_out_of_range && end == s.data() + s.size())
    throw InputError(where + shown + " is outside the range of a double");
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    throw InputError(where + shown + " is not a number");
  if (!std::isfinite(v)) throw InputError(where + shown + " is not finite");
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
