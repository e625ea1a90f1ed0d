#include "runs/sweep_table.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <set>

#include "core/format.h"
#include "core/text.h"

namespace tadell {

namespace fs = std::filesystem;

namespace {

// The headline names of all rows, in order of first appearance (a sweep
// over `methods` gives points different columns).
std::vector<std::string> NumberNames(const SweepResult& r) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const auto& row : r.rows)
    for (const auto& [name, v] : row.numbers)
      if (seen.insert(name).second) names.push_back(name);
  return names;
}

double NumberOf(const SweepRow& row, const std::string& name) {
  for (const auto& [n, v] : row.numbers)
    if (n == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

bool HasNumber(const SweepRow& row, const std::string& name) {
  return std::any_of(row.numbers.begin(), row.numbers.end(),
                     [&](const auto& nv) { return nv.first == name; });
}

}  // namespace

std::string SweepCsv(const SweepResult& result) {
  const std::vector<std::string> names = NumberNames(result);
  std::string out = "point,label";
  // (Appended piece by piece: GCC 12 warns of a bogus memcpy bound for
  // "," + CsvQuote(...).)
  for (const auto& a : result.plan.axes) {
    out += ',';
    out += CsvQuote(a.name);
  }
  for (const auto& n : names) {
    out += ',';
    out += n;
  }
  out += "\n";
  for (const SweepRow& row : result.rows) {
    out += std::to_string(row.point.index);
    out += ',';
    out += CsvQuote(row.point.label);
    for (const auto& v : row.point.values) {
      out += ',';
      out += CsvQuote(v);
    }
    for (const auto& n : names) {
      out += ",";
      if (HasNumber(row, n)) AppendDouble(out, NumberOf(row, n));
    }
    out += "\n";
  }
  return out;
}

std::string SweepTable(const SweepResult& result) {
  // The text table shows the learning curves' means and the zero-shot
  // rewards; sweep.csv has every headline number.
  std::vector<std::string> names;
  for (const auto& n : NumberNames(result)) {
    const bool shown = (n.size() > 9 && n.compare(n.size() - 9, 9, "_learning") == 0) ||
                       (n.size() > 10 && n.compare(n.size() - 10, 10, "_zero_shot") == 0);
    if (shown) names.push_back(n);
  }
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> header = {"point"};
  for (const auto& a : result.plan.axes) header.push_back(a.name);
  for (const auto& n : names) header.push_back(n);
  table.push_back(header);
  for (const SweepRow& row : result.rows) {
    std::vector<std::string> line = {std::to_string(row.point.index)};
    for (const auto& v : row.point.values) line.push_back(v);
    for (const auto& n : names) line.push_back(HasNumber(row, n) ? FormatFixed(NumberOf(row, n), 4) : "-");
    table.push_back(line);
  }
  std::string out = RightAligned(table);
  out += "\n" + std::to_string(result.rows.size()) +
         " points; per-step rewards, means over tasks and trials (_learning: over iterations "
         "0..N). Every headline number: " +
         (fs::path(result.out_dir) / "sweep.csv").string() + "; one run: tadell report " +
         (fs::path(result.out_dir) / "points" / "<label>").string() + "\n";
  return out;
}

}  // namespace tadell
