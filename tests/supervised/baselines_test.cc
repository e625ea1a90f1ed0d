// The learner-free zero-shot baselines (docs/supervised_method.md, section 3)
// on hand examples; the pooled model against fits of the stacked rows.
#include "supervised/baselines.h"

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/check.h"
#include "core/rng.h"

namespace tadell::baselines_test {
namespace {

using ::tadell::Problem;

SupervisedTask RandomTask(int id, int n, bool labels, std::uint64_t seed) {
  Rng rng(seed);
  SupervisedTask t;
  t.id = id;
  t.name = "task " + std::to_string(id);
  t.x = Eigen::MatrixXd::Ones(n, 3);
  t.y.resize(n);
  for (int i = 0; i < n; ++i) {
    t.x(i, 0) = rng.Normal();
    t.x(i, 1) = rng.Normal();
    const double f = 0.7 * t.x(i, 0) - t.x(i, 1) + 0.2 + 0.5 * rng.Normal();
    t.y[i] = labels ? (f > 0 ? 1.0 : 0.0) : f;
  }
  return t;
}

TEST(Baseline, MeanModelAveragesTheAlphas) {
  const std::vector<Eigen::VectorXd> alphas = {Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 6),
                                               Eigen::Vector2d(-1, 1)};
  EXPECT_EQ(MeanModel(alphas), Eigen::Vector2d(1, 3));
  EXPECT_EQ(MeanModel({Eigen::Vector2d(5, -5)}), Eigen::Vector2d(5, -5));
  EXPECT_THROW(MeanModel({}), CheckError);
}

TEST(Baseline, NearestDescriptorIsEuclideanWithTiesToTheLowestIndex) {
  const std::vector<Eigen::VectorXd> phis = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1),
                                             Eigen::Vector2d(-1, -1), Eigen::Vector2d(3, 0)};
  EXPECT_EQ(NearestDescriptor(phis, Eigen::Vector2d(0.9, 0.8)), 1);
  EXPECT_EQ(NearestDescriptor(phis, Eigen::Vector2d(-2, -1)), 2);
  // Euclidean, not the largest coordinate: (2, 0) is sqrt(2) from (1, 1) and 1 from (3, 0).
  EXPECT_EQ(NearestDescriptor(phis, Eigen::Vector2d(2, 0)), 3);
  // Equally near (0, 0) and (1, 1), and (0, 0) and (-1, -1): the lower index.
  EXPECT_EQ(NearestDescriptor(phis, Eigen::Vector2d(0.5, 0.5)), 0);
  EXPECT_EQ(NearestDescriptor(phis, Eigen::Vector2d(-0.5, -0.5)), 0);
  EXPECT_EQ(NearestDescriptor({phis[1], phis[1]}, Eigen::Vector2d(7, 7)), 0);
}

TEST(Baseline, PooledRidgeIsTheFitOfTheStackedRows) {
  const std::vector<SupervisedTask> tasks = {
      RandomTask(0, 12, false, 1), RandomTask(1, 20, false, 2), RandomTask(2, 7, false, 3)};
  BaseLearnerOptions options;
  options.beta = 0.05;
  const BaseFit pooled = PooledModel(Problem::kRegression, tasks, options);
  // Stacked by hand in the reverse order: the same fit (row order does not matter).
  Eigen::MatrixXd x(39, 3);
  Eigen::VectorXd y(39);
  x << tasks[2].x, tasks[1].x, tasks[0].x;
  y << tasks[2].y, tasks[1].y, tasks[0].y;
  const BaseFit expected = FitRidge(x, y, options.beta, options.penalize_intercept);
  EXPECT_LE((pooled.alpha - expected.alpha).norm(), 1e-12 * expected.alpha.norm());
  // Gamma of the pool = the sample-weighted mean of the tasks' data terms, plus beta P.
  Eigen::MatrixXd weighted = Eigen::MatrixXd::Zero(3, 3);
  for (const SupervisedTask& t : tasks)
    weighted += static_cast<double>(t.x.rows()) * FitRidge(t.x, t.y, options.beta, options.penalize_intercept).gamma;
  EXPECT_LE((pooled.gamma - weighted / 39.0).norm(), 1e-12 * pooled.gamma.norm());
}

TEST(Baseline, PooledLogisticIsTheFitOfTheStackedRowsAndErrorsNameThePool) {
  const std::vector<SupervisedTask> tasks = {RandomTask(0, 30, true, 4),
                                             RandomTask(1, 25, true, 5)};
  BaseLearnerOptions options;
  options.c = 2.0;
  const BaseFit pooled = PooledModel(Problem::kClassification, tasks, options);
  Eigen::MatrixXd x(55, 3);
  Eigen::VectorXd y(55);
  x << tasks[0].x, tasks[1].x;
  y << tasks[0].y, tasks[1].y;
  const BaseFit expected = FitLogistic(x, y, options.c, options);
  EXPECT_LE((pooled.alpha - expected.alpha).norm(), 1e-12 * expected.alpha.norm());
  options.max_iterations = 1;
  try {
    PooledModel(Problem::kClassification, tasks, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("the pooled model of 2 tasks: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace tadell::baselines_test
