// Tests of one policy-gradient learner on one task (docs/method.md, section 3): the
// update rule exactly, determinism under fixed streams, and that eNAC and
// REINFORCE learn sm with the first reproduction's settings.
#include "pg/policy_gradient.h"

#include <cstdint>
#include <cstring>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/check.h"
#include "core/rng.h"
#include "domains/domain.h"

namespace tadell {
namespace {

Task SmTask(std::uint64_t index) {
  const Domain& sm = GetDomain("sm");
  Rng rng = Rng::ForStream(7, {index});
  return SampleTask(sm.spec(), sm.spec().start_box, rng);
}

// The first reproduction's sm settings: sigma 0.5, eta 0.5, 20 trajectories of 100
// steps, steps normalised.
PgOptions SmOptions(const std::string& learner) {
  PgOptions pg;
  pg.learner = learner;
  pg.sigma = 0.5;
  pg.learning_rate = 0.5;
  pg.trajectories = 20;
  pg.normalize_step = true;
  return pg;
}

RolloutOptions Horizon100() {
  RolloutOptions o;
  o.horizon = 100;
  return o;
}

IterationStream StreamFor(std::uint64_t root, std::uint64_t task) {
  return [root, task](int i) {
    return Rng::ForStream(root, {task, static_cast<std::uint64_t>(i)});
  };
}

// theta <- theta + eta * step / ||step||: the move has length eta exactly.
TEST(PolicyGradientTest, NormalizedStepMovesThetaByLearningRate) {
  const Domain& sm = GetDomain("sm");
  const Task task = SmTask(0);
  for (const std::string learner : {"enac", "reinforce"}) {
    SCOPED_TRACE(learner);
    PgOptions pg = SmOptions(learner);
    pg.learning_rate = 0.37;
    const PolicyGradient pgl(sm, task, pg, Horizon100());
    Eigen::VectorXd theta = Eigen::Vector2d(-0.2, 0.1);
    for (int i = 0; i < 3; ++i) {
      const Eigen::VectorXd before = theta;
      Rng rng(100 + i);
      pgl.Iterate(theta, rng);
      EXPECT_NEAR((theta - before).norm(), 0.37, 1e-12);
    }
  }
}

// Without normalisation the step is exactly eta times the estimator's
// direction on the batch drawn from the same stream (with the learner's sigma
// and gamma, and the score accumulated), and Iterate returns that batch's
// mean per-step reward.
TEST(PolicyGradientTest, UnnormalizedStepIsLearningRateTimesEstimate) {
  const Domain& sm = GetDomain("sm");
  const Task task = SmTask(1);
  for (const std::string learner : {"enac", "reinforce"}) {
    SCOPED_TRACE(learner);
    PgOptions pg = SmOptions(learner);
    pg.normalize_step = false;
    pg.learning_rate = 0.01;
    pg.sigma = 0.3;
    pg.gamma = 0.97;
    RolloutOptions rollout = Horizon100();
    rollout.sigma = 9.0;               // overridden by pg.sigma
    rollout.gamma = 0.5;               // overridden by pg.gamma
    rollout.accumulate_score = false;  // the learner needs it, so turns it on
    const PolicyGradient pgl(sm, task, pg, rollout);
    const Eigen::VectorXd theta0 = Eigen::Vector2d(-1.0, -0.5);
    Eigen::VectorXd theta = theta0;
    Rng rng(7);
    const double mean_reward = pgl.Iterate(theta, rng);

    RolloutOptions same = Horizon100();
    same.sigma = pg.sigma;
    same.gamma = pg.gamma;
    same.accumulate_score = true;
    Rng replay(7);
    RolloutBatch batch;
    sm.Rollouts(task, theta0, same, pg.trajectories, replay, &batch);
    const Eigen::VectorXd expected = theta0 + pg.learning_rate * BaseLearners().Get(learner)(batch);
    EXPECT_EQ(theta, expected);
    EXPECT_EQ(mean_reward, batch.MeanAverageReward());
  }
}

// Every iteration draws from its own stream (STYLE: results never depend on
// scheduling), so two runs with the same streams agree to the bit, and a
// different root gives a different result.
TEST(PolicyGradientTest, SameStreamsGiveBitwiseIdenticalTheta) {
  const Domain& sm = GetDomain("sm");
  const Task task = SmTask(2);
  for (const std::string learner : {"enac", "reinforce"}) {
    SCOPED_TRACE(learner);
    const PolicyGradient a(sm, task, SmOptions(learner), Horizon100());
    const PolicyGradient b(sm, task, SmOptions(learner), Horizon100());
    Eigen::VectorXd theta_a = Eigen::VectorXd::Zero(2), theta_b = Eigen::VectorXd::Zero(2);
    Eigen::VectorXd theta_c = Eigen::VectorXd::Zero(2);
    a.Run(theta_a, 10, StreamFor(5, 2));
    b.Run(theta_b, 10, StreamFor(5, 2));
    a.Run(theta_c, 10, StreamFor(6, 2));
    ASSERT_EQ(theta_a.size(), theta_b.size());
    EXPECT_EQ(std::memcmp(theta_a.data(), theta_b.data(), sizeof(double) * theta_a.size()), 0)
        << theta_a.transpose() << " vs " << theta_b.transpose();
    EXPECT_NE(theta_a, theta_c);
  }
}

TEST(PolicyGradientTest, HessianIsGammaOfAFreshBatch) {
  const Domain& sm = GetDomain("sm");
  const Task task = SmTask(3);
  PgOptions pg = SmOptions("enac");
  pg.hessian = HessianForm::kDiagonal;
  pg.hessian_ridge = 1e-3;
  const PolicyGradient pgl(sm, task, pg, Horizon100());
  const Eigen::VectorXd theta = Eigen::Vector2d(-1.0, -1.0);
  Rng rng(9);
  const Eigen::MatrixXd gamma = pgl.Hessian(theta, rng);

  RolloutOptions same = Horizon100();
  same.sigma = pg.sigma;
  same.gamma = pg.gamma;
  Rng replay(9);
  RolloutBatch batch;
  sm.Rollouts(task, theta, same, pg.trajectories, replay, &batch);
  EXPECT_EQ(gamma, HessianGamma(batch, pg.sigma, 1, {.diagonal = true, .ridge = 1e-3}));
  // And that is the diagonal of Gamma (docs/method.md, Eq. 23) (sm has one action, so Gamma
  // is W / (N sigma^2)) plus the relative ridge, with zero off-diagonals.
  const Eigen::VectorXd diag =
      batch.weighted_xx.diagonal() / (pg.trajectories * pg.sigma * pg.sigma);
  ASSERT_GT(diag.minCoeff(), 0.0);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(gamma(i, i), diag[i] + 1e-3 * diag.mean(), 1e-12 * diag[i]);
  EXPECT_EQ(gamma(0, 1), 0.0);
  EXPECT_EQ(gamma(1, 0), 0.0);
}

// pg.hessian_horizon: 0 (the default) and the rollout's own horizon give the
// same Gamma bit for bit; 5 gives the Gamma of a batch of 5-step episodes
// (the PG-ELLA authors' setting) from the same stream.
TEST(PolicyGradientTest, HessianHorizonSetsTheEpisodeLengthOfTheGammaBatch) {
  const Domain& sm = GetDomain("sm");
  const Task task = SmTask(4);
  const Eigen::VectorXd theta = Eigen::Vector2d(-0.5, -0.3);
  const auto gamma_with = [&](int hessian_horizon, int horizon) {
    PgOptions pg = SmOptions("enac");
    pg.hessian_horizon = hessian_horizon;
    RolloutOptions o;
    o.horizon = horizon;
    Rng rng(12);
    return PolicyGradient(sm, task, pg, o).Hessian(theta, rng);
  };
  const Eigen::MatrixXd by_default = gamma_with(0, 100);
  const Eigen::MatrixXd explicit_h = gamma_with(100, 100);
  ASSERT_EQ(by_default.size(), explicit_h.size());
  EXPECT_EQ(std::memcmp(by_default.data(), explicit_h.data(), sizeof(double) * by_default.size()),
            0);
  const Eigen::MatrixXd short_batch = gamma_with(5, 100);
  EXPECT_EQ(short_batch, gamma_with(0, 5));
  EXPECT_GT((short_batch - by_default).cwiseAbs().maxCoeff(), 1e-3 * by_default.norm());
  // Only the Gamma batch is shortened: PG iterations keep the horizon.
  PgOptions pg = SmOptions("enac");
  pg.hessian_horizon = 5;
  Eigen::VectorXd a = theta, b = theta;
  PolicyGradient(sm, task, pg, Horizon100()).Run(a, 2, StreamFor(3, 4));
  PolicyGradient(sm, task, SmOptions("enac"), Horizon100()).Run(b, 2, StreamFor(3, 4));
  EXPECT_EQ(a, b);
}

// pg.gamma_weight: normalized gives the cost form over its mean diagonal.
TEST(PolicyGradientTest, NormalizedGammaIsTheCostFormOverItsMeanDiagonal) {
  const Domain& sm = GetDomain("sm");
  const Task task = SmTask(5);
  const Eigen::VectorXd theta = Eigen::Vector2d(-1.0, 0.2);
  PgOptions cost = SmOptions("enac"), normalized = SmOptions("enac");
  normalized.gamma_weight = GammaWeight::kNormalized;
  Rng rng_a(4), rng_b(4);
  const Eigen::MatrixXd g_cost = PolicyGradient(sm, task, cost, Horizon100()).Hessian(theta, rng_a);
  const Eigen::MatrixXd g_norm =
      PolicyGradient(sm, task, normalized, Horizon100()).Hessian(theta, rng_b);
  EXPECT_EQ(g_norm, Eigen::MatrixXd(g_cost / g_cost.diagonal().mean()));
  EXPECT_NEAR(g_norm.diagonal().mean(), 1.0, 1e-12);
}

TEST(PolicyGradientTest, UnknownLearnerIsAnInputError) {
  const Domain& sm = GetDomain("sm");
  const Task task = SmTask(0);
  PgOptions pg = SmOptions("natural-gradient-of-doom");
  EXPECT_THROW(PolicyGradient(sm, task, pg, Horizon100()), InputError);
}

// Learning on sm with the first reproduction's settings (a NumPy prototype: about
// -2.0 to -0.4 in 30 iterations). Each task is evaluated at theta = 0 and after 30
// iterations on the same evaluation stream (common random numbers), 100
// episodes each. Measured on 60 tasks (Release): eNAC improves the mean
// per-step reward by 68% on average and by at least 44% on every task;
// REINFORCE by 68% on average, at least 43% on every task. On the four tasks
// here eNAC gains 57% (-1.03 -> -0.44) and REINFORCE 56%. The assertions (every task improves; mean
// improvement > 30%) keep a wide margin and still fail for a learner that does not learn.
void ExpectLearnsSm(const std::string& learner) {
  const Domain& sm = GetDomain("sm");
  const int kTasks = 4;
  double before_sum = 0, after_sum = 0;
  for (int t = 0; t < kTasks; ++t) {
    const Task task = SmTask(t);
    const PolicyGradient pgl(sm, task, SmOptions(learner), Horizon100());
    Eigen::VectorXd theta = Eigen::VectorXd::Zero(2);
    Rng eval_before = Rng::ForStream(9, {static_cast<std::uint64_t>(t)});
    const double before = pgl.Evaluate(theta, 100, eval_before);
    pgl.Run(theta, 30, StreamFor(8, t));
    Rng eval_after = Rng::ForStream(9, {static_cast<std::uint64_t>(t)});
    const double after = pgl.Evaluate(theta, 100, eval_after);
    EXPECT_GT(after, before) << "task " << t << ": " << before << " -> " << after;
    before_sum += before;
    after_sum += after;
  }
  const double before = before_sum / kTasks, after = after_sum / kTasks;
  ASSERT_LT(before, 0.0);
  const double improvement = (after - before) / -before;
  EXPECT_GT(improvement, 0.3) << "mean per-step reward " << before << " -> " << after;
}

TEST(PolicyGradientTest, EnacLearnsSpringMassDamper) { ExpectLearnsSm("enac"); }

TEST(PolicyGradientTest, ReinforceLearnsSpringMassDamper) { ExpectLearnsSm("reinforce"); }

}  // namespace
}  // namespace tadell
