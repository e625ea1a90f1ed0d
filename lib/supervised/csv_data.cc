#include "supervised/csv_data.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <set>
#include <string_view>
#include <unordered_map>

#include "config/loader.h"
#include "core/check.h"
#include "core/format.h"
#include "core/text.h"
#include "runs/units.h"
#include "supervised/csv_table.h"

namespace tadell {
namespace {

// The rows of each task, in order of first appearance.
struct CsvTaskRows {
  std::string name;
  std::vector<int> rows;
};

// A task name is kept as written in the results (CSV and JSON, UTF-8): one
// that is not UTF-8 would be rewritten (distinct names could merge), and a
// control character would break the lines of a table.
void CsvCheckTaskName(const CsvTable& t, int r, int task_col, std::string_view name) {
  const std::string text(name);
  const std::string where = t.Where(r) + ", column '" + t.header[task_col] + "': the task name '" +
                            PrintableCut(text) + "' ";
  if (const std::size_t bad = InvalidUtf8At(text); bad != std::string::npos)
    throw InputError(where + "is not UTF-8 (byte " + std::to_string(bad + 1) +
                     "); task names are kept as written in the results, which are UTF-8: "
                     "re-encode the file (e.g. iconv -f latin1 -t utf-8)");
  if (HasControlCharacter(text)) throw InputError(where + "holds a control character");
}

std::vector<CsvTaskRows> CsvGroupTasks(const CsvTable& t, int task_col) {
  std::vector<CsvTaskRows> tasks;
  std::unordered_map<std::string_view, int> index;
  for (int r = 0; r < t.Rows(); ++r) {
    const std::string_view name = t.Cell(r, task_col);
    if (name.empty())
      throw InputError(t.Where(r) + ", column '" + t.header[task_col] + "': no task name");
    CsvCheckTaskName(t, r, task_col, name);
    const auto [it, added] = index.emplace(name, static_cast<int>(tasks.size()));
    if (added) tasks.push_back({std::string(name), {}});
    tasks[it->second].rows.push_back(r);
  }
  return tasks;
}

// A descriptor entry: a task-constant column, an aggregate of one, or `rows`.
enum class CsvStat { kConstant, kMean, kStd, kMin, kMax, kRows };

struct CsvDescriptorEntry {
  CsvStat stat = CsvStat::kConstant;
  std::string column;  // "" for kRows
  std::string name;    // as written (after range expansion)
};

std::vector<CsvDescriptorEntry> CsvParseDescriptor(const std::vector<std::string>& entries,
                                                   const std::string& key) {
  static const std::vector<std::pair<std::string, CsvStat>> kStats = {{"mean", CsvStat::kMean},
                                                                      {"std", CsvStat::kStd},
                                                                      {"min", CsvStat::kMin},
                                                                      {"max", CsvStat::kMax}};
  std::vector<CsvDescriptorEntry> out;
  for (const std::string& entry : entries) {
    const std::size_t open = entry.find('(');
    if (entry == "rows") {
      out.push_back({CsvStat::kRows, "", entry});
    } else if (open == std::string::npos) {
      for (const auto& name : ExpandColumnRanges({entry}, key))
        out.push_back({CsvStat::kConstant, name, name});
    } else {
      const std::string function = entry.substr(0, open);
      const auto stat = std::find_if(kStats.begin(), kStats.end(),
                                     [&](const auto& s) { return s.first == function; });
      if (entry.back() != ')' || stat == kStats.end() || open + 2 >= entry.size())
        throw InputError("'" + key + "' entry '" + Printable(entry) +
                         "' is not a column, mean(c), std(c), min(c), max(c) or rows");
      const std::string arg = entry.substr(open + 1, entry.size() - open - 2);
      for (const auto& name : ExpandColumnRanges({arg}, key))
        out.push_back({stat->second, name, function + "(" + name + ")"});
    }
  }
  return out;
}

// The value of `entry` for `task`: its column's value (checked constant
// over the task's rows) or the aggregate over them.
double CsvDescriptorValue(const CsvTable& t, const Eigen::MatrixXd& values, int value_col,
                          int file_col, const CsvTaskRows& task, const CsvDescriptorEntry& entry,
                          const std::string& task_column) {
  if (entry.stat == CsvStat::kRows) return static_cast<double>(task.rows.size());
  Eigen::VectorXd v(static_cast<Eigen::Index>(task.rows.size()));
  for (std::size_t i = 0; i < task.rows.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = values(task.rows[i], value_col);
  switch (entry.stat) {
    case CsvStat::kMean:
      return v.mean();
    case CsvStat::kStd:
      return std::sqrt((v.array() - v.mean()).square().mean());
    case CsvStat::kMin:
      return v.minCoeff();
    case CsvStat::kMax:
      return v.maxCoeff();
    default:
      break;
  }
  for (Eigen::Index i = 1; i < v.size(); ++i)
    if (v(i) != v(0))
      throw InputError(t.Where(task.rows[static_cast<std::size_t>(i)]) + ", column '" +
                       t.header[file_col] + "': " + FormatDouble(v(i)) + ", but " +
                       FormatDouble(v(0)) + " at line " + std::to_string(t.lines[task.rows[0]]) +
                       " for task " + task_column + " = '" + PrintableCut(task.name) +
                       "'; a descriptor column must be constant within every task (mean(" +
                       entry.column + ") is its task mean)");
  return v(0);
}

// One row per task of the descriptor file's `columns`, keyed by `key`.
Eigen::MatrixXd CsvTaskLevelDescriptors(const CsvTable& d, const std::string& key,
                                        const std::vector<std::string>& columns,
                                        const CsvTable& data,
                                        const std::vector<CsvTaskRows>& tasks) {
  const int key_col = CsvColumn(d, key, "the task key, named as the data's task column");
  std::vector<int> cols;
  for (const auto& name : columns) cols.push_back(CsvColumn(d, name, "a descriptor column"));
  const Eigen::MatrixXd values = CsvNumericColumns(d, cols);  // every row, used or not
  std::unordered_map<std::string_view, int> row_of;
  for (int r = 0; r < d.Rows(); ++r) {
    const auto [it, added] = row_of.emplace(d.Cell(r, key_col), r);
    if (!added)
      throw InputError(d.Where(r) + ": a second row for task " + key + " = '" +
                       PrintableCut(std::string(d.Cell(r, key_col))) + "' (the first is line " +
                       std::to_string(d.lines[it->second]) + ")");
  }
  Eigen::MatrixXd out(static_cast<Eigen::Index>(tasks.size()),
                      static_cast<Eigen::Index>(cols.size()));
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const auto it = row_of.find(tasks[i].name);
    if (it == row_of.end())
      throw InputError(d.file + ": no row for task " + key + " = '" + PrintableCut(tasks[i].name) +
                       "' (of " + data.Where(tasks[i].rows[0]) + ")");
    out.row(static_cast<Eigen::Index>(i)) = values.row(it->second);
  }
  return out;
}

// The task's targets, and for classification the check for both classes.
void CsvCheckTask(const CsvTable& t, const CsvTaskRows& task, const Eigen::VectorXd& y,
                  const CsvDataOptions& o) {
  const std::string name = "task " + o.task + " = '" + PrintableCut(task.name) + "'";
  if (static_cast<int>(task.rows.size()) < o.min_samples)
    throw InputError(t.file + ": " + name + " (first at line " +
                     std::to_string(t.lines[task.rows[0]]) + ") has " +
                     std::to_string(task.rows.size()) + (task.rows.size() == 1 ? " row" : " rows") +
                     ", fewer than min_samples = " + std::to_string(o.min_samples));
  if (o.problem == Problem::kClassification && (y.array() == y(0)).all())
    throw InputError(t.file + ": " + name + " (first at line " +
                     std::to_string(t.lines[task.rows[0]]) + ") has only label " +
                     FormatDouble(y(0)) + " in column '" + o.target + "' (" +
                     std::to_string(task.rows.size()) +
                     " rows); classification needs both classes in every task");
}

void CsvCheckLabels(const CsvTable& t, const Eigen::MatrixXd& values, int value_col, int file_col) {
  for (int r = 0; r < t.Rows(); ++r) {
    const double v = values(r, value_col);
    if (v != 0.0 && v != 1.0)
      throw InputError(t.Where(r) + ", column '" + t.header[file_col] + "': " + FormatDouble(v) +
                       "; a classification target must be 0 or 1");
  }
}

// The columns of the data file the options name, and where their numbers
// are in the value matrix.
struct CsvLayout {
  int task = -1, target = -1;
  std::vector<int> features;     // file columns
  std::vector<int> descriptors;  // file columns, -1 for `rows`
  std::vector<int> numeric;      // the file columns parsed as numbers
  std::vector<int> value_col;    // file column -> its column in the value matrix, or -1
};

CsvLayout CsvLocate(const CsvTable& t, const CsvDataOptions& o,
                    const std::vector<std::string>& features,
                    const std::vector<CsvDescriptorEntry>& entries) {
  CsvLayout l;
  l.value_col.assign(static_cast<std::size_t>(t.Columns()), -1);
  const auto numeric = [&](int col) {
    if (l.value_col[col] < 0) {
      l.value_col[col] = static_cast<int>(l.numeric.size());
      l.numeric.push_back(col);
    }
    return col;
  };
  l.task = CsvColumn(t, o.task, "the task column");
  for (const auto& f : features) l.features.push_back(numeric(CsvColumn(t, f, "a feature")));
  l.target = numeric(CsvColumn(t, o.target, "the target"));
  for (const auto& e : entries)
    l.descriptors.push_back(
        e.stat == CsvStat::kRows
            ? -1
            : numeric(CsvColumn(t, e.column, "descriptor entry '" + e.name + "'")));
  return l;
}

// The largest magnitude of a target or a feature: the base fits sum squares
// and products of these over a task's rows (X'X, X'y), which overflow to
// inf from about 1e154 and long before that lose every digit of the smaller
// columns, whenever the features are used as written (preprocess.features:
// none; the standardising itself is exact at any scale, but a descriptor
// aggregate of such a column is not).
constexpr double kCsvMaxMagnitude = 1e100;

void CsvCheckMagnitudes(const CsvTable& t, const Eigen::MatrixXd& values, const CsvLayout& l) {
  std::vector<int> cols = {l.target};
  cols.insert(cols.end(), l.features.begin(), l.features.end());
  // Descriptor columns too: standardising them squares their deviations.
  for (int c : l.descriptors)
    if (c >= 0) cols.push_back(c);
  for (int r = 0; r < t.Rows(); ++r)
    for (int col : cols) {
      const double v = values(r, l.value_col[col]);
      if (std::abs(v) > kCsvMaxMagnitude)
        throw InputError(t.Where(r) + ", column '" + Printable(t.header[col]) +
                         "': " + FormatDouble(v) +
                         " is beyond +-1e100, where the fits' sums of squares "
                         "overflow; rescale the column");
    }
}

SupervisedTask CsvBuildTask(const CsvTable& t, const Eigen::MatrixXd& values, const CsvLayout& l,
                            const CsvTaskRows& rows, const std::vector<CsvDescriptorEntry>& entries,
                            const CsvDataOptions& o) {
  SupervisedTask task;
  task.name = rows.name;
  const auto n = static_cast<Eigen::Index>(rows.rows.size());
  const auto d = static_cast<Eigen::Index>(l.features.size());
  task.x.resize(n, d + 1);
  task.y.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int r = rows.rows[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < d; ++j) task.x(i, j) = values(r, l.value_col[l.features[j]]);
    task.x(i, d) = 1.0;
    task.y(i) = values(r, l.value_col[l.target]);
  }
  CsvCheckTask(t, rows, task.y, o);
  task.descriptor.resize(static_cast<Eigen::Index>(entries.size()));
  for (std::size_t e = 0; e < entries.size(); ++e) {
    const int col = l.descriptors[e];
    task.descriptor(static_cast<Eigen::Index>(e)) = CsvDescriptorValue(
        t, values, col < 0 ? -1 : l.value_col[col], col, rows, entries[e], o.task);
  }
  return task;
}

}  // namespace

SupervisedData LoadCsvData(const CsvDataOptions& o) {
  if (std::string error; !o.IsValid("data", &error)) throw InputError(error);
  const std::vector<std::string> features = ExpandColumnRanges(o.features, "data.features");
  const std::vector<CsvDescriptorEntry> entries =
      CsvParseDescriptor(o.descriptor, "data.descriptor");
  const std::vector<std::string> task_columns =
      ExpandColumnRanges(o.descriptor_columns, "data.descriptor_columns");
  const CsvTable t = CsvRead(o.file, CsvReadBytes(o.file, "data file"));
  const CsvLayout layout = CsvLocate(t, o, features, entries);
  const Eigen::MatrixXd values = CsvNumericColumns(t, layout.numeric);
  CsvCheckMagnitudes(t, values, layout);
  if (o.problem == Problem::kClassification)
    CsvCheckLabels(t, values, layout.value_col[layout.target], layout.target);
  const std::vector<CsvTaskRows> groups = CsvGroupTasks(t, layout.task);

  SupervisedData data;
  data.problem = o.problem;
  data.source = o.file;
  data.feature_names = features;
  for (const auto& e : entries) data.descriptor_names.push_back(e.name);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    data.tasks.push_back(CsvBuildTask(t, values, layout, groups[i], entries, o));
    data.tasks.back().id = static_cast<int>(i);
  }
  std::string hashed = *t.bytes;
  if (!o.descriptor_file.empty()) {
    const CsvTable d =
        CsvRead(o.descriptor_file, CsvReadBytes(o.descriptor_file, "descriptor file"));
    const Eigen::MatrixXd task_level = CsvTaskLevelDescriptors(d, o.task, task_columns, t, groups);
    for (Eigen::Index i = 0; i < task_level.rows(); ++i)
      for (Eigen::Index j = 0; j < task_level.cols(); ++j)
        if (std::abs(task_level(i, j)) > kCsvMaxMagnitude)
          throw InputError(o.descriptor_file + ": task '" +
                           Printable(groups[static_cast<std::size_t>(i)].name) + "', column '" +
                           Printable(task_columns[static_cast<std::size_t>(j)]) + "': " +
                           FormatDouble(task_level(i, j)) +
                           " is beyond +-1e100, where the descriptor standardising's sums of "
                           "squares overflow; rescale the column");
    for (std::size_t i = 0; i < groups.size(); ++i) {
      Eigen::VectorXd& m = data.tasks[i].descriptor;
      m.conservativeResize(m.size() + task_level.cols());
      m.tail(task_level.cols()) = task_level.row(static_cast<Eigen::Index>(i)).transpose();
    }
    data.descriptor_names.insert(data.descriptor_names.end(), task_columns.begin(),
                                 task_columns.end());
    hashed += *d.bytes;
  }
  data.source_hash = ConfigHash(hashed);  // FNV-1a 64, hex (runs/units.h)
  return data;
}

std::vector<std::string> ExpandColumnRanges(const std::vector<std::string>& names,
                                            const std::string& key) {
  // The index where the trailing digits of s start.
  const auto digits_at = [](const std::string& s) {
    std::size_t i = s.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(s[i - 1]))) --i;
    return i;
  };
  std::vector<std::string> out;
  for (const std::string& name : names) {
    const std::size_t dots = name.find("..");
    if (dots == std::string::npos) {
      out.push_back(name);
      continue;
    }
    const std::string a = name.substr(0, dots), b = name.substr(dots + 2);
    const std::size_t ia = digits_at(a), ib = digits_at(b);
    const bool shaped = ia < a.size() && ib < b.size() && a.size() - ia <= 9 &&
                        b.size() - ib <= 9 && a.substr(0, ia) == b.substr(0, ib);
    const long lo = shaped ? std::stol(a.substr(ia)) : 0,
               hi = shaped ? std::stol(b.substr(ib)) : -1;
    if (!shaped || lo > hi || hi - lo >= 100000)
      throw InputError("'" + key + "' entry '" + Printable(name) +
                       "' is not a range like x1..x21 (one prefix, then whole numbers from <= to)");
    // x01..x12 keeps the width of its first number.
    const std::size_t width = a[ia] == '0' ? a.size() - ia : 0;
    for (long i = lo; i <= hi; ++i) {
      std::string number = std::to_string(i);
      if (number.size() < width) number.insert(0, width - number.size(), '0');
      out.push_back(a.substr(0, ia) + number);
    }
  }
  return out;
}

bool CsvDataOptions::IsValid(const std::string& prefix, std::string* error) const {
  const auto key = [&](const char* k) { return config::internal::Join(prefix, k); };
  const auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (file.empty()) return fail("'" + key("file") + "' is required (the data file)");
  if (task.empty()) return fail("'" + key("task") + "' is required (the task column)");
  if (target.empty()) return fail("'" + key("target") + "' is required (the target column)");
  if (descriptor_file.empty() != descriptor_columns.empty())
    return fail("'" + key("descriptor_file") + "' and '" + key("descriptor_columns") +
                "' go together: give both or neither");
  try {
    const std::vector<std::string> names = ExpandColumnRanges(features, key("features"));
    if (names.empty()) return fail("'" + key("features") + "' names no column");
    std::set<std::string> seen;
    for (const auto& name : names) {
      if (!seen.insert(name).second)
        return fail("'" + key("features") + "' names column '" + name + "' twice");
      if (name == target || name == task)
        return fail("'" + key("features") + "' holds '" + name + "', the " +
                    (name == target ? "target" : "task") + " column");
    }
    std::vector<std::string> descriptors;
    for (const auto& e : CsvParseDescriptor(descriptor, key("descriptor")))
      descriptors.push_back(e.name);
    for (const auto& name : ExpandColumnRanges(descriptor_columns, key("descriptor_columns")))
      descriptors.push_back(name);
    if (descriptors.empty())
      return fail("'" + key("descriptor") + "' and '" + key("descriptor_columns") +
                  "' give no descriptor entry (the task descriptor needs at least one)");
    seen.clear();
    for (const auto& name : descriptors)
      if (!seen.insert(name).second)
        return fail("the descriptor entry '" + name + "' appears twice in '" + key("descriptor") +
                    "' and '" + key("descriptor_columns") + "'");
  } catch (const InputError& e) {
    return fail(e.what());
  }
  return true;
}

}  // namespace tadell
