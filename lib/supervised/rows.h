// The table of a supervised run (docs/results.md, "supervised.csv"): one
// score per (experiment, trial, split, task, method, n, training tasks seen,
// metric), long format, on the row model of results/table.h.
#pragma once

#include <string>
#include <vector>

#include "results/table.h"

namespace tadell {

struct SupervisedRow {
  static constexpr const char* kFile = "supervised.csv";
  std::string experiment;  // learning | zero_shot | sample_efficiency | tasks_seen
  int trial = 0;
  std::string split;   // train (a training task's model) | test (a zero-shot model)
  std::string task;    // the task's name in the data
  std::string method;
  std::string n;       // training samples per task used, or "all"
  int train_tasks = 0; // training tasks the method learned from
  std::string metric;  // rmse, explained_variance, auc, accuracy; theta_error (synthetic)
  double value = 0;

  static std::vector<std::string> GroupBy() { return {"experiment", "method"}; }
  template <class Row, class V>
  static void Visit(Row& r, V& v) {
    v("experiment", r.experiment);
    v("trial", r.trial);
    v("split", r.split);
    v("task", r.task);
    v("method", r.method);
    v("n", r.n);
    v("train_tasks", r.train_tasks);
    v("metric", r.metric);
    v("value", r.value);
  }
};

}  // namespace tadell
