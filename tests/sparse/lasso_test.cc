// LASSO by coordinate descent (docs/method.md, section 4.2): optimality conditions,
// closed forms, and agreement with an independent proximal-gradient solver.
#include "sparse/lasso.h"

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/rng.h"

namespace tadell {
namespace {

struct LassoProblem {
  Eigen::MatrixXd gram;
  Eigen::VectorXd c;
};

// G = K'AK and c = K'A beta for random K (n x k), beta and an SPD weight A.
LassoProblem RandomLassoProblem(int n, int k, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd kmat(n, k), r(n, n);
  Eigen::VectorXd beta(n);
  for (int i = 0; i < n; ++i) {
    beta[i] = rng.Normal();
    for (int j = 0; j < k; ++j) kmat(i, j) = rng.Normal();
    for (int j = 0; j < n; ++j) r(i, j) = rng.Normal();
  }
  const Eigen::MatrixXd a = r * r.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  return {kmat.transpose() * a * kmat, kmat.transpose() * a * beta};
}

// Independent solver: proximal gradient (ISTA) on f(s) = s'Gs - 2 s'c,
// grad = 2(Gs - c), Lipschitz constant 2 lambda_max(G), prox of mu||.||_1.
Eigen::VectorXd Ista(const LassoProblem& p, double mu, int iterations) {
  const double lip =
      2.0 * Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p.gram).eigenvalues().maxCoeff();
  const double step = 1.0 / lip;
  Eigen::VectorXd s = Eigen::VectorXd::Zero(p.c.size());
  for (int it = 0; it < iterations; ++it) {
    const Eigen::VectorXd z = s - step * 2.0 * (p.gram * s - p.c);
    for (Eigen::Index i = 0; i < s.size(); ++i)
      s[i] = std::copysign(std::max(std::abs(z[i]) - step * mu, 0.0), z[i]);
  }
  return s;
}

TEST(Lasso, SatisfiesKktOnRandomProblems) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const LassoProblem p = RandomLassoProblem(6, 4, seed);
    const double mu = 0.5 * (2.0 * p.c.cwiseAbs().maxCoeff()) * (seed % 5) / 5.0;
    const LassoResult r = SolveLassoGram(p.gram, p.c, mu, LassoOptions{});
    ASSERT_TRUE(r.converged) << "seed " << seed;
    EXPECT_LT(LassoKktViolation(p.gram, p.c, mu, r.s), 1e-8 * (1 + p.c.norm())) << "seed " << seed;
  }
}

TEST(Lasso, AgreesWithProximalGradient) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const LassoProblem p = RandomLassoProblem(5, 3, 100 + seed);
    const double mu = 0.3 * 2.0 * p.c.cwiseAbs().maxCoeff();
    const Eigen::VectorXd cd = SolveLassoGram(p.gram, p.c, mu, LassoOptions{}).s;
    const Eigen::VectorXd ista = Ista(p, mu, 200000);
    EXPECT_LT((cd - ista).cwiseAbs().maxCoeff(), 1e-8 * (1 + ista.norm())) << "seed " << seed;
  }
}

TEST(Lasso, DiagonalGramHasClosedForm) {
  // With G diagonal the coordinates decouple: s_i = S(c_i, mu/2) / G_ii.
  Eigen::MatrixXd g = Eigen::Vector4d(2.0, 0.5, 3.0, 1.0).asDiagonal();
  const Eigen::Vector4d c(1.0, -0.2, -4.0, 0.3);
  const double mu = 0.8;
  const Eigen::VectorXd s = SolveLassoGram(g, c, mu, LassoOptions{}).s;
  const Eigen::Vector4d expected((1.0 - 0.4) / 2.0, 0.0, (-4.0 + 0.4) / 3.0, 0.0);
  EXPECT_LT((s - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(Lasso, LargeMuGivesExactlyZero) {
  const LassoProblem p = RandomLassoProblem(6, 4, 7);
  // s = 0 is optimal iff |2 c_i| <= mu for every i.
  const double mu = 2.0 * p.c.cwiseAbs().maxCoeff();
  const Eigen::VectorXd s = SolveLassoGram(p.gram, p.c, mu * 1.0000001, LassoOptions{}).s;
  EXPECT_TRUE(s.isZero(0.0)) << s.transpose();
  const Eigen::VectorXd below = SolveLassoGram(p.gram, p.c, mu * 0.9, LassoOptions{}).s;
  EXPECT_FALSE(below.isZero(0.0));
}

TEST(Lasso, ZeroMuIsLeastSquares) {
  const LassoProblem p = RandomLassoProblem(6, 4, 9);
  const Eigen::VectorXd s = SolveLassoGram(p.gram, p.c, 0.0, LassoOptions{}).s;
  const Eigen::VectorXd ls = p.gram.ldlt().solve(p.c);
  EXPECT_LT((s - ls).cwiseAbs().maxCoeff(), 1e-8 * (1 + ls.norm()));
}

TEST(Lasso, ZeroColumnStaysZero) {
  LassoProblem p = RandomLassoProblem(6, 4, 11);
  p.gram.row(2).setZero();
  p.gram.col(2).setZero();
  p.c[2] = 0;
  const LassoResult r = SolveLassoGram(p.gram, p.c, 0.1, LassoOptions{});
  EXPECT_EQ(r.s[2], 0.0);
  EXPECT_LT(LassoKktViolation(p.gram, p.c, 0.1, r.s), 1e-8);
}

TEST(Lasso, IterationCapIsRespected) {
  const LassoProblem p = RandomLassoProblem(8, 6, 13);
  LassoOptions o;
  o.max_iterations = 1;
  o.tolerance = 1e-300;
  const LassoResult r = SolveLassoGram(p.gram, p.c, 0.01, o);
  EXPECT_EQ(r.iterations, 1);
  // Converged only if the active-set step found the exact optimum.
  if (r.converged) {
    EXPECT_TRUE(r.polished);
    EXPECT_LT(LassoKktViolation(p.gram, p.c, 0.01, r.s), 1e-8 * (1 + p.c.norm()));
  }
}

TEST(Lasso, SingularGramConvergesExactly) {
  // k = 5 codes on a rank-2 Gram matrix (K is 2 x 5, as when k exceeds d):
  // plain sweeps crawl along the null space; the active-set step finishes.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const LassoProblem p = RandomLassoProblem(2, 5, 200 + seed);
    const double mu = 1e-4 * 2.0 * p.c.cwiseAbs().maxCoeff();
    const LassoResult r = SolveLassoGram(p.gram, p.c, mu, LassoOptions{});
    ASSERT_TRUE(r.converged) << "seed " << seed;
    EXPECT_LT(LassoKktViolation(p.gram, p.c, mu, r.s), 1e-8 * (1 + p.c.norm())) << "seed " << seed;
    EXPECT_LE((r.s.array() != 0).count(), 2) << "at most rank-many non-zeros, seed " << seed;
  }
}

TEST(Lasso, ObjectiveIsMinimalAmongPerturbations) {
  const LassoProblem p = RandomLassoProblem(6, 4, 17);
  const double mu = 0.5;
  const Eigen::VectorXd s = SolveLassoGram(p.gram, p.c, mu, LassoOptions{}).s;
  const double best = LassoObjective(p.gram, p.c, mu, s);
  Rng rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::VectorXd q = s;
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] += 1e-3 * rng.Normal();
    EXPECT_GE(LassoObjective(p.gram, p.c, mu, q), best - 1e-12);
  }
}

}  // namespace
}  // namespace tadell
