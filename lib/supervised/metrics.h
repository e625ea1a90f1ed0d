// How a supervised model is scored on a task's evaluation samples
// (docs/supervised_method.md, section 2): regression by RMSE and explained
// variance, classification by the area under the ROC curve and accuracy.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/enum_names.h"
#include "supervised/task.h"

namespace tadell {

enum class Metric { kRmse, kExplainedVariance, kAuc, kAccuracy };
template <>
struct EnumNames<Metric> {
  static constexpr NameTable<Metric, 4> kNames = {{
      {Metric::kRmse, "rmse"},
      {Metric::kExplainedVariance, "explained_variance"},
      {Metric::kAuc, "auc"},
      {Metric::kAccuracy, "accuracy"},
  }};
};

// Eq. S6: sqrt((1/n) sum_i (y_i - yhat_i)^2); NaN for n = 0.
double Rmse(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat);

// Eq. S7, the explained variance of the multi-task literature (Bakker &
// Heskes 2003; Argyriou, Evgeniou & Pontil 2008): 1 - MSE / Var(y), Var over
// n (the coefficient of determination, scikit-learn's r2_score). A constant
// offset of yhat costs what it costs in the MSE; scikit-learn's
// explained_variance_score, 1 - Var(y - yhat) / Var(y), would not charge it
// and so flatters a biased zero-shot model. NaN when Var(y) = 0 (all y
// equal, or n = 0), where scikit-learn (force_finite) returns 1 or 0.
double ExplainedVariance(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat);

// Eq. S8, the Mann-Whitney statistic: the fraction of (positive, negative)
// pairs whose positive scores higher, a tied pair counting one half; by
// sorting, O(n log n). Labels in {0, 1}. NaN when one class is absent or a
// score is NaN.
double Auc(const Eigen::VectorXd& labels01, const Eigen::VectorXd& scores);

// Eq. S9: the fraction of samples whose predicted label, 1 when the margin
// x theta is > 0 and 0 otherwise (so a margin of exactly 0 predicts the
// first class, 0, as scikit-learn's predict does), equals the label (in
// {0, 1}); NaN for n = 0.
double Accuracy(const Eigen::VectorXd& labels01, const Eigen::VectorXd& margins);

// The metrics of a problem, in report order: regression rmse,
// explained_variance; classification auc, accuracy.
std::vector<Metric> MetricsOf(Problem problem);

// false for rmse (an error), true for the others (scores).
bool HigherIsBetter(Metric metric);

// Every metric of MetricsOf(problem) of the model theta on (x, y): RMSE and
// explained variance of the predictions x theta; accuracy and AUC of the
// margins x theta (the same order as the probabilities sigmoid(x theta),
// without the ties of probabilities that round to 0 or 1).
std::vector<std::pair<Metric, double>> Evaluate(Problem problem, const Eigen::MatrixXd& x,
                                                const Eigen::VectorXd& y,
                                                const Eigen::VectorXd& theta);

}  // namespace tadell
