// GO-MTL and TaDeMTL (docs/method.md, section 4.5): the alternating optimisation never
// increases its objective, on random problems and on a real lifelong stream,
// and its result is a fixed point of both blocks.
#include "learners/batch_dictionary.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/rng.h"
#include "rl/config.h"
#include "rl/descriptors.h"
#include "rl/protocol.h"
#include "learners/tademtl.h"
#include "sparse/lasso.h"

namespace tadell {
namespace {

LearnerContext Context(int d, int dm, std::uint64_t seed) {
  LearnerContext c;
  c.policy_dim = d;
  c.descriptor_dim = dm;
  c.theta_init = Eigen::VectorXd::Zero(d);
  c.seed = seed;
  return c;
}

void ExpectMonotone(const std::vector<double>& history) {
  ASSERT_GE(history.size(), 2u);
  for (std::size_t i = 1; i < history.size(); ++i)
    EXPECT_LE(history[i], history[i - 1] * (1 + 1e-12) + 1e-12)
        << "objective rose at alternation " << i << ": " << history[i - 1] << " -> " << history[i];
}

TEST(BatchDictionary, ObjectiveNeverIncreasesOnRandomProblems) {
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const bool descriptors = seed % 2 == 0;
    const int d = 4, dm = 3, tasks = 10;
    Rng rng(seed);
    TadeMtlOptions o;
    o.k = 3;
    o.mu = 0.5;
    o.lambda = 0.05;
    o.tolerance = 1e-14;  // run the full cap, to test every alternation
    o.max_iterations = 40;
    BatchDictionary learner(Context(d, dm, seed), o, descriptors);
    for (int t = 0; t < tasks; ++t) {
      Eigen::VectorXd alpha(d), phi(dm);
      Eigen::MatrixXd r(d, d);
      for (int i = 0; i < d; ++i) {
        alpha[i] = rng.Normal();
        for (int j = 0; j < d; ++j) r(i, j) = rng.Normal();
      }
      for (int i = 0; i < dm; ++i) phi[i] = rng.Uniform();
      const Eigen::MatrixXd gamma = r * r.transpose() + Eigen::MatrixXd::Identity(d, d);
      learner.Observe({t, alpha, gamma, phi});
    }
    learner.Finish();
    ExpectMonotone(learner.objective_history());
  }
}

TEST(BatchDictionary, ObjectiveNeverIncreasesOnARealStream) {
  // The (task, alpha, Gamma) stream of a small sm run, fed to both learners.
  ExperimentConfig config;
  config.domain.name = "sm";
  config.domain.horizon = 50;
  config.tasks = {6, 0, 0};
  config.pg.trajectories = 10;
  config.session_iterations = 5;
  const TrialTasks tasks = SampleTrialTasks(config, 0);
  const std::vector<int> schedule = LifelongSchedule(config.seed, 0, 6);
  const std::vector<Presentation> stream =
      RunSessions(config, 0, tasks.train, schedule, 1, nullptr);
  const DescriptorMap descriptors(GetDomain("sm").spec(), config.descriptor, tasks.train);
  for (bool with_descriptors : {false, true}) {
    TadeMtlOptions o;
    o.k = 2;
    o.mu = 1.0;
    o.tolerance = 1e-14;
    o.max_iterations = 30;
    BatchDictionary learner(Context(2, 3, 5), o, with_descriptors);
    for (const Presentation& p : stream)
      learner.Observe({p.task, p.alpha, p.gamma, descriptors.Phi(tasks.train[p.task])});
    learner.Finish();
    ExpectMonotone(learner.objective_history());
  }
}

// TaDeMTL with pg.gamma_weight: normalized against cost (docs/method.md, section 8):
// when every Gamma(t) has mean diagonal g, the cost objective J with
// (g mu, g lambda) is g times the normalized one with (mu, lambda) (rho:
// auto is g rho_scale against rho_scale), so both alternations take the
// same steps. Also: rho_scale multiplies every task's rho.
TEST(BatchDictionary, NormalizedGammaEqualsCostWithMuAndLambdaTimesTheMeanDiagonal) {
  const int d = 3, dm = 2, tasks = 7;
  const double g = 12.25;
  Rng rng(31);
  std::vector<Eigen::VectorXd> alphas, phis;
  std::vector<Eigen::MatrixXd> gammas;
  for (int t = 0; t < tasks; ++t) {
    Eigen::VectorXd alpha(d), phi(dm);
    Eigen::MatrixXd r(d, d);
    for (int i = 0; i < d; ++i) {
      alpha[i] = rng.Normal();
      for (int j = 0; j < d; ++j) r(i, j) = rng.Normal();
    }
    for (int i = 0; i < dm; ++i) phi[i] = rng.Uniform();
    Eigen::MatrixXd gamma = r * r.transpose() + Eigen::MatrixXd::Identity(d, d);
    gamma *= g / gamma.diagonal().mean();
    alphas.push_back(alpha);
    phis.push_back(phi);
    gammas.push_back(gamma);
  }
  TadeMtlOptions normalized;
  normalized.k = 2;
  normalized.mu = 0.3;
  normalized.lambda = 0.05;
  normalized.rho_scale = 4.0;
  normalized.tolerance = 1e-300;  // the cap decides, on both sides
  normalized.max_iterations = 25;
  TadeMtlOptions cost = normalized;
  cost.mu = g * normalized.mu;
  cost.lambda = g * normalized.lambda;
  BatchDictionary a(Context(d, dm, 3), normalized, true), b(Context(d, dm, 3), cost, true);
  for (int t = 0; t < tasks; ++t) {
    const Eigen::MatrixXd unit = gammas[t] / gammas[t].diagonal().mean();
    a.Observe({t, alphas[t], unit, phis[t]});
    b.Observe({t, alphas[t], gammas[t], phis[t]});
  }
  a.Finish();
  b.Finish();
  const LearnedModel ma = *a.Model(), mb = *b.Model();
  ASSERT_EQ(ma.objective.size(), mb.objective.size());
  for (std::size_t i = 0; i < ma.objective.size(); ++i)
    EXPECT_NEAR(g * ma.objective[i], mb.objective[i], 1e-9 * mb.objective[i]) << i;
  EXPECT_LT((ma.l - mb.l).norm(), 1e-9 * mb.l.norm());
  EXPECT_LT((ma.d - mb.d).norm(), 1e-9 * mb.d.norm());
  double code_norm = 0;
  for (const auto& [t, code] : mb.codes) {
    code_norm += code.norm();
    EXPECT_LT((ma.codes.at(t) - code).norm(), 1e-9 * (1 + code.norm())) << t;
  }
  ASSERT_GT(code_norm, 0.0) << "all-zero codes would make the identity trivial";
  for (int t = 0; t < tasks; ++t) {
    EXPECT_NEAR(ma.rhos.at(t), 4.0, 1e-12);
    EXPECT_DOUBLE_EQ(mb.rhos.at(t), 4.0 * gammas[t].diagonal().mean());
  }
  EXPECT_TRUE(mb.rho_auto);
  EXPECT_EQ(mb.rho_scale, 4.0);
  const Eigen::Vector2d phi(0.2, 0.9);
  EXPECT_LT((a.ZeroShot(phi)->theta - b.ZeroShot(phi)->theta).norm(),
            1e-9 * (1 + b.ZeroShot(phi)->theta.norm()));
}

TEST(BatchDictionary, ConvergesToTheClosedFormOfItsCodes) {
  // The alternation stops on its tolerance, well before the cap, and the
  // final L is the closed-form basis of the final codes.
  const int d = 3, dm = 2;
  Rng rng(77);
  TadeMtlOptions o;
  o.k = 2;
  o.mu = 0.2;
  o.lambda = 0.1;
  o.tolerance = 1e-9;
  o.max_iterations = 5000;
  BatchDictionary learner(Context(d, dm, 3), o, true);
  std::map<int, std::pair<Eigen::VectorXd, Eigen::MatrixXd>> data;
  for (int t = 0; t < 6; ++t) {
    Eigen::VectorXd alpha(d), phi(dm);
    for (int i = 0; i < d; ++i) alpha[i] = rng.Normal();
    for (int i = 0; i < dm; ++i) phi[i] = rng.Uniform();
    const Eigen::MatrixXd gamma = (1.0 + t) * Eigen::MatrixXd::Identity(d, d);
    learner.Observe({t, alpha, gamma, phi});
    data[t] = {alpha, gamma};
  }
  learner.Finish();
  const LearnedModel m = *learner.Model();
  std::map<int, OnlineBasis::Triple> triples;
  for (const auto& [t, ag] : data) triples[t] = {m.codes.at(t), ag.first, ag.second};
  const Eigen::MatrixXd l = OnlineBasis::BatchSolve(triples, d, o.k, o.lambda);
  EXPECT_LT((m.l - l).norm(), 1e-10 * (1 + l.norm()));
  EXPECT_LT(m.objective.size(), 5000u) << "should converge before the cap";
  // GO-MTL has no zero-shot policy; TaDeMTL's is L times a LASSO code on D.
  const ZeroShotPolicy z = *learner.ZeroShot(Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(z.theta, m.l * z.code);
  BatchDictionary go_mtl(Context(d, 0, 3), o, false);
  EXPECT_FALSE(go_mtl.ZeroShot(Eigen::Vector2d(0.5, 0.5)).has_value());
}

}  // namespace
}  // namespace tadell
