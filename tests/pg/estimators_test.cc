// Tests of the base policy-gradient estimators and the Hessian Gamma
// (docs/method.md, section 3) against independently computed answers:
//   - REINFORCE and eNAC against the gradient of the expected return obtained
//     by central finite differences with common random numbers on sm;
//   - both on synthetic batches whose answers are known in closed form;
//   - Gamma against the formula of docs/method.md, Eq. 23, recomputed from per-step trajectories.
#include "pg/estimators.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <unsupported/Eigen/KroneckerProduct>

#include "core/rng.h"
#include "domains/domain.h"

namespace tadell {
namespace {

double Cosine(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return a.dot(b) / (a.norm() * b.norm());
}

Eigen::MatrixXd RandomNormal(int rows, int cols, Rng& rng) {
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = rng.Normal();
  return m;
}

// A batch with only the fields the estimators read (reward_sum sets size()).
RolloutBatch SyntheticBatch(const Eigen::MatrixXd& psi, const Eigen::VectorXd& disc_return) {
  RolloutBatch b;
  b.psi = psi;
  b.disc_return = disc_return;
  b.reward_sum = disc_return;
  b.weighted_xx = Eigen::MatrixXd::Identity(1, 1);
  b.horizon = 1;
  return b;
}

// ---------------------------------------------------------------------------
// The independent gradient on sm.
//
// With gamma = 1 the estimators' psi_j and R_j are the undiscounted score sum
// and return, whose E[psi R] is the gradient of J(theta) = E[sum_h r_h]
// (docs/method.md, section 3). Rollouts draws its noise as a = Theta x + sigma * eps, so
// with the same Rng seed at theta + h e_i and theta - h e_i every episode sees
// the same start noise and the same eps: the sample-average return is then a
// smooth function of theta (the reparameterised, pathwise estimate of J) as
// long as no episode fails, and its central difference has far less
// variance than the score-function estimators under test. On sm the stable
// gains below never leave |p| <= 20; the helper asserts it.
// ---------------------------------------------------------------------------

constexpr int kGradientHorizon = 50;      // half the default: halves the cost, same physics
constexpr int kFdEpisodes = 1000;         // per evaluation; 4 evaluations per case (d = 2)
constexpr int kEstimatorEpisodes = 4000;  // the large batch the estimators see
constexpr double kFdStep = 1e-4;

struct SmCase {
  Task task;
  Eigen::VectorXd theta;
  std::uint64_t seed;
};

// Three sm tasks at three stable gains (theta = (K_p, K_v), F = K_p p + K_v v),
// from the zero policy to a well-damped one. The gradients point different
// ways: g_fd is about (-0.1, -9.9), (8.9, -34.3) and (0.93, -2.7).
std::vector<SmCase> SmCases() {
  const Domain& sm = GetDomain("sm");
  const double gains[3][2] = {{0.0, 0.0}, {-0.5, -0.5}, {-2.0, -3.0}};
  std::vector<SmCase> cases;
  for (int c = 0; c < 3; ++c) {
    Rng task_rng(static_cast<std::uint64_t>(c + 1));
    SmCase sc{SampleTask(sm.spec(), sm.spec().start_box, task_rng),
              Eigen::Vector2d(gains[c][0], gains[c][1]), static_cast<std::uint64_t>(100 + c)};
    cases.push_back(sc);
  }
  return cases;
}

RolloutOptions GradientRolloutOptions() {
  RolloutOptions o;
  o.horizon = kGradientHorizon;
  o.sigma = 0.5;  // the sm setting of the first reproduction
  o.gamma = 1.0;  // see above: makes E[psi R] the exact gradient of J
  return o;
}

double SampleMeanReturn(const Domain& domain, const Task& task, const Eigen::VectorXd& theta,
                        std::uint64_t seed) {
  Rng rng(seed);
  RolloutBatch batch;
  domain.Rollouts(task, theta, GradientRolloutOptions(), kFdEpisodes, rng, &batch);
  // A failure would change the number of draws and break the common random
  // numbers (and the smoothness in theta).
  EXPECT_EQ(batch.failures, 0);
  return batch.disc_return.mean();
}

// Central differences of the sample-average return with common random numbers.
Eigen::VectorXd FiniteDifferenceGradient(const Domain& domain, const SmCase& c) {
  const Eigen::Index d = c.theta.size();
  Eigen::VectorXd g(d);
  for (Eigen::Index i = 0; i < d; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(d);
    e[i] = kFdStep;
    g[i] = (SampleMeanReturn(domain, c.task, c.theta + e, c.seed) -
            SampleMeanReturn(domain, c.task, c.theta - e, c.seed)) /
           (2 * kFdStep);
  }
  return g;
}

RolloutBatch LargeBatch(const Domain& domain, const SmCase& c) {
  Rng rng(c.seed + 1000);  // independent of the finite-difference stream
  RolloutBatch batch;
  domain.Rollouts(c.task, c.theta, GradientRolloutOptions(), kEstimatorEpisodes, rng, &batch);
  return batch;
}

// Measured (these seeds): cos(REINFORCE, g_fd) >= 0.9993 and
// ||REINFORCE - g_fd|| / ||g_fd|| <= 0.067 on the three cases (<= 0.07 on
// 8 tasks x 4 gains tried); a finite-difference gradient from a second
// stream agrees with the first to cos >= 0.9997. The thresholds 0.9 and 0.25 therefore leave a wide
// margin for noise while still failing for a wrong sign, a missing 1/sigma^2 (a factor 4) or a
// wrong 1/N.
TEST(ReinforceTest, AgreesWithFiniteDifferenceGradientOnSm) {
  const Domain& sm = GetDomain("sm");
  for (const SmCase& c : SmCases()) {
    SCOPED_TRACE(testing::Message() << "theta = " << c.theta.transpose());
    const Eigen::VectorXd g_fd = FiniteDifferenceGradient(sm, c);
    const RolloutBatch batch = LargeBatch(sm, c);
    ASSERT_EQ(batch.failures, 0);
    const Eigen::VectorXd g = ReinforceGradient(batch);
    EXPECT_GT(Cosine(g, g_fd), 0.9) << "g = " << g.transpose() << ", g_fd = " << g_fd.transpose();
    EXPECT_LT((g - g_fd).norm() / g_fd.norm(), 0.25)
        << "g = " << g.transpose() << ", g_fd = " << g_fd.transpose();
  }
}

// eNAC's w estimates the natural gradient F^{-1} g (Peters & Schaal 2008):
// regressing R on [psi, 1] gives w = Cov(psi)^{-1} Cov(psi, R), and with
// E[psi] = 0 that is F^{-1} E[psi R] with F = E[psi psi'] the Fisher of the
// score sums. Measured: cos(w, F^{-1} g_fd) >= 0.9993 and relative error
// <= 0.038 on the three cases (<= 0.051 on 8 tasks x 4 gains tried).
TEST(EnacTest, AgreesWithNaturalFiniteDifferenceGradientOnSm) {
  const Domain& sm = GetDomain("sm");
  for (const SmCase& c : SmCases()) {
    SCOPED_TRACE(testing::Message() << "theta = " << c.theta.transpose());
    const Eigen::VectorXd g_fd = FiniteDifferenceGradient(sm, c);
    const RolloutBatch batch = LargeBatch(sm, c);
    ASSERT_EQ(batch.failures, 0);
    EnacInfo info;
    const Eigen::VectorXd w = EnacGradient(batch, &info);
    EXPECT_FALSE(info.ridged);
    const Eigen::MatrixXd fisher = batch.psi.transpose() * batch.psi / batch.size();
    const Eigen::VectorXd natural = fisher.ldlt().solve(g_fd);
    EXPECT_GT(Cosine(w, natural), 0.9)
        << "w = " << w.transpose() << ", F^-1 g = " << natural.transpose();
    EXPECT_LT((w - natural).norm() / natural.norm(), 0.25);
    // F is positive definite, so the natural gradient is an ascent direction.
    EXPECT_GT(w.dot(g_fd), 0.0);
    // The baseline v estimates E[R]: the batch's mean return, up to noise
    // (measured within 0.05%).
    EXPECT_NEAR(info.baseline, batch.disc_return.mean(), 0.01 * std::abs(batch.disc_return.mean()));
  }
}

// ---------------------------------------------------------------------------
// eNAC on exact synthetic data: R_j = psi_j' w + v with no noise, so least
// squares must return w and v to rounding.
// ---------------------------------------------------------------------------

TEST(EnacTest, RecoversExactLinearModel) {
  Rng rng(11);
  const int n = 40, d = 3;
  Eigen::MatrixXd psi = RandomNormal(n, d, rng);
  psi.col(0).array() += 0.7;  // non-zero column means: the intercept must absorb them
  const Eigen::Vector3d w_true(1.5, -2.0, 0.25);
  const double v_true = -7.5;
  const Eigen::VectorXd ret = (psi * w_true).array() + v_true;
  EnacInfo info;
  const Eigen::VectorXd w = EnacGradient(SyntheticBatch(psi, ret), &info);
  EXPECT_FALSE(info.ridged);
  for (int i = 0; i < d; ++i) EXPECT_NEAR(w[i], w_true[i], 1e-9 * std::abs(w_true[i]));
  EXPECT_NEAR(info.baseline, v_true, 1e-9 * std::abs(v_true));
}

// Columns whose scales differ by 1e8 (as psi components do when state
// coordinates have very different magnitudes): unscaled, the normal equations
// would have condition number ~1e16 and fall into the ridge; eNAC's
// unit-standard-deviation scaling (docs/method.md, section 3.3) keeps the system well
// conditioned, so the solution stays exact to rounding and no ridge is used.
TEST(EnacTest, ColumnScalingHandlesWildlyDifferentScales) {
  Rng rng(12);
  const int n = 60, d = 3;
  const Eigen::Vector3d scales(1e-4, 1.0, 1e4);
  Eigen::MatrixXd psi = RandomNormal(n, d, rng) * scales.asDiagonal();
  psi.col(2).array() += 3e4;  // a mean of three standard deviations
  // Each column contributes O(1) to the return: w_i * scale_i ~ 1.
  const Eigen::Vector3d w_true(2e4, -3.0, 5e-4);
  const double v_true = 12.0;
  const Eigen::VectorXd ret = (psi * w_true).array() + v_true;
  EnacInfo info;
  const Eigen::VectorXd w = EnacGradient(SyntheticBatch(psi, ret), &info);
  EXPECT_FALSE(info.ridged);
  for (int i = 0; i < d; ++i)
    EXPECT_NEAR(w[i], w_true[i], 1e-9 * std::abs(w_true[i])) << "i = " << i;
  EXPECT_NEAR(info.baseline, v_true, 1e-9 * std::abs(v_true));
}

// Fewer episodes than unknowns (N < d + 1): the system is singular, so the
// ridge fallback must be used and reported and the answer must be finite.
TEST(EnacTest, RidgeWhenFewerEpisodesThanUnknowns) {
  Rng rng(13);
  const int d = 4;
  for (int n : {1, 2, 4}) {
    SCOPED_TRACE(testing::Message() << "N = " << n);
    const Eigen::MatrixXd psi = RandomNormal(n, d, rng);
    const Eigen::VectorXd ret = RandomNormal(n, 1, rng);
    EnacInfo info;
    const Eigen::VectorXd w = EnacGradient(SyntheticBatch(psi, ret), &info);
    EXPECT_TRUE(info.ridged);
    EXPECT_EQ(w.size(), d);
    EXPECT_TRUE(w.allFinite());
    EXPECT_TRUE(std::isfinite(info.baseline));
  }
}

// Collinear score columns (many episodes, but a rank-deficient design): the
// condition test must trigger the ridge, and the ridged solution must still
// fit the exact data closely (the ridge is only 1e-6 of the largest
// eigenvalue).
TEST(EnacTest, RidgeWhenScoresAreCollinear) {
  Rng rng(14);
  const int n = 50;
  Eigen::MatrixXd psi(n, 2);
  psi.col(0) = RandomNormal(n, 1, rng);
  psi.col(1) = -2.0 * psi.col(0);
  const Eigen::VectorXd ret = (3.0 * psi.col(0)).array() - 1.0;
  EnacInfo info;
  const Eigen::VectorXd w = EnacGradient(SyntheticBatch(psi, ret), &info);
  EXPECT_TRUE(info.ridged);
  ASSERT_TRUE(w.allFinite());
  const Eigen::VectorXd fit = (psi * w).array() + info.baseline;
  EXPECT_LT((fit - ret).norm() / ret.norm(), 1e-4);
}

// ---------------------------------------------------------------------------
// REINFORCE on synthetic data against a direct implementation of docs/method.md, Eq. 22.
// ---------------------------------------------------------------------------

TEST(ReinforceTest, MatchesDirectImplementation) {
  Rng rng(21);
  const int n = 37, d = 3;
  Eigen::MatrixXd psi = RandomNormal(n, d, rng);
  psi.col(1) *= 50.0;
  Eigen::VectorXd ret(n);
  for (int j = 0; j < n; ++j) ret[j] = -100.0 + 10.0 * rng.Normal() + 3.0 * psi(j, 0);
  const Eigen::VectorXd g = ReinforceGradient(SyntheticBatch(psi, ret));
  ASSERT_EQ(g.size(), d);
  for (int i = 0; i < d; ++i) {
    // b_i = sum_j psi_ji^2 R_j / sum_j psi_ji^2, g_i = (1/N) sum_j psi_ji (R_j - b_i).
    double num = 0, den = 0;
    for (int j = 0; j < n; ++j) {
      num += psi(j, i) * psi(j, i) * ret[j];
      den += psi(j, i) * psi(j, i);
    }
    const double b = num / den;
    double gi = 0;
    for (int j = 0; j < n; ++j) gi += psi(j, i) * (ret[j] - b);
    gi /= n;
    EXPECT_NEAR(g[i], gi, 1e-12 * (std::abs(gi) + 1.0)) << "i = " << i;
  }
}

// A constant return carries no information about the policy: the baseline
// b_i equals it and the gradient vanishes. A zero psi column (a state
// coordinate that is always 0) must give 0, not NaN.
TEST(ReinforceTest, ConstantReturnAndZeroScoreColumnGiveZero) {
  Rng rng(22);
  const int n = 25;
  Eigen::MatrixXd psi = RandomNormal(n, 3, rng);
  psi.col(2).setZero();
  const Eigen::VectorXd ret = Eigen::VectorXd::Constant(n, -42.0);
  const Eigen::VectorXd g = ReinforceGradient(SyntheticBatch(psi, ret));
  ASSERT_TRUE(g.allFinite());
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(g[2], 0.0);
}

// ---------------------------------------------------------------------------
// The Hessian Gamma (docs/method.md, section 3.5; PG-ELLA section 4.2).
// ---------------------------------------------------------------------------

// A hand-made batch for a policy with 2 actions and 3 state coordinates.
RolloutBatch TwoActionBatch() {
  RolloutBatch b;
  b.reward_sum = Eigen::Vector4d(-3.0, -1.0, -2.5, -0.5);  // N = 4
  b.psi = Eigen::MatrixXd::Zero(4, 6);
  b.disc_return = b.reward_sum;
  b.horizon = 10;
  Rng rng(31);
  const Eigen::MatrixXd a = RandomNormal(3, 5, rng);
  b.weighted_xx = a * a.transpose();  // a positive definite sum of x x'
  return b;
}

TEST(HessianGammaTest, HasIdentityKronBlockStructureForTwoActions) {
  const RolloutBatch b = TwoActionBatch();
  const double sigma = 0.3;
  const Eigen::MatrixXd gamma =
      HessianGamma(b, sigma, /*action_dim=*/2, {.diagonal = false, .ridge = 0.0});
  ASSERT_EQ(gamma.rows(), 6);
  ASSERT_EQ(gamma.cols(), 6);
  // Action-major theta (docs/method.md, section 1): block (j, j) is action j's gains, and the
  // actions' noises are independent, so the cross blocks are zero.
  const Eigen::MatrixXd expected =
      Eigen::kroneckerProduct(Eigen::MatrixXd::Identity(2, 2), b.weighted_xx).eval() /
      (b.size() * sigma * sigma);
  EXPECT_LT((gamma - expected).cwiseAbs().maxCoeff(), 1e-14 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ(gamma.block(0, 3, 3, 3).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(gamma.block(3, 0, 3, 3).cwiseAbs().maxCoeff(), 0.0);
}

TEST(HessianGammaTest, IsSymmetricEvenFromAsymmetricData) {
  RolloutBatch b = TwoActionBatch();
  b.weighted_xx(0, 1) += 1e-3;  // rounding in a sum of x x' can break symmetry
  const Eigen::MatrixXd gamma = HessianGamma(b, 0.5, 2, {});
  for (int i = 0; i < gamma.rows(); ++i)
    for (int j = 0; j < gamma.cols(); ++j) EXPECT_EQ(gamma(i, j), gamma(j, i));
}

// The ridge makes a rank-deficient Gamma (every x_h on one line) positive
// definite, and it is exactly ridge * mean(diag(Gamma)) on the diagonal.
TEST(HessianGammaTest, RidgeIsRelativeToMeanDiagonalAndMakesItPositiveDefinite) {
  RolloutBatch b = TwoActionBatch();
  const Eigen::Vector3d x(1.0, -2.0, 0.5);
  b.weighted_xx = 7.0 * x * x.transpose();  // rank 1
  const double ridge = 1e-3;
  const Eigen::MatrixXd bare = HessianGamma(b, 0.5, 2, {.diagonal = false, .ridge = 0.0});
  const Eigen::MatrixXd ridged = HessianGamma(b, 0.5, 2, {.diagonal = false, .ridge = ridge});
  const double shift = ridge * bare.diagonal().mean();
  const Eigen::MatrixXd diff = ridged - bare;
  EXPECT_LT((diff - shift * Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(),
            1e-15 * bare.norm());
  const Eigen::VectorXd bare_eig =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(bare).eigenvalues();
  const Eigen::VectorXd ridged_eig =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(ridged).eigenvalues();
  EXPECT_LT(bare_eig.minCoeff(), 1e-12 * bare_eig.maxCoeff());  // singular without the ridge
  EXPECT_GT(ridged_eig.minCoeff(), 0.99 * shift);               // at least the shift with it
}

TEST(HessianGammaTest, DiagonalOptionKeepsOnlyTheDiagonal) {
  const RolloutBatch b = TwoActionBatch();
  const HessianOptions full{.diagonal = false, .ridge = 1e-4};
  const HessianOptions diag{.diagonal = true, .ridge = 1e-4};
  const Eigen::MatrixXd g_full = HessianGamma(b, 0.5, 2, full);
  const Eigen::MatrixXd g_diag = HessianGamma(b, 0.5, 2, diag);
  ASSERT_GT(g_full.block(0, 1, 1, 2).cwiseAbs().maxCoeff(), 0.0);  // the full one has off-diagonals
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      if (i == j)
        EXPECT_DOUBLE_EQ(g_diag(i, i), g_full(i, i));  // same diagonal, hence same ridge
      else
        EXPECT_EQ(g_diag(i, j), 0.0);
    }
}

// pg.gamma_weight: normalized (docs/method.md, section 8): the cost form divided by
// its mean diagonal, after the ridge, so its mean diagonal is 1 whatever the
// task's cost; a batch with 100 times the cost gives the same matrix.
TEST(HessianGammaTest, NormalizedHasUnitMeanDiagonalAndForgetsTheCost) {
  const RolloutBatch b = TwoActionBatch();
  for (const bool diagonal : {false, true}) {
    SCOPED_TRACE(diagonal);
    const HessianOptions cost{.diagonal = diagonal, .ridge = 1e-4};
    const HessianOptions normalized{.diagonal = diagonal, .ridge = 1e-4, .normalize = true};
    const Eigen::MatrixXd g_cost = HessianGamma(b, 0.5, 2, cost);
    const Eigen::MatrixXd g_norm = HessianGamma(b, 0.5, 2, normalized);
    ASSERT_GT(std::abs(g_cost.diagonal().mean() - 1.0), 0.1);  // a case that tests something
    EXPECT_NEAR(g_norm.diagonal().mean(), 1.0, 1e-12);
    EXPECT_EQ(g_norm, Eigen::MatrixXd(g_cost / g_cost.diagonal().mean()));
    RolloutBatch costly = b;
    costly.weighted_xx *= 100.0;  // every episode's -sum r 100 times larger
    const Eigen::MatrixXd g_costly = HessianGamma(costly, 0.5, 2, normalized);
    EXPECT_LT((g_costly - g_norm).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_GT((HessianGamma(costly, 0.5, 2, cost) - g_cost).cwiseAbs().maxCoeff(), 1.0);
  }
}

// Replays a Rollouts batch step by step with Domain::SimulatePolicy. Episode
// e of a batch draws from its own stream Rng::ForStream(key, {e}), key the
// batch stream's next NextU64() (domain.h): one normal per state coordinate
// for the start noise, then one per action coordinate per step (a = Theta x +
// sigma * eps); with start_noise = 0 the start is exactly x0 and
// SimulatePolicy, given that stream advanced past the start draws, draws the
// same eps in the same order, so it reproduces each episode.
std::vector<Trajectory> ReplayEpisodes(const Domain& domain, const Task& task,
                                       const Eigen::VectorXd& theta, const RolloutOptions& o,
                                       int episodes, std::uint64_t seed) {
  const std::uint64_t key = Rng(seed).NextU64();
  std::vector<Trajectory> out;
  for (int e = 0; e < episodes; ++e) {
    Rng rng = Rng::ForStream(key, {static_cast<std::uint64_t>(e)});
    for (int i = 0; i < domain.spec().state_dim(); ++i) rng.Normal();  // the start noise
    out.push_back(domain.SimulatePolicy(task, task.x0, theta, o.sigma, o.horizon, o.reward, rng));
  }
  return out;
}

// A step took an action unless the episode had already failed (SimulatePolicy
// marks those rows with a NaN action).
bool TookAction(const Trajectory& t, int h) { return t.actions.row(h).allFinite(); }

// Gamma is recomputed from docs/method.md, Eq. 23,
//   (1/N) sum_j (-sum_h r_h^j) (1/sigma^2) sum_h (I_da kron x_h x_h'),
// on the per-step data of every episode, for every registered domain (with a
// zero policy the cart-pole falls, so its episodes exercise the failure tail:
// r_fail for the remaining steps, no more x_h x_h' terms).
TEST(HessianGammaTest, MatchesSpecFormulaOnReplayedTrajectories) {
  for (const auto& entry : Domains().entries()) {
    const Domain& domain = *entry.value;
    SCOPED_TRACE(entry.name);
    const int ds = domain.spec().state_dim(), da = domain.spec().action_dim();
    Rng task_rng(41);
    const Task task = SampleTask(domain.spec(), domain.spec().start_box, task_rng);
    const Eigen::VectorXd theta = Eigen::VectorXd::Zero(domain.spec().policy_dim());
    RolloutOptions o;
    o.start_noise = 0.0;
    o.sigma = 0.5;
    const int n = 6;
    const std::uint64_t seed = 42;
    Rng rng(seed);
    RolloutBatch batch;
    domain.Rollouts(task, theta, o, n, rng, &batch);
    const HessianOptions options{.diagonal = false, .ridge = 1e-6};
    const Eigen::MatrixXd gamma = HessianGamma(batch, o.sigma, da, options);

    const std::vector<Trajectory> episodes = ReplayEpisodes(domain, task, theta, o, n, seed);
    Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(ds * da, ds * da);
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(da, da);
    for (const Trajectory& t : episodes) {
      const double weight = -t.rewards.sum();
      Eigen::MatrixXd sum_kron = Eigen::MatrixXd::Zero(ds * da, ds * da);
      for (int h = 0; h < o.horizon; ++h) {
        if (!TookAction(t, h)) continue;
        const Eigen::VectorXd x = t.states.row(h).transpose();
        sum_kron += Eigen::kroneckerProduct(identity, (x * x.transpose()).eval()).eval();
      }
      expected += weight / (o.sigma * o.sigma) * sum_kron;
    }
    expected /= n;
    expected.diagonal().array() += options.ridge * expected.diagonal().mean();
    EXPECT_LT((gamma - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());

    // Rewards are negative, so Gamma is positive definite (plus the ridge).
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gamma).eigenvalues();
    EXPECT_GT(eig.minCoeff(), 0.0);
  }
}

// The same replay checks the estimators' inputs against their definitions in
// docs/method.md, section 3: psi_j = sum_h gamma^h (a_h - Theta x_h) x_h / sigma^2 in the
// action-major layout, R_j = sum_h gamma^h r_h over all H rewards (r_fail for
// every step after a failure, docs/method.md, section 2.1), reward_sum = sum_h r_h.
TEST(ReinforceTest, BatchScoresAndReturnsMatchSpecDefinitions) {
  for (const auto& entry : Domains().entries()) {
    const Domain& domain = *entry.value;
    SCOPED_TRACE(entry.name);
    const int ds = domain.spec().state_dim(), da = domain.spec().action_dim();
    Rng task_rng(51);
    const Task task = SampleTask(domain.spec(), domain.spec().start_box, task_rng);
    Eigen::VectorXd theta(domain.spec().policy_dim());
    for (int i = 0; i < theta.size(); ++i) theta[i] = -0.3 * (i + 1);
    RolloutOptions o;
    o.start_noise = 0.0;
    o.sigma = 0.4;
    o.gamma = 0.9;  // far from 1 so a wrong power of gamma shows
    const int n = 5;
    Rng rng(52);
    RolloutBatch batch;
    domain.Rollouts(task, theta, o, n, rng, &batch);
    const std::vector<Trajectory> episodes = ReplayEpisodes(domain, task, theta, o, n, 52);
    Eigen::MatrixXd gain(da, ds);
    for (int j = 0; j < da; ++j)
      for (int i = 0; i < ds; ++i) gain(j, i) = theta[j * ds + i];
    long failures = 0;
    for (int e = 0; e < n; ++e) {
      const Trajectory& t = episodes[e];
      Eigen::VectorXd psi = Eigen::VectorXd::Zero(ds * da);
      double disc = 0, discount = 1;
      for (int h = 0; h < o.horizon; ++h) {
        if (TookAction(t, h)) {
          const Eigen::VectorXd x = t.states.row(h).transpose();
          const Eigen::VectorXd eps = t.actions.row(h).transpose() - gain * x;
          for (int j = 0; j < da; ++j)
            psi.segment(j * ds, ds) += discount * eps[j] / (o.sigma * o.sigma) * x;
        }
        disc += discount * t.rewards[h];
        discount *= o.gamma;
      }
      failures += t.failed_at >= 0;
      for (int i = 0; i < ds * da; ++i)
        EXPECT_NEAR(batch.psi(e, i), psi[i], 1e-9 * std::max(1.0, std::abs(psi[i])));
      EXPECT_NEAR(batch.disc_return[e], disc, 1e-9 * std::max(1.0, std::abs(disc)));
      EXPECT_NEAR(batch.reward_sum[e], t.rewards.sum(),
                  1e-9 * std::max(1.0, std::abs(t.rewards.sum())));
    }
    EXPECT_EQ(batch.failures, failures);
  }
}

TEST(ReinforceTest, BothBaseLearnersAreRegistered) {
  EXPECT_TRUE(BaseLearners().Contains("enac"));
  EXPECT_TRUE(BaseLearners().Contains("reinforce"));
  EXPECT_EQ(BaseLearners().Get("reinforce"), &ReinforceGradient);
}

}  // namespace
}  // namespace tadell
