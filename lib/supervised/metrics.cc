#include "supervised/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/check.h"
#include "supervised/base_learner.h"

namespace tadell {
namespace {

constexpr double kNoScore = std::numeric_limits<double>::quiet_NaN();

bool IsBinaryLabel(double v) { return v == 0.0 || v == 1.0; }

// Var over n: (1/n) sum (v_i - mean v)^2.
double VarianceOverN(const Eigen::VectorXd& v) { return (v.array() - v.mean()).square().mean(); }

}  // namespace

double Rmse(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat) {
  TADELL_CHECK_EQ(y.size(), yhat.size());
  if (y.size() == 0) return kNoScore;
  return std::sqrt((y - yhat).squaredNorm() / static_cast<double>(y.size()));
}

double ExplainedVariance(const Eigen::VectorXd& y, const Eigen::VectorXd& yhat) {
  TADELL_CHECK_EQ(y.size(), yhat.size());
  // Var(y) = 0 exactly when all y are equal; tested so, since the computed
  // variance of equal values need not round to 0.
  if (y.size() == 0 || (y.array() == y[0]).all()) return kNoScore;
  return 1.0 - (y - yhat).squaredNorm() / static_cast<double>(y.size()) / VarianceOverN(y);
}

double Auc(const Eigen::VectorXd& labels01, const Eigen::VectorXd& scores) {
  TADELL_CHECK_EQ(labels01.size(), scores.size());
  const Eigen::Index n = scores.size();
  double positives = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    TADELL_CHECK(IsBinaryLabel(labels01[i]));
    if (std::isnan(scores[i])) return kNoScore;
    positives += labels01[i];
  }
  const double negatives = static_cast<double>(n) - positives;
  if (positives == 0.0 || negatives == 0.0) return kNoScore;
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return scores[a] < scores[b]; });
  // Eq. S8 by groups of equal scores, in increasing order: each positive of a
  // group beats every negative below the group and ties half of the group's.
  double wins = 0.0, negatives_below = 0.0;
  for (std::size_t g = 0; g < order.size();) {
    std::size_t end = g;
    double group_pos = 0.0, group_neg = 0.0;
    for (; end < order.size() && scores[order[end]] == scores[order[g]]; ++end)
      (labels01[order[end]] == 1.0 ? group_pos : group_neg) += 1.0;
    wins += group_pos * (negatives_below + 0.5 * group_neg);
    negatives_below += group_neg;
    g = end;
  }
  return wins / (positives * negatives);
}

double Accuracy(const Eigen::VectorXd& labels01, const Eigen::VectorXd& margins) {
  TADELL_CHECK_EQ(labels01.size(), margins.size());
  if (labels01.size() == 0) return kNoScore;
  double correct = 0.0;
  for (Eigen::Index i = 0; i < labels01.size(); ++i) {
    TADELL_CHECK(IsBinaryLabel(labels01[i]));
    const double predicted = margins[i] > 0.0 ? 1.0 : 0.0;  // Eq. S9: a tie goes to 0
    correct += predicted == labels01[i] ? 1.0 : 0.0;
  }
  return correct / static_cast<double>(labels01.size());
}

std::vector<Metric> MetricsOf(Problem problem) {
  if (problem == Problem::kRegression) return {Metric::kRmse, Metric::kExplainedVariance};
  return {Metric::kAuc, Metric::kAccuracy};
}

bool HigherIsBetter(Metric metric) { return metric != Metric::kRmse; }

std::vector<std::pair<Metric, double>> Evaluate(Problem problem, const Eigen::MatrixXd& x,
                                                const Eigen::VectorXd& y,
                                                const Eigen::VectorXd& theta) {
  TADELL_CHECK_EQ(x.rows(), y.size());
  const Eigen::VectorXd out = Predict(problem, x, theta);
  // AUC ranks by the margin x theta, which orders as sigmoid(x theta) does
  // but without the ties of probabilities that round to 0 or 1.
  const Eigen::VectorXd margin = x * theta;
  std::vector<std::pair<Metric, double>> scores;
  for (Metric m : MetricsOf(problem)) {
    double v = kNoScore;
    switch (m) {
      case Metric::kRmse:
        v = Rmse(y, out);
        break;
      case Metric::kExplainedVariance:
        v = ExplainedVariance(y, out);
        break;
      case Metric::kAuc:
        v = Auc(y, margin);
        break;
      case Metric::kAccuracy:
        v = Accuracy(y, margin);
        break;
    }
    scores.emplace_back(m, v);
  }
  return scores;
}

}  // namespace tadell
