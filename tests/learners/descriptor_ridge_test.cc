// The descriptor-to-policy ridge regression (docs/method.md, section 4.9):
// the fit against an independent solution of its normal equations, the
// unweighted fit as the weighted one with A_t = I, exact recovery of a
// linear map, the unpenalised intercept, the dropped constant feature, and
// the registry entry and config section.
#include "learners/descriptor_ridge.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/check.h"
#include "core/rng.h"
#include "learners/method_options.h"

namespace tadell {
namespace {

struct Problem {
  std::vector<Eigen::VectorXd> phis, alphas;
  std::vector<Eigen::MatrixXd> gammas;
};

Problem RandomProblem(int tasks, int p, int d, std::uint64_t seed) {
  Rng rng(seed);
  Problem pr;
  for (int t = 0; t < tasks; ++t) {
    Eigen::VectorXd phi(p), alpha(d);
    for (int i = 0; i < p; ++i) phi[i] = rng.Uniform();
    for (int i = 0; i < d; ++i) alpha[i] = 3 * rng.Normal();
    Eigen::MatrixXd b(d, d);
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) b(i, j) = rng.Normal();
    pr.phis.push_back(phi);
    pr.alphas.push_back(alpha);
    pr.gammas.push_back(b * b.transpose() + 0.1 * Eigen::MatrixXd::Identity(d, d));
  }
  return pr;
}

// The gradient of (1/T) sum_t ||alpha_t - W x_t||^2_{A_t} + ridge ||W_phi||^2
// at W, by the definition (independent of the Kronecker assembly):
// -(2/T) sum_t A_t (alpha_t - W x_t) x_t' + 2 ridge W P.
Eigen::MatrixXd Gradient(const Problem& pr, const Eigen::MatrixXd& w, double ridge, bool weighted) {
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(w.rows(), w.cols());
  const double t_count = static_cast<double>(pr.phis.size());
  for (std::size_t t = 0; t < pr.phis.size(); ++t) {
    Eigen::VectorXd x(pr.phis[t].size() + 1);
    x << pr.phis[t], 1.0;
    const Eigen::VectorXd r = pr.alphas[t] - w * x;
    const Eigen::MatrixXd a = weighted ? pr.gammas[t] : Eigen::MatrixXd::Identity(r.size(), r.size());
    g -= (2.0 / t_count) * a * r * x.transpose();
  }
  g.leftCols(w.cols() - 1) += 2 * ridge * w.leftCols(w.cols() - 1);
  return g;
}

TEST(FitDescriptorRidge, UnweightedEqualsTheClosedForm) {
  const Problem pr = RandomProblem(12, 3, 4, 1);
  const double ridge = 0.3;
  const Eigen::MatrixXd w = FitDescriptorRidge(pr.phis, pr.alphas, nullptr, ridge);
  // W' = (X'X / T + ridge P)^-1 X'Y / T, with X and Y built as matrices.
  Eigen::MatrixXd x(12, 4), y(12, 4);
  for (int t = 0; t < 12; ++t) {
    x.row(t) << pr.phis[t].transpose(), 1.0;
    y.row(t) = pr.alphas[t].transpose();
  }
  Eigen::MatrixXd a = x.transpose() * x / 12.0;
  a.diagonal().head(3).array() += ridge;
  const Eigen::MatrixXd expected = a.colPivHouseholderQr().solve(x.transpose() * y / 12.0).transpose();
  EXPECT_LT((w - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(Gradient(pr, w, ridge, false).cwiseAbs().maxCoeff(), 1e-11);
}

TEST(FitDescriptorRidge, WeightedSolvesItsNormalEquations) {
  const Problem pr = RandomProblem(9, 2, 3, 2);
  for (double ridge : {0.0, 0.01, 10.0}) {
    const Eigen::MatrixXd w = FitDescriptorRidge(pr.phis, pr.alphas, &pr.gammas, ridge);
    EXPECT_LT(Gradient(pr, w, ridge, true).cwiseAbs().maxCoeff(), 1e-10) << ridge;
  }
}

TEST(FitDescriptorRidge, IdentityWeightsGiveTheUnweightedFit) {
  Problem pr = RandomProblem(7, 2, 3, 3);
  for (auto& g : pr.gammas) g = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::MatrixXd a = FitDescriptorRidge(pr.phis, pr.alphas, &pr.gammas, 0.5);
  const Eigen::MatrixXd b = FitDescriptorRidge(pr.phis, pr.alphas, nullptr, 0.5);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(FitDescriptorRidge, RecoversALinearMapAndShrinksTowardTheMeanPolicy) {
  Problem pr = RandomProblem(10, 2, 2, 4);
  Eigen::MatrixXd w_true(2, 3);
  w_true << 1, -2, 0.5, 3, 0.25, -1;
  for (std::size_t t = 0; t < pr.phis.size(); ++t) {
    Eigen::VectorXd x(3);
    x << pr.phis[t], 1.0;
    pr.alphas[t] = w_true * x;
  }
  EXPECT_LT((FitDescriptorRidge(pr.phis, pr.alphas, &pr.gammas, 0.0) - w_true).cwiseAbs().maxCoeff(),
            1e-10);
  // An enormous ridge leaves only the unpenalised intercept: the mean alpha.
  const Eigen::MatrixXd w = FitDescriptorRidge(pr.phis, pr.alphas, nullptr, 1e12);
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(2);
  for (const auto& a : pr.alphas) mean += a / 10.0;
  EXPECT_LT(w.leftCols(2).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((w.col(2) - mean).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(FitDescriptorRidge, SingularWithoutRidgeIsAnInputError) {
  // Two tasks, two features: X'X of [phi; 1] (3 x 3) has rank 2.
  const Problem pr = RandomProblem(2, 2, 2, 5);
  EXPECT_THROW(FitDescriptorRidge(pr.phis, pr.alphas, nullptr, 0.0), InputError);
  EXPECT_NO_THROW(FitDescriptorRidge(pr.phis, pr.alphas, nullptr, 1e-3));
}

TEST(DescriptorRidge, LearnerDropsTheConstantFeatureAndKeepsTheLatestAlpha) {
  const Problem pr = RandomProblem(6, 2, 2, 6);
  LearnerContext ctx;
  ctx.policy_dim = 2;
  ctx.descriptor_dim = 3;
  ctx.descriptor_constant_features = 1;
  ctx.theta_init = Eigen::VectorXd::Zero(2);
  DescriptorRidgeOptions o;
  o.ridge = 0.1;
  o.gamma_weighted = true;
  DescriptorRidge learner(ctx, o);
  const Eigen::VectorXd stale = Eigen::VectorXd::Constant(2, 100.0);
  std::vector<Eigen::VectorXd> phi_c;
  for (int t = 0; t < 6; ++t) {
    Eigen::VectorXd phi(3);
    phi << pr.phis[t], 30.0;  // descriptor.constant = 30
    phi_c.push_back(phi);
    learner.Observe({t, stale, pr.gammas[t], phi_c[t]});  // a first visit, replaced below
  }
  for (int t = 0; t < 6; ++t) learner.Observe({t, pr.alphas[t], pr.gammas[t], phi_c[t]});
  EXPECT_FALSE(learner.ZeroShot(phi_c[0]).has_value()) << "no policy before the fit";
  learner.Finish();
  const Eigen::MatrixXd w = FitDescriptorRidge(pr.phis, pr.alphas, &pr.gammas, 0.1);
  EXPECT_EQ(learner.W(), w);
  const ZeroShotPolicy z = *learner.ZeroShot(phi_c[2]);
  EXPECT_EQ(z.theta, DescriptorRidgePolicy(w, pr.phis[2]));
  EXPECT_EQ(z.code.size(), 0);
  EXPECT_EQ(learner.Policy(2), z.theta);
  EXPECT_EQ(learner.Report()["train"].size(), 6u);
}

TEST(DescriptorRidge, RegistryEntryAndOptions) {
  const MethodInfo& info = Methods().Get("descriptor_ridge");
  EXPECT_TRUE(info.zero_shot);
  EXPECT_TRUE(info.uses_descriptors);
  EXPECT_FALSE(info.learning_curve);
  EXPECT_FALSE(info.tunable());
  EXPECT_EQ(info.options_section, "descriptor_ridge");
  MethodOptions options;
  options.descriptor_ridge.ridge = 2.5;
  LearnerContext ctx;
  ctx.policy_dim = 2;
  ctx.descriptor_dim = 1;
  ctx.theta_init = Eigen::VectorXd::Ones(2);
  const std::unique_ptr<Learner> learner = info.make(ctx, options);
  EXPECT_EQ(learner->Report()["ridge"], 2.5);
  EXPECT_EQ(learner->Policy(0), ctx.theta_init) << "theta_init before any observation";
}

}  // namespace
}  // namespace tadell
