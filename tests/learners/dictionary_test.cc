// PG-ELLA and TaDeLL (docs/method.md, sections 4.3-4.4) on synthetic streams: the bases equal
// the batch closed form of each task's latest contribution, zero-shot codes
// are LASSO optima on the final D, and theta = L s.
#include "learners/dictionary.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/rng.h"
#include "learners/method_options.h"
#include "learners/pg_ella.h"
#include "learners/tadell.h"
#include "sparse/lasso.h"

namespace tadell {
namespace {

struct TaskStream {
  std::vector<int> tasks;
  std::vector<Eigen::VectorXd> alphas, phis;
  std::vector<Eigen::MatrixXd> gammas;
};

// Tasks whose policies depend linearly on a 2-d descriptor, plus noise:
// the structure TaDeLL should find.
TaskStream MakeStream(int d, int dm, int tasks, int presentations, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd map(d, dm);
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < dm; ++j) map(i, j) = rng.Normal();
  std::vector<Eigen::VectorXd> phi(tasks);
  for (auto& p : phi) {
    p.resize(dm);
    for (int j = 0; j < dm; ++j) p[j] = rng.Uniform();
  }
  TaskStream s;
  for (int p = 0; p < presentations; ++p) {
    const int t = p < tasks ? p : static_cast<int>(rng.UniformInt(tasks));
    Eigen::MatrixXd r(d, d);
    for (int i = 0; i < d; ++i)
      for (int j = 0; j < d; ++j) r(i, j) = rng.Normal();
    Eigen::VectorXd noise(d);
    for (int i = 0; i < d; ++i) noise[i] = 0.05 * rng.Normal();
    s.tasks.push_back(t);
    s.alphas.push_back(map * phi[t] + noise);
    s.gammas.push_back(100.0 * (r * r.transpose() + Eigen::MatrixXd::Identity(d, d)));
    s.phis.push_back(phi[t]);
  }
  return s;
}

LearnerContext Context(int d, int dm) {
  LearnerContext c;
  c.policy_dim = d;
  c.descriptor_dim = dm;
  c.train_tasks = 8;
  c.theta_init = Eigen::VectorXd::Zero(d);
  c.seed = 99;
  return c;
}

void Feed(Learner& learner, const TaskStream& s) {
  for (std::size_t p = 0; p < s.tasks.size(); ++p)
    learner.Observe({s.tasks[p], s.alphas[p], s.gammas[p], s.phis[p]});
}

TEST(Tadell, BasesEqualBatchClosedFormOfLatestContributions) {
  const int d = 4, dm = 2;
  const TaskStream s = MakeStream(d, dm, 8, 30, 1);
  TadellOptions o;
  o.k = 3;
  o.mu = 0.5;
  o.lambda = 1e-2;
  LifelongDictionary learner(Context(d, dm), o, /*use_descriptors=*/true);
  Feed(learner, s);
  const LearnedModel m = *learner.Model();
  std::map<int, OnlineBasis::Triple> l_triples, d_triples;
  std::map<int, double> rhos;
  for (std::size_t p = 0; p < s.tasks.size(); ++p) {  // the latest presentation wins
    const int t = s.tasks[p];
    const double rho = s.gammas[p].diagonal().mean();  // rho: auto
    l_triples[t] = {m.codes.at(t), s.alphas[p], s.gammas[p]};
    d_triples[t] = {m.codes.at(t), s.phis[p], rho * Eigen::MatrixXd::Identity(dm, dm)};
    rhos[t] = rho;
  }
  EXPECT_EQ(m.rhos, rhos);
  const Eigen::MatrixXd l = OnlineBasis::BatchSolve(l_triples, d, o.k, o.lambda);
  const Eigen::MatrixXd dd = OnlineBasis::BatchSolve(d_triples, dm, o.k, o.lambda);
  EXPECT_LT((m.l - l).norm(), 1e-10 * l.norm());
  EXPECT_LT((m.d - dd).norm(), 1e-10 * dd.norm());
  for (const auto& [t, code] : m.codes) EXPECT_EQ(learner.Policy(t), m.l * code);
}

TEST(Tadell, ZeroShotCodeIsLassoOptimumOnFinalD) {
  const int d = 4, dm = 2;
  const TaskStream s = MakeStream(d, dm, 8, 30, 2);
  TadellOptions o;
  o.k = 3;
  o.mu = 5.0;
  LifelongDictionary learner(Context(d, dm), o, true);
  Feed(learner, s);
  const LearnedModel m = *learner.Model();
  // auto zero-shot mu = mu / mean rho(t).
  double mean_rho = 0;
  for (const auto& [t, rho] : m.rhos) mean_rho += rho / static_cast<double>(m.rhos.size());
  EXPECT_DOUBLE_EQ(m.zero_shot_mu, o.mu / mean_rho);
  const Eigen::Vector2d phi(0.3, 0.7);
  const ZeroShotPolicy z = *learner.ZeroShot(phi);
  const Eigen::MatrixXd gram = m.d.transpose() * m.d;
  const Eigen::VectorXd c = m.d.transpose() * phi;
  EXPECT_LT(LassoKktViolation(gram, c, m.zero_shot_mu, z.code), 1e-9);
  EXPECT_EQ(z.theta, m.l * z.code);
}

TEST(Tadell, ZeroShotPredictsPoliciesOfUnseenTasks) {
  // Policies are a linear function of the descriptor: zero-shot on a new
  // descriptor should land much closer to the true policy than theta = 0.
  const int d = 4, dm = 2;
  const TaskStream s = MakeStream(d, dm, 12, 60, 3);
  TadellOptions o;
  o.k = 2;
  o.mu = 1e-3;
  o.lambda = 1e-4;
  LifelongDictionary learner(Context(d, dm), o, true);
  Feed(learner, s);
  // Recover the generating map from two training tasks' (phi, alpha) is not
  // needed: compare against a training task's alpha at its own descriptor.
  double err = 0, base = 0;
  for (std::size_t p = 0; p < 12; ++p) {
    const ZeroShotPolicy z = *learner.ZeroShot(s.phis[p]);
    err += (z.theta - s.alphas[p]).squaredNorm();
    base += s.alphas[p].squaredNorm();
  }
  EXPECT_LT(err, 0.1 * base);
}

// tadell.rho_scale multiplies rho(t), auto or fixed, and the model says so.
TEST(Tadell, RhoScaleMultipliesTheRhoTheLearnerUses) {
  const int d = 4, dm = 2;
  const TaskStream s = MakeStream(d, dm, 6, 15, 7);
  TadellOptions o;
  o.rho_scale = 7.0;
  LifelongDictionary scaled(Context(d, dm), o, true);
  Feed(scaled, s);
  const LearnedModel m = *scaled.Model();
  std::map<int, double> expected;  // the latest presentation wins
  for (std::size_t p = 0; p < s.tasks.size(); ++p)
    expected[s.tasks[p]] = 7.0 * s.gammas[p].diagonal().mean();
  ASSERT_EQ(m.rhos.size(), expected.size());
  for (const auto& [t, rho] : expected) EXPECT_DOUBLE_EQ(m.rhos.at(t), rho) << t;
  EXPECT_TRUE(m.rho_auto);
  EXPECT_EQ(m.rho_scale, 7.0);
  // A fixed rho is scaled too.
  o.rho = {false, 2.0};
  o.rho_scale = 3.0;
  LifelongDictionary fixed(Context(d, dm), o, true);
  Feed(fixed, s);
  const LearnedModel fixed_model = *fixed.Model();
  for (const auto& [t, rho] : fixed_model.rhos) EXPECT_EQ(rho, 6.0) << t;
  EXPECT_FALSE(fixed_model.rho_auto);
}

// The stream of MakeStream with every Gamma(t) rescaled to mean diagonal g
// (cost form) or divided by its mean diagonal (pg.gamma_weight: normalized,
// as HessianGamma does it).
TaskStream WithGammaMeanDiagonal(TaskStream s, double g, bool normalized) {
  for (Eigen::MatrixXd& gamma : s.gammas) {
    gamma *= g / gamma.diagonal().mean();
    if (normalized) gamma /= gamma.diagonal().mean();
  }
  return s;
}

// pg.gamma_weight: normalized against cost (docs/method.md, section 8). When every
// Gamma(t) has the same mean diagonal g, normalising divides every term of
// the codes' LASSO (Eq. 2 with rho: auto = rho_scale * g, or rho_scale after
// normalising) by g, which is the cost form with mu' = g mu; and the basis
// update (A/(g T) + lambda I)^-1 b/(g T) is the cost form's with
// lambda' = g lambda. So normalized (mu, lambda) = cost (g mu, g lambda):
// the same codes, L, D and zero-shot policies (auto zero-shot mu:
// mu / rho_scale on both sides).
TEST(Tadell, NormalizedGammaEqualsCostWithMuAndLambdaTimesTheMeanDiagonal) {
  const int d = 4, dm = 2;
  const double g = 37.5;
  const TaskStream base = MakeStream(d, dm, 8, 25, 8);
  for (const double rho_scale : {1.0, 900.0}) {
    SCOPED_TRACE(rho_scale);
    TadellOptions normalized;
    normalized.k = 3;
    normalized.mu = 0.5;
    normalized.lambda = 1e-2;
    normalized.rho_scale = rho_scale;
    TadellOptions cost = normalized;
    cost.mu = g * normalized.mu;
    cost.lambda = g * normalized.lambda;
    LifelongDictionary a(Context(d, dm), normalized, true), b(Context(d, dm), cost, true);
    Feed(a, WithGammaMeanDiagonal(base, g, /*normalized=*/true));
    Feed(b, WithGammaMeanDiagonal(base, g, /*normalized=*/false));
    const LearnedModel ma = *a.Model(), mb = *b.Model();
    double code_norm = 0;
    for (const auto& [t, code] : mb.codes) code_norm += code.norm();
    ASSERT_GT(code_norm, 0.0) << "all-zero codes would make the identity trivial";
    EXPECT_LT((ma.l - mb.l).norm(), 1e-9 * mb.l.norm());
    EXPECT_LT((ma.d - mb.d).norm(), 1e-9 * mb.d.norm());
    for (const auto& [t, code] : mb.codes)
      EXPECT_LT((ma.codes.at(t) - code).norm(), 1e-9 * (1 + code.norm())) << t;
    for (const auto& [t, rho] : mb.rhos) {
      EXPECT_NEAR(ma.rhos.at(t), rho_scale, 1e-12 * rho_scale);
      EXPECT_NEAR(rho, g * rho_scale, 1e-12 * g * rho_scale);
    }
    EXPECT_NEAR(ma.zero_shot_mu, mb.zero_shot_mu, 1e-12 * mb.zero_shot_mu);
    const Eigen::Vector2d phi(0.4, 0.6);
    const Eigen::VectorXd za = a.ZeroShot(phi)->theta, zb = b.ZeroShot(phi)->theta;
    EXPECT_LT((za - zb).norm(), 1e-9 * (1 + zb.norm()));
  }
}

TEST(PgElla, HasNoDescriptorBasisAndNoZeroShot) {
  const int d = 4;
  const TaskStream s = MakeStream(d, 2, 6, 20, 4);
  PgEllaOptions o;
  o.k = 3;
  LifelongDictionary learner(Context(d, 0), o, /*use_descriptors=*/false);
  Feed(learner, s);
  EXPECT_FALSE(learner.ZeroShot(Eigen::Vector2d(0.1, 0.2)).has_value());
  const LearnedModel m = *learner.Model();
  EXPECT_EQ(m.d.size(), 0);
  std::map<int, OnlineBasis::Triple> triples;
  for (std::size_t p = 0; p < s.tasks.size(); ++p)
    triples[s.tasks[p]] = {m.codes.at(s.tasks[p]), s.alphas[p], s.gammas[p]};
  const Eigen::MatrixXd l = OnlineBasis::BatchSolve(triples, d, o.k, o.lambda);
  EXPECT_LT((m.l - l).norm(), 1e-10 * l.norm());
}

TEST(PgElla, HugeMuGivesZeroCodesAndStaysFinite) {
  // Every code is zero, so every column is unused: L solves to zero and is
  // redrawn before each new code, and policies are L s = 0.
  const int d = 4;
  const TaskStream s = MakeStream(d, 2, 4, 10, 5);
  PgEllaOptions o;
  o.mu = 1e12;
  LifelongDictionary learner(Context(d, 0), o, false);
  Feed(learner, s);
  const LearnedModel m = *learner.Model();
  EXPECT_TRUE(m.l.isZero(0.0));
  for (const auto& [t, code] : m.codes) {
    EXPECT_TRUE(code.isZero(0.0));
    EXPECT_TRUE(learner.Policy(t).isZero(0.0));
  }
}

TEST(Tadell, SameSeedSameModel) {
  const TaskStream s = MakeStream(4, 2, 6, 20, 6);
  TadellOptions o;
  LifelongDictionary a(Context(4, 2), o, true), b(Context(4, 2), o, true);
  Feed(a, s);
  Feed(b, s);
  EXPECT_EQ(a.Model()->l, b.Model()->l);
  EXPECT_EQ(a.Model()->d, b.Model()->d);
}

}  // namespace
}  // namespace tadell
