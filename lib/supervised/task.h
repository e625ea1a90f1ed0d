// The supervised variant (docs/supervised.md): a task is a data set with a
// task descriptor. Regression fits f(x) = theta'x; binary classification
// P(y = 1 | x) = sigmoid(theta'x). The features carry a constant 1 as their
// last column, so theta's last entry is the intercept.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/enum_names.h"

namespace tadell {

// The problem of a data set (its config's `problem:`).
enum class Problem { kRegression, kClassification };
template <>
struct EnumNames<Problem> {
  static constexpr NameTable<Problem, 2> kNames = {{
      {Problem::kRegression, "regression"},
      {Problem::kClassification, "classification"},
  }};
};

// One task's data: n samples of d features plus the constant feature (x is
// n x (d + 1), its last column all ones), targets y (regression) or labels
// in {0, 1} (classification), and its descriptor m(t) (dm entries).
struct SupervisedTask {
  int id = 0;            // 0-based index in the data set
  std::string name;      // the task's name in the data (e.g. the CSV's task value)
  Eigen::MatrixXd x;     // n x (d + 1)
  Eigen::VectorXd y;     // n
  Eigen::VectorXd descriptor;  // dm
};

// A whole data set: its tasks in data order, the feature and descriptor
// names (d and dm entries; the constant feature is not named), the problem,
// and where it came from (for messages: a file name or "synthetic"), with a
// hash of its content (so results can say which data made them).
struct SupervisedData {
  Problem problem = Problem::kRegression;
  std::string source;
  // FNV-1a 64 (hex) of the decompressed file bytes (supervised/csv_data.h);
  // "" for generated data, which its options and seed identify.
  std::string source_hash;
  std::vector<std::string> feature_names;
  std::vector<std::string> descriptor_names;
  std::vector<SupervisedTask> tasks;
};

// The rows `rows` of a task (a sample subset), keeping id, name and descriptor.
SupervisedTask SubsetRows(const SupervisedTask& task, const std::vector<int>& rows);

}  // namespace tadell
