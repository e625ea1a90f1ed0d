// The supervised metrics (docs/supervised_method.md, section 2): AUC against a
// brute-force count of pairs, the others on hand examples (checked against
// scikit-learn's definitions), and Evaluate against the metric functions.
#include "supervised/metrics.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/rng.h"
#include "supervised/base_learner.h"

namespace tadell::metrics_test {
namespace {

using ::tadell::Problem;

Eigen::VectorXd Values(std::initializer_list<double> values) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) out[i++] = v;
  return out;
}

// O(n^2): over every (positive, negative) pair, 1 when the positive scores
// higher, 1/2 on a tie.
double BruteForceAuc(const Eigen::VectorXd& labels, const Eigen::VectorXd& scores) {
  double wins = 0.0, pairs = 0.0;
  for (Eigen::Index i = 0; i < labels.size(); ++i)
    for (Eigen::Index j = 0; j < labels.size(); ++j)
      if (labels[i] == 1.0 && labels[j] == 0.0) {
        pairs += 1.0;
        wins += scores[i] > scores[j] ? 1.0 : (scores[i] == scores[j] ? 0.5 : 0.0);
      }
  return wins / pairs;
}

TEST(Auc, MatchesTheBruteForcePairCountWithManyTies) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    const int n = 5 + static_cast<int>(rng.UniformInt(60));
    Eigen::VectorXd labels(n), scores(n);
    for (int i = 0; i < n; ++i) {
      labels[i] = rng.Uniform() < 0.4 ? 1.0 : 0.0;
      scores[i] = static_cast<double>(rng.UniformInt(6));  // 6 values: many ties
    }
    labels[0] = 1.0;
    labels[1] = 0.0;
    EXPECT_NEAR(Auc(labels, scores), BruteForceAuc(labels, scores), 1e-14) << seed;
  }
}

TEST(Auc, HandExamplesAndUndefinedCases) {
  const Eigen::VectorXd labels = Values({0, 1, 1, 0, 1});
  // scikit-learn's roc_auc_score gives 1/3 here.
  EXPECT_DOUBLE_EQ(Auc(labels, Values({0.2, 0.2, 0.7, 0.7, 0.1})), 1.0 / 3.0);
  EXPECT_EQ(Auc(labels, labels), 1.0);
  EXPECT_EQ(Auc(labels, -labels), 0.0);
  EXPECT_EQ(Auc(labels, Eigen::VectorXd::Constant(5, 3.0)), 0.5);
  EXPECT_TRUE(std::isnan(Auc(Eigen::VectorXd::Ones(3), Eigen::VectorXd::Zero(3))));
  EXPECT_TRUE(std::isnan(Auc(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3))));
  Eigen::VectorXd with_nan = labels;
  with_nan[2] = std::nan("");
  EXPECT_TRUE(std::isnan(Auc(labels, with_nan)));
}

TEST(Metric, AccuracyThresholdsTheMarginAtZeroWithTiesToTheFirstClass) {
  const Eigen::VectorXd labels = Values({1, 0, 0, 0});
  // 1e-300 predicts 1 (right), 0 predicts 0 (right), 2 predicts 1 (wrong), -3 (right).
  EXPECT_DOUBLE_EQ(Accuracy(labels, Values({1e-300, 0.0, 2.0, -3.0})), 0.75);
  // A zero model predicts class 0 everywhere, as scikit-learn does.
  EXPECT_EQ(Accuracy(labels, Values({0.0, 0.0, 0.0, -0.0})), 0.75);
  EXPECT_TRUE(std::isnan(Accuracy(Eigen::VectorXd(0), Eigen::VectorXd(0))));
}

TEST(Metric, RmseAndExplainedVarianceOnHandExamples) {
  const Eigen::VectorXd y = Values({1, 2, 3, 4});
  const Eigen::VectorXd yhat = Values({1, 2, 3, 5});
  EXPECT_DOUBLE_EQ(Rmse(y, yhat), 0.5);
  EXPECT_EQ(Rmse(y, y), 0.0);
  // MSE = 0.25, Var(y) = 1.25 (scikit-learn's r2_score: 0.8).
  EXPECT_DOUBLE_EQ(ExplainedVariance(y, yhat), 0.8);
  // A constant offset costs its square; the mean predicts nothing.
  EXPECT_DOUBLE_EQ(ExplainedVariance(y, (y.array() + 1.0).matrix()), 1.0 - 1.0 / 1.25);
  EXPECT_DOUBLE_EQ(ExplainedVariance(y, Eigen::VectorXd::Constant(4, 2.5)), 0.0);
  // Var(y) = 0: undefined, even when the computed mean of the y rounds.
  EXPECT_TRUE(
      std::isnan(ExplainedVariance(Eigen::VectorXd::Constant(3, 0.1), Eigen::VectorXd::Zero(3))));
  EXPECT_TRUE(std::isnan(Rmse(Eigen::VectorXd(0), Eigen::VectorXd(0))));
}

TEST(Metric, NamesListsAndDirections) {
  EXPECT_EQ(EnumNameList<Metric>(),
            (std::vector<std::string>{"rmse", "explained_variance", "auc", "accuracy"}));
  EXPECT_EQ(MetricsOf(Problem::kRegression),
            (std::vector<Metric>{Metric::kRmse, Metric::kExplainedVariance}));
  EXPECT_EQ(MetricsOf(Problem::kClassification),
            (std::vector<Metric>{Metric::kAuc, Metric::kAccuracy}));
  EXPECT_FALSE(HigherIsBetter(Metric::kRmse));
  EXPECT_TRUE(HigherIsBetter(Metric::kExplainedVariance));
  EXPECT_TRUE(HigherIsBetter(Metric::kAuc));
  EXPECT_TRUE(HigherIsBetter(Metric::kAccuracy));
}

TEST(Metric, EvaluateAgreesWithTheMetricFunctions) {
  Rng rng(3);
  Eigen::MatrixXd x = Eigen::MatrixXd::Ones(30, 3);
  Eigen::VectorXd y(30), labels(30);
  for (int i = 0; i < 30; ++i) {
    x(i, 0) = rng.Normal();
    x(i, 1) = rng.Normal();
    y[i] = rng.Normal();
    labels[i] = i % 3 == 0 ? 1.0 : 0.0;
  }
  const Eigen::Vector3d theta(0.3, -0.2, 0.1);
  const auto reg = Evaluate(Problem::kRegression, x, y, theta);
  ASSERT_EQ(reg.size(), 2u);
  EXPECT_EQ(reg[0].second, Rmse(y, x * theta));
  EXPECT_EQ(reg[1].second, ExplainedVariance(y, x * theta));
  const auto cls = Evaluate(Problem::kClassification, x, labels, theta);
  ASSERT_EQ(cls.size(), 2u);
  const Eigen::VectorXd p = Predict(Problem::kClassification, x, theta);
  EXPECT_EQ(cls[0].second, Auc(labels, p));
  EXPECT_EQ(cls[1].second, Accuracy(labels, x * theta));
}

TEST(Metric, EvaluateRanksByMarginsWhereProbabilitiesSaturate) {
  // Margins 100, 200, 300 with labels 0, 1, 1: the probabilities all round
  // to 1 (a three-way tie, AUC 1/2), the margins order them (AUC 1).
  Eigen::MatrixXd x(3, 1);
  x << 1, 2, 3;
  const Eigen::VectorXd labels = Values({0, 1, 1});
  const Eigen::VectorXd theta = Eigen::VectorXd::Constant(1, 100.0);
  EXPECT_EQ(Auc(labels, Predict(Problem::kClassification, x, theta)), 0.5);
  EXPECT_EQ(Evaluate(Problem::kClassification, x, labels, theta)[0].second, 1.0);
}

}  // namespace
}  // namespace tadell::metrics_test
