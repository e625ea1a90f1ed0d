// The tables of an RL run (docs/results.md documents every column): one
// row type per CSV file, on the row model of results/table.h, and `Tables`,
// every table of a unit (one trial) or of a merged run.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "domains/domain.h"
#include "results/table.h"

namespace tadell {

// tasks.csv: the tasks of every trial (docs/method.md, section 6.1).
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

// VectorColumnNames of `spec` as a ColumnNamer.
ColumnNamer DomainColumns(const DomainSpec& spec);

// CsvColumns and WriteCsv (results/table.h) with the columns of domain `spec`.
template <class Row>
std::vector<std::string> CsvColumns(const DomainSpec& spec) {
  return CsvColumns<Row>(DomainColumns(spec));
}
template <class Row>
std::string WriteCsv(const std::vector<Row>& rows, const DomainSpec& spec) {
  return WriteCsv(rows, DomainColumns(spec));
}

// Every table of `parts` merged with MergeRows.
Tables MergeTables(const std::vector<const Tables*>& parts);

// The file and the first non-finite cell of the first table with one
// (FirstNonFiniteCell), or two empty strings.
std::pair<std::string, std::string> FirstNonFiniteCell(const Tables& tables);

}  // namespace tadell
