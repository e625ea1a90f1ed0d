// A supervised data set read from a CSV file (plain or gzip-compressed), one
// row per sample, a column naming the task (docs/supervised_data.md, "Data
// sources"). The config's data section names the columns:
//
//   file: data/school.csv.gz
//   problem: regression
//   task: school
//   features: [x1..x21]                 # x1..x21 = x1, x2, ..., x21
//   target: score
//   descriptor: [x22..x27, mean(x4), mean(x5)]
//
// A descriptor entry is a column constant within every task, or mean(c),
// std(c) (population), min(c), max(c) of a column over the task's rows, or
// `rows`, the task's sample count; a descriptor_file adds task-level columns
// from a second CSV keyed by the task column. Every problem with the input
// (a missing file or column, a bad value, a task with too few samples or a
// single class, a descriptor varying within a task) is an InputError naming
// the file, line, column and task, thrown before anything runs.
#pragma once

#include <string>
#include <vector>

#include "config/schema.h"
#include "supervised/task.h"

namespace tadell {

struct CsvDataOptions {
  std::string file;  // the data file, relative to the current directory (.csv or .csv.gz)
  Problem problem = Problem::kRegression;
  std::string task;                     // the column naming each row's task
  std::vector<std::string> features;    // column names; `a1..a9` is a range
  std::string target;                   // the target column (0/1 for classification)
  std::vector<std::string> descriptor;  // entries: column, mean(c), std(c), min(c), max(c), rows
  std::string descriptor_file;          // "" = none; else a CSV with one row per task
  std::vector<std::string> descriptor_columns;  // columns of descriptor_file (ranges allowed)
  int min_samples = 10;  // a task with fewer rows is an error

  template <class V>
  void Visit(V& v) {
    v("file", file, "the data file (.csv or .csv.gz), relative to the current directory",
      config::AnyString{});
    v("problem", problem, "regression or classification (target 0/1)", config::Choice{});
    v("task", task, "the column naming each row's task", config::AnyString{});
    v("features", features, "feature columns; a1..a9 stands for a1, a2, ..., a9",
      config::AnyString{});
    v("target", target, "the target column", config::AnyString{});
    v("descriptor", descriptor,
      "descriptor entries: a column constant within each task, mean(c), std(c), min(c), "
      "max(c), or rows (the task's sample count)",
      config::AnyString{});
    v("descriptor_file", descriptor_file,
      "optional CSV with one row per task, keyed by the column named as `task`; \"\" = none",
      config::AnyString{});
    v("descriptor_columns", descriptor_columns, "descriptor columns of descriptor_file",
      config::AnyString{});
    v("min_samples", min_samples, "fewest rows a task may have", config::AtLeast(1));
  }

  // What the schema cannot say: file, task and target given, at least one
  // feature and one descriptor entry, well-formed ranges and aggregates,
  // descriptor_columns if and only if descriptor_file. Keys in the message
  // are `prefix`.key (e.g. "data.features").
  bool IsValid(const std::string& prefix, std::string* error) const;
};

// `names` with every range `pN..pM` (the same prefix p, whole numbers N <= M)
// replaced by pN, pN+1, ..., pM; throws InputError naming `key` when an
// entry holds ".." but is not such a range.
std::vector<std::string> ExpandColumnRanges(const std::vector<std::string>& names,
                                            const std::string& key);

// Reads the data set: tasks in order of first appearance in the file, named
// by the task column's text; x(t) = the feature columns plus a last column
// of ones; descriptor(t) = the descriptor entries, then descriptor_columns.
// source = options.file; source_hash = FNV-1a 64 (hex) of the file's
// decompressed bytes, followed by descriptor_file's when there is one.
// Throws InputError (options invalid, or any problem with the files).
SupervisedData LoadCsvData(const CsvDataOptions& options);

}  // namespace tadell
