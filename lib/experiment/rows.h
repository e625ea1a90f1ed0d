// The row model of a run's tables (docs/results.md documents every column).
//
// Every CSV file of a run is a table of one row type below. Each row type
// lists its columns once, in file order, in a static `Visit(row, v)` (the
// pattern of the config options' Visit): `v(name, field)` per column, with
// fields of four kinds, int, std::string, double and std::vector<double>
// (a vector column expands to one CSV column per entry, named by
// `VectorColumnNames`). From that one list come
//   * the CSV writer (`WriteCsv`): ints as decimal, doubles as the shortest
//     text that reads back exactly (core/format.h), nan / inf / -inf spelled
//     out;
//   * the unit codec (`TableToJson` / `TableFromJson`): a table as
//     {"columns": [...], "rows": [[...], ...]}, doubles as JSON numbers and
//     non-finite doubles in the one encoding of core/json_number.h;
//   * the merge of units (`MergeTables`): rows of every unit, grouped by the
//     row type's `GroupBy` columns in first-seen order, then by unit, which
//     is the order a single in-memory run would have written them.
#pragma once

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/format.h"
#include "core/json_number.h"
#include "domains/domain.h"

namespace tadell {

// tasks.csv: the tasks of every trial (SPEC section 5, step 1).
struct TaskRow {
  static constexpr const char* kFile = "tasks.csv";
  int trial = 0;
  std::string split;  // train | tune | test
  int task = 0;
  std::vector<double> params;  // one column per task parameter, named by the domain
  std::vector<double> x0;      // the task's start state, columns x0_<state>

  static std::vector<std::string> GroupBy() { return {}; }
  template <class Row, class V>
  static void Visit(Row& r, V& v) {
    v("trial", r.trial);
    v("split", r.split);
    v("task", r.task);
    v("params", r.params);
    v("x0", r.x0);
  }
};

// sessions.csv: the lifelong stream (step 3), one row per presentation.
struct SessionRow {
  static constexpr const char* kFile = "sessions.csv";
  int trial = 0;
  int presentation = 0;
  int task = 0;
  int visit = 0;            // 0 on the task's first presentation
  double reward_first = 0;  // mean per-step reward of the session's first batch
  double reward_last = 0;   // ... and of its last batch

  static std::vector<std::string> GroupBy() { return {}; }
  template <class Row, class V>
  static void Visit(Row& r, V& v) {
    v("trial", r.trial);
    v("presentation", r.presentation);
    v("task", r.task);
    v("visit", r.visit);
    v("reward_first", r.reward_first);
    v("reward_last", r.reward_last);
  }
};

// curves.csv: learning curves (step 4, phase learning) and warm starts
// (step 6, phase warm_start), long format.
struct CurveRow {
  static constexpr const char* kFile = "curves.csv";
  std::string phase;
  std::string method;
  int trial = 0;
  int task = 0;
  int iteration = 0;
  double reward = 0;  // mean per-step reward of the iteration's fresh episodes

  static std::vector<std::string> GroupBy() { return {"phase", "method"}; }
  template <class Row, class V>
  static void Visit(Row& r, V& v) {
    v("phase", r.phase);
    v("method", r.method);
    v("trial", r.trial);
    v("task", r.task);
    v("iteration", r.iteration);
    v("reward", r.reward);
  }
};

// zero_shot.csv: the reward of a method's zero-shot policy on a test task,
// its jumpstart over theta_init (step 5) and the spectral radius of its
// closed loop on the task's sampled linearisation (control/stability.h).
struct ZeroShotRow {
  static constexpr const char* kFile = "zero_shot.csv";
  int trial = 0;
  int task = 0;
  std::string method;
  double reward = 0;
  double jumpstart = 0;
  double spectral_radius = 0;  // last, so the older columns keep their positions

  static std::vector<std::string> GroupBy() { return {"method"}; }
  template <class Row, class V>
  static void Visit(Row& r, V& v) {
    v("trial", r.trial);
    v("task", r.task);
    v("method", r.method);
    v("reward", r.reward);
    v("jumpstart", r.jumpstart);
    v("spectral_radius", r.spectral_radius);
  }
};

// runtime.csv: the runtime study (step 7, Figure 2).
struct RuntimeRow {
  static constexpr const char* kFile = "runtime.csv";
  std::string method;
  int n_tasks = 0;
  int trial = 0;
  double seconds_total = 0;
  double seconds_per_task = 0;

  static std::vector<std::string> GroupBy() { return {}; }
  template <class Row, class V>
  static void Visit(Row& r, V& v) {
    v("method", r.method);
    v("n_tasks", r.n_tasks);
    v("trial", r.trial);
    v("seconds_total", r.seconds_total);
    v("seconds_per_task", r.seconds_per_task);
  }
};

// studies.csv (appendix studies, step 8): the zero-shot reward of `method`
// on a test task in one variant of a study.
struct StudyRow {
  static constexpr const char* kFile = "studies.csv";
  std::string study;    // feature_subsets | train_tasks
  std::string variant;  // e.g. "m+k" or "20"
  std::string method;
  int trial = 0;
  int task = 0;
  double reward = 0;
  double jumpstart = 0;

  static std::vector<std::string> GroupBy() { return {"study", "variant", "method"}; }
  template <class Row, class V>
  static void Visit(Row& r, V& v) {
    v("study", r.study);
    v("variant", r.variant);
    v("method", r.method);
    v("trial", r.trial);
    v("task", r.task);
    v("reward", r.reward);
    v("jumpstart", r.jumpstart);
  }
};

// policies.csv (Figure 7): one learned policy, with the spectral radius of
// its closed loop on its task's sampled linearisation (control/stability.h).
struct PolicyRow {
  static constexpr const char* kFile = "policies.csv";
  int trial = 0;
  std::string split;  // train | test
  int task = 0;
  std::string method;          // alpha (PG after the sessions), a learner, or lqr
  std::vector<double> theta;   // columns theta_<action>_<state> (action-major, theta's layout)
  double spectral_radius = 0;  // last, so the older columns keep their positions

  static std::vector<std::string> GroupBy() { return {"split", "method"}; }
  template <class Row, class V>
  static void Visit(Row& r, V& v) {
    v("trial", r.trial);
    v("split", r.split);
    v("task", r.task);
    v("method", r.method);
    v("theta", r.theta);
    v("spectral_radius", r.spectral_radius);
  }
};

// Every table of a unit (one trial) or of a merged run, in the order the
// tables are listed in docs/results.md.
struct Tables {
  std::vector<TaskRow> tasks;
  std::vector<SessionRow> sessions;
  std::vector<CurveRow> curves;        // learning rows, then warm-start rows
  std::vector<ZeroShotRow> zero_shot;  // method-major, then trial, then task
  std::vector<RuntimeRow> runtime;
  std::vector<StudyRow> studies;
  std::vector<PolicyRow> policies;

  // f(rows) for every table, in the order above.
  template <class Self, class F>
  static void ForEach(Self& t, F&& f) {
    f(t.tasks);
    f(t.sessions);
    f(t.curves);
    f(t.zero_shot);
    f(t.runtime);
    f(t.studies);
    f(t.policies);
  }
};

// The CSV column names of a vector column of the domain `spec`:
//   params -> the task parameters' names, x0 -> x0_<state>,
//   theta  -> theta_<action>_<state> (action-major).
std::vector<std::string> VectorColumnNames(const std::string& column, const DomainSpec& spec);

// The CSV header's column names of row type Row for domain `spec`.
template <class Row>
std::vector<std::string> CsvColumns(const DomainSpec& spec) {
  std::vector<std::string> names;
  Row row;
  auto visit = [&](const char* name, const auto& field) {
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::vector<double>>) {
      for (auto& n : VectorColumnNames(name, spec)) names.push_back(std::move(n));
    } else {
      names.emplace_back(name);
    }
  };
  Row::Visit(std::as_const(row), visit);
  return names;
}

// A whole CSV file: the header, then one line per row.
template <class Row>
std::string WriteCsv(const std::vector<Row>& rows, const DomainSpec& spec) {
  std::string out;
  for (const auto& name : CsvColumns<Row>(spec)) out += (out.empty() ? "" : ",") + name;
  out += "\n";
  for (const Row& row : rows) {
    bool first = true;
    auto cell = [&](const char*, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      auto sep = [&] {
        if (!first) out += ',';
        first = false;
      };
      if constexpr (std::is_same_v<T, int>) {
        sep();
        out += std::to_string(field);
      } else if constexpr (std::is_same_v<T, double>) {
        sep();
        AppendDouble(out, field);
      } else if constexpr (std::is_same_v<T, std::string>) {
        sep();
        out += field;
      } else {
        static_assert(std::is_same_v<T, std::vector<double>>,
                      "a row column is int, double, string or vector");
        for (double x : field) {
          sep();
          AppendDouble(out, x);
        }
      }
    };
    Row::Visit(row, cell);
    out += "\n";
  }
  return out;
}

// The column names of Row as stored in a unit (vector columns unexpanded).
template <class Row>
std::vector<std::string> UnitColumns() {
  std::vector<std::string> names;
  Row row;
  auto visit = [&](const char* name, const auto&) { names.emplace_back(name); };
  Row::Visit(std::as_const(row), visit);
  return names;
}

// A table as stored in a unit: {"columns": [...], "rows": [[...], ...]}.
template <class Row>
nlohmann::json TableToJson(const std::vector<Row>& rows) {
  nlohmann::json out_rows = nlohmann::json::array();
  for (const Row& row : rows) {
    nlohmann::json cells = nlohmann::json::array();
    auto cell = [&](const char*, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, double>) {
        cells.push_back(JsonNumber(field));
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        nlohmann::json a = nlohmann::json::array();
        for (double x : field) a.push_back(JsonNumber(x));
        cells.push_back(std::move(a));
      } else {
        cells.push_back(field);
      }
    };
    Row::Visit(row, cell);
    out_rows.push_back(std::move(cells));
  }
  return {{"columns", UnitColumns<Row>()}, {"rows", std::move(out_rows)}};
}

// The inverse of TableToJson; throws std::runtime_error when the columns are
// not Row's (a unit of another format) or a cell has the wrong type.
template <class Row>
std::vector<Row> TableFromJson(const nlohmann::json& j) {
  const std::vector<std::string> columns = UnitColumns<Row>();
  if (j.at("columns").get<std::vector<std::string>>() != columns)
    throw std::runtime_error(std::string("the columns of ") + Row::kFile +
                             " differ from this version's");
  std::vector<Row> rows;
  for (const auto& cells : j.at("rows")) {
    if (cells.size() != columns.size())
      throw std::runtime_error(std::string("a row of ") + Row::kFile +
                               " has the wrong number of cells");
    Row row;
    std::size_t i = 0;
    auto cell = [&](const char*, auto& field) {
      using T = std::decay_t<decltype(field)>;
      const nlohmann::json& c = cells[i++];
      if constexpr (std::is_same_v<T, double>) {
        field = NumberFromJson(c);
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        field.clear();
        for (const auto& x : c) field.push_back(NumberFromJson(x));
      } else {
        field = c.get<T>();
      }
    };
    Row::Visit(row, cell);
    rows.push_back(std::move(row));
  }
  return rows;
}

// The GroupBy key of a row: its group columns' values (string columns)
// joined by newlines.
template <class Row>
std::string GroupKey(const Row& row, const std::vector<std::string>& group) {
  std::string key;
  auto visit = [&](const char* name, const auto& field) {
    if constexpr (std::is_same_v<std::decay_t<decltype(field)>, std::string>) {
      if (std::find(group.begin(), group.end(), name) != group.end()) key += field + "\n";
    }
  };
  Row::Visit(row, visit);
  return key;
}

// The rows of every part (units in trial order), grouped by GroupKey in
// first-seen order, then by part: the order one in-memory run writes.
template <class Row>
std::vector<Row> MergeRows(const std::vector<const std::vector<Row>*>& parts) {
  const std::vector<std::string> group = Row::GroupBy();
  std::map<std::string, std::size_t> rank;  // key -> first-seen position
  std::vector<std::pair<std::size_t, const Row*>> keyed;
  for (const auto* rows : parts)
    for (const Row& row : *rows) {
      const std::size_t k = rank.emplace(GroupKey(row, group), rank.size()).first->second;
      keyed.emplace_back(k, &row);
    }
  std::stable_sort(keyed.begin(), keyed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Row> out;
  out.reserve(keyed.size());
  for (const auto& [k, row] : keyed) out.push_back(*row);
  return out;
}

// Every table of `parts` merged with MergeRows.
Tables MergeTables(const std::vector<const Tables*>& parts);

// Finite or flagged (docs/results.md, "Finite results"): every number of
// every table must be finite. The first non-finite cell of `rows`, as
// "data row <i> (<its int and string columns>): <column> is nan", or "".
template <class Row>
std::string FirstNonFiniteCell(const std::vector<Row>& rows) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::string bad;
    auto find = [&bad](const char* name, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      if (!bad.empty()) return;
      if constexpr (std::is_same_v<T, double>) {
        if (!std::isfinite(field)) bad = std::string(name) + " is " + FormatDouble(field);
      } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        for (std::size_t j = 0; j < field.size() && bad.empty(); ++j)
          if (!std::isfinite(field[j]))
            bad =
                std::string(name) + " entry " + std::to_string(j) + " is " + FormatDouble(field[j]);
      }
    };
    Row::Visit(rows[i], find);
    if (bad.empty()) continue;
    std::string key;
    auto describe = [&key](const char* name, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, int>) {
        key += (key.empty() ? "" : ", ") + std::string(name) + " " + std::to_string(field);
      } else if constexpr (std::is_same_v<T, std::string>) {
        key += (key.empty() ? "" : ", ") + std::string(name) + " " + field;
      }
    };
    Row::Visit(rows[i], describe);
    return "data row " + std::to_string(i + 1) + " (" + key + "): " + bad;
  }
  return "";
}

// The file and the first non-finite cell of the first table with one
// (FirstNonFiniteCell), or two empty strings.
std::pair<std::string, std::string> FirstNonFiniteCell(const Tables& tables);

}  // namespace tadell
