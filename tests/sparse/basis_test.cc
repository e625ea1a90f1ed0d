// The online basis update (Eqs. 3-5) against the batch closed form, and
// mutual coherence.
#include "sparse/basis.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/rng.h"

namespace tadell {
namespace {

Eigen::MatrixXd RandomSpd(int n, Rng& rng) {
  Eigen::MatrixXd r(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) r(i, j) = rng.Normal();
  return r * r.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
}

Eigen::VectorXd RandomVector(int n, Rng& rng) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = rng.Normal();
  return v;
}

TEST(OnlineBasis, StreamWithRevisitsEqualsBatchClosedForm) {
  const int d = 4, k = 3;
  const double lambda = 0.05;
  Rng rng(42);
  OnlineBasis online(d, k, lambda);
  std::map<int, OnlineBasis::Triple> latest;
  // 30 presentations over 6 tasks, with revisits and sparse codes.
  for (int p = 0; p < 30; ++p) {
    const int task = static_cast<int>(rng.UniformInt(6));
    OnlineBasis::Triple t{RandomVector(k, rng), RandomVector(d, rng), RandomSpd(d, rng)};
    if (p % 4 == 0) t.s[p % k] = 0.0;
    online.SetContribution(task, t.s, t.beta, t.weight);
    latest[task] = t;
  }
  EXPECT_EQ(online.tasks(), static_cast<int>(latest.size()));
  const Eigen::MatrixXd a = online.Solve();
  const Eigen::MatrixXd b = OnlineBasis::BatchSolve(latest, d, k, lambda);
  EXPECT_LT((a - b).norm(), 1e-10 * b.norm());
}

TEST(OnlineBasis, BatchSolveMinimisesTheObjective) {
  // The closed form is the minimiser of
  // (1/T) sum_t ||beta_t - L s_t||^2_{W_t} + lambda ||L||_F^2: its gradient vanishes.
  const int d = 3, k = 2;
  const double lambda = 0.1;
  Rng rng(5);
  std::map<int, OnlineBasis::Triple> triples;
  for (int t = 0; t < 5; ++t)
    triples[t] = {RandomVector(k, rng), RandomVector(d, rng), RandomSpd(d, rng)};
  const Eigen::MatrixXd l = OnlineBasis::BatchSolve(triples, d, k, lambda);
  Eigen::MatrixXd grad = 2.0 * lambda * l;
  for (const auto& [task, t] : triples)
    grad -= (2.0 / 5.0) * t.weight * (t.beta - l * t.s) * t.s.transpose();
  EXPECT_LT(grad.norm(), 1e-10);
}

TEST(OnlineBasis, UnusedColumnSolvesToExactZero) {
  // A column no code uses must come out exactly zero (the learners redraw such columns).
  const int d = 3, k = 3;
  Rng rng(8);
  OnlineBasis online(d, k, 0.01);
  for (int t = 0; t < 4; ++t) {
    Eigen::VectorXd s = RandomVector(k, rng);
    s[1] = 0.0;
    online.SetContribution(t, s, RandomVector(d, rng), RandomSpd(d, rng));
  }
  const Eigen::MatrixXd l = online.Solve();
  EXPECT_TRUE(l.col(1).isZero(0.0)) << l;
  EXPECT_FALSE(l.col(0).isZero(0.0));
}

TEST(MutualCoherence, KnownValues) {
  Eigen::MatrixXd q(2, 3);
  q << 1, 0, 1, 0, 1, 1;
  EXPECT_NEAR(MutualCoherence(q), 1.0 / std::sqrt(2.0), 1e-15);
  Eigen::MatrixXd orth = Eigen::MatrixXd::Identity(4, 3);
  EXPECT_EQ(MutualCoherence(orth), 0.0);
  Eigen::MatrixXd parallel(2, 2);
  parallel << 1, -2, 1, -2;
  EXPECT_NEAR(MutualCoherence(parallel), 1.0, 1e-15);
  // Undefined without a pair of non-zero columns (k = 1, or a zero column).
  EXPECT_TRUE(std::isnan(MutualCoherence(Eigen::MatrixXd::Ones(3, 1))));
  Eigen::MatrixXd with_zero = Eigen::MatrixXd::Zero(3, 2);
  with_zero(0, 0) = 1;
  EXPECT_TRUE(std::isnan(MutualCoherence(with_zero)));
}

}  // namespace
}  // namespace tadell
