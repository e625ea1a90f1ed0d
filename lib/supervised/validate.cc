#include "supervised/validate.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/format.h"
#include "core/text.h"
#include "learners/dictionary.h"
#include "learners/learner.h"
#include "supervised/methods.h"
#include "supervised/resources.h"

namespace tadell {

namespace {

std::string Limit(double d1) {
  return std::to_string(kMaxBasisPerPolicyDim) +
         " (d + 1) = " + FormatDouble(kMaxBasisPerPolicyDim * d1) + " for the " +
         FormatDouble(d1 - 1) +
         " features and the intercept (a basis update costs O(k^2 d^3) time and O(k^2 d^2) "
         "memory)";
}

void ValidateBasisSizes(const SupervisedConfig& c, double d1, config::Context& ctx) {
  const double limit = kMaxBasisPerPolicyDim * d1;
  for (const auto& [m, k] : LearnerBasisSizes(c)) {
    if (k > limit)
      ctx.Error(m + ".k",
                "'" + m + ".k' = " + std::to_string(k) + " exceeds the limit " + Limit(d1));
  }
  if (c.tune.methods.empty()) return;
  for (double k : c.tune.k)
    if (k > limit)
      ctx.Error("tune.k", "'tune.k' entry " + FormatDouble(k) + " exceeds the limit " + Limit(d1));
}

std::string TaskName(const SupervisedConfig& c, const SupervisedData& data,
                     const SupervisedTask& task) {
  const std::string file = c.data.source == DataSource::kCsv ? data.source + ": " : "";
  const std::string column = c.data.source == DataSource::kCsv ? c.data.csv.task + " = " : "";
  return file + "task " + column + "'" + PrintableCut(task.name) + "'";
}

// The key that sets the number of samples of a task.
std::string SamplesKey(const SupervisedConfig& c) {
  return c.data.source == DataSource::kCsv ? "data.csv.min_samples" : "data.synthetic.samples";
}

void CheckClassificationTask(const SupervisedConfig& c, const SupervisedData& data,
                             const SupervisedTask& task, config::Context& ctx) {
  int counts[2] = {0, 0};
  for (Eigen::Index i = 0; i < task.y.size(); ++i) ++counts[task.y(i) > 0.5 ? 1 : 0];
  for (int label = 0; label < 2; ++label) {
    const int n = counts[label];
    const int train = SplitTrainCount(c.split.samples, n);
    if (n >= 1 && n - train >= 1) continue;
    ctx.Error(
        n == 0 ? SamplesKey(c) : "split.samples",
        TaskName(c, data, task) + " has " + std::to_string(n) + " sample" + (n == 1 ? "" : "s") +
            " of class " + std::to_string(label) + " (of " + std::to_string(task.y.size()) + "): " +
            (n == 0
                 ? "its training part"
                 : "its evaluation part (split.samples = " + FormatDouble(c.split.samples) + ")") +
            " would hold none, and its AUC needs both classes; every task needs at "
            "least 2 samples of each class");
    return;
  }
}

void CheckRegressionTask(const SupervisedConfig& c, const SupervisedData& data,
                         const SupervisedTask& task, config::Context& ctx) {
  const int n = static_cast<int>(task.y.size());
  if (n > 0 && (task.y.array() == task.y(0)).all()) {
    ctx.Error(c.data.source == DataSource::kCsv ? "data.csv.target" : "data.synthetic.noise",
              TaskName(c, data, task) + " has a constant target (every one of its " +
                  std::to_string(n) + " targets is " + FormatDouble(task.y(0)) +
                  "): its explained variance (1 - MSE / Var(y)) is undefined");
    return;
  }
  const int eval = n - SplitTrainCount(c.split.samples, n);
  if (eval >= 2) return;
  ctx.Error(n < 3 ? SamplesKey(c) : "split.samples",
            TaskName(c, data, task) + " has " + std::to_string(n) + " sample" +
                (n == 1 ? "" : "s") + ": split.samples = " + FormatDouble(c.split.samples) +
                " leaves " + std::to_string(eval) +
                " to evaluate, and its explained variance "
                "needs at least 2; " +
                (n < 3 ? "every task needs at least 3 samples (raise " + SamplesKey(c) + ")"
                       : std::string("lower split.samples")));
}

}  // namespace

int SplitTrainCount(double samples, int n) {
  int take = std::max(1, static_cast<int>(std::lround(samples * n)));
  if (n > 1) take = std::min(take, n - 1);
  return std::min(take, n);
}

void ValidateSupervisedSizes(const SupervisedConfig& c, std::uint64_t memory_limit,
                             config::Context& ctx) {
  // descriptor_ridge's normal equations add the ridge to entries of the
  // data's scale (the descriptor features are standardised, alpha and Gamma
  // are the base fits'): beyond 1e100 the data's part has no digit left and
  // the unpenalised intercept's pivot vanishes against it.
  constexpr double kMaxRidge = 1e100;
  const double ridge = c.method_options.descriptor_ridge.ridge;
  if (std::find(c.methods.begin(), c.methods.end(), "descriptor_ridge") != c.methods.end() &&
      ridge > kMaxRidge)
    ctx.Error("descriptor_ridge.ridge",
              "'descriptor_ridge.ridge' = " + FormatDouble(ridge) +
                  " is above 1e100, where it swamps the data in the normal equations (their "
                  "intercept pivot is lost); lower it");
  const SupervisedShape shape = ConfigShape(c, 0, 0);
  ValidateBasisSizes(c, shape.features + 1, ctx);
  if (c.data.source == DataSource::kSynthetic) CheckSupervisedMemory(c, shape, memory_limit, ctx);
}

void ValidateSupervisedData(const SupervisedConfig& c, const SupervisedData& data,
                            std::uint64_t memory_limit, config::Context& ctx) {
  if (c.data.source == DataSource::kCsv) {
    double rows = 0;
    for (const auto& t : data.tasks) rows += static_cast<double>(t.y.size());
    CheckSupervisedMemory(c, ConfigShape(c, rows, static_cast<double>(data.tasks.size())),
                          memory_limit, ctx);
    if (ctx.HasErrors()) return;
  }
  for (const SupervisedTask& task : data.tasks) {
    if (data.problem == Problem::kClassification)
      CheckClassificationTask(c, data, task, ctx);
    else
      CheckRegressionTask(c, data, task, ctx);
    if (ctx.HasErrors()) return;  // the first task named, not hundreds
  }
}

}  // namespace tadell
