// Exact tests of the spring-mass-damper (docs/method.md, section 2.3):
//   pdot = v, vdot = (F - k p - d v) / m, dt = 0.05, failure |p| > 20.
// The system is linear, so RK4's behaviour is known in closed form: these
// tests compare against exact answers, not just against tolerances.
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/rng.h"
#include "domain_test_util.h"
#include "domains/domain.h"

namespace tadell {
namespace {

using domain_test::FiniteDifferenceLinearization;
using domain_test::MakeTask;
using domain_test::MatricesNear;
using domain_test::Rk4Step;

const Domain& Sm() { return GetDomain("sm"); }

Task SmTask(double m, double d, double k, double p0 = 1.0, double v0 = 0.0) {
  return MakeTask({m, d, k}, Eigen::Vector2d(p0, v0));
}

double SpringEnergy(const Task& t, const Eigen::VectorXd& x) {
  const double m = t.params[0], k = t.params[2];
  return 0.5 * m * x[1] * x[1] + 0.5 * k * x[0] * x[0];
}

Eigen::VectorXd Vec1(double a) { return Eigen::VectorXd::Constant(1, a); }

// Exact solution under a constant force: x(t) = x_ss + e^{At} (x0 - x_ss),
// x_ss = (F/k, 0). A = [0 1; -k/m -d/m] is underdamped on the whole parameter
// range (d^2 < 4 k m), eigenvalues alpha +- i beta, and
// e^{At} = e^{alpha t} (cos(beta t) I + sin(beta t)/beta (A - alpha I)).
Eigen::Vector2d ClosedForm(double m, double d, double k, double force, const Eigen::Vector2d& x0,
                           double t) {
  Eigen::Matrix2d a;
  a << 0.0, 1.0, -k / m, -d / m;
  const double alpha = -d / (2 * m);
  const double beta = std::sqrt(k / m - alpha * alpha);
  const Eigen::Matrix2d exp_at =
      std::exp(alpha * t) * (std::cos(beta * t) * Eigen::Matrix2d::Identity() +
                             std::sin(beta * t) / beta * (a - alpha * Eigen::Matrix2d::Identity()));
  const Eigen::Vector2d x_ss(force / k, 0.0);
  return x_ss + exp_at * (x0 - x_ss);
}

TEST(SmTest, DerivativeIsTheSpecEquation) {
  Rng rng(11);
  for (int n = 0; n < 20; ++n) {
    const double m = rng.Uniform(0.5, 5), d = rng.Uniform(0.01, 0.2), k = rng.Uniform(1, 10);
    const Eigen::Vector2d x(rng.Uniform(-5, 5), rng.Uniform(-5, 5));
    const double force = rng.Uniform(-10, 10);
    const Eigen::VectorXd dx = Sm().Derivative(SmTask(m, d, k), x, Vec1(force));
    ASSERT_EQ(dx.size(), 2);
    EXPECT_DOUBLE_EQ(dx[0], x[1]);
    EXPECT_NEAR(dx[1], (force - k * x[0] - d * x[1]) / m, 1e-13 * (1 + std::abs(dx[1])));
  }
}

TEST(SmTest, StepIsRk4OfDerivative) {
  const Task t = SmTask(1.3, 0.07, 4.2);
  const Eigen::Vector2d x(0.8, -1.1);
  EXPECT_TRUE(
      MatricesNear(Sm().Step(t, x, Vec1(0.6)), Rk4Step(Sm(), t, x, Vec1(0.6), 0.05), 1e-14));
}

// For the undamped, unforced spring, w = v - i omega p obeys w' = -i omega w,
// and RK4 multiplies w by R(z) = 1 - z^2/2 + z^4/24 - i (z - z^3/6),
// z = omega dt, at every step. So after N steps the energy
// E = m v^2/2 + k p^2/2 = (m/2) |w|^2 is exactly E0 |R|^(2N), with
// |R|^2 = 1 - z^6/72 + z^8/576: RK4 loses energy at O(dt^6) per step.
TEST(SmTest, UndampedUnforcedEnergyFollowsTheRk4AmplificationFactor) {
  for (const auto& [m, k] : {std::pair{2.0, 8.0}, std::pair{0.5, 10.0}, std::pair{5.0, 1.0}}) {
    const Task t = SmTask(m, 0.0, k, 1.5, -0.5);
    const double e0 = SpringEnergy(t, t.x0);
    const double z = std::sqrt(k / m) * 0.05;
    const double r2 = 1 - std::pow(z, 6) / 72 + std::pow(z, 8) / 576;
    Eigen::VectorXd x = t.x0;
    const int steps = 400;  // 20 s, several periods
    for (int h = 0; h < steps; ++h) x = Sm().Step(t, x, Vec1(0.0));
    const double e = SpringEnergy(t, x);
    EXPECT_NEAR(e / e0, std::pow(r2, steps), 1e-12) << "m=" << m << " k=" << k;
    EXPECT_LT(e, e0);                // RK4 is dissipative here...
    EXPECT_LT((e0 - e) / e0, 1e-3);  // ...but only at RK4 accuracy
  }
}

// Halving dt must shrink the energy error by about 2^5 (drift O(dt^5) over a
// fixed time, from the O(dt^6) per-step loss above); anything below 10 means
// the integrator is not fourth order.
TEST(SmTest, EnergyErrorShrinksFourthOrderWhenDtIsHalved) {
  const Task t = SmTask(0.5, 0.0, 10.0, 2.0, 1.0);  // the stiffest spring
  const double e0 = SpringEnergy(t, t.x0);
  auto energy_error = [&](double dt, int steps) {
    Eigen::VectorXd x = t.x0;
    for (int h = 0; h < steps; ++h) x = Rk4Step(Sm(), t, x, Vec1(0.0), dt);
    return std::abs(SpringEnergy(t, x) - e0) / e0;
  };
  const double coarse = energy_error(0.05, 200);
  const double fine = energy_error(0.025, 400);
  EXPECT_GT(coarse, 1e-9);  // the error is truncation, not rounding
  EXPECT_GT(coarse / fine, 10.0) << coarse << " vs " << fine;
}

// With damping and a constant force, Step's trajectory must follow the exact
// solution to RK4 accuracy, and the error must drop by ~16 when dt halves.
TEST(SmTest, DampedForcedStepFollowsClosedForm) {
  Rng rng(5);
  for (int n = 0; n < 5; ++n) {
    const double m = rng.Uniform(0.5, 5), d = rng.Uniform(0.01, 0.2), k = rng.Uniform(1, 10);
    const double force = rng.Uniform(-3, 3);
    const Eigen::Vector2d x0(rng.Uniform(0, 2), rng.Uniform(0, 2));
    const Task t = SmTask(m, d, k, x0[0], x0[1]);
    auto max_error = [&](double dt, int steps, bool use_step) {
      Eigen::VectorXd x = x0;
      double err = 0;
      for (int h = 1; h <= steps; ++h) {
        x = use_step ? Sm().Step(t, x, Vec1(force)) : Rk4Step(Sm(), t, x, Vec1(force), dt);
        err = std::max(err, (x - ClosedForm(m, d, k, force, x0, h * dt)).cwiseAbs().maxCoeff());
      }
      return err;
    };
    const double coarse = max_error(0.05, 100, true);
    const double fine = max_error(0.025, 200, false);
    EXPECT_LT(coarse, 1e-3);
    EXPECT_GT(coarse / fine, 10.0) << coarse << " vs " << fine;
  }
}

TEST(SmTest, LinearizeIsTheExactSystemMatrix) {
  Rng rng(3);
  for (int n = 0; n < 10; ++n) {
    const double m = rng.Uniform(0.5, 5), d = rng.Uniform(0.01, 0.2), k = rng.Uniform(1, 10);
    const Task t = SmTask(m, d, k);
    const Linearization lin = Sm().Linearize(t);
    Eigen::MatrixXd a(2, 2), b(2, 1);
    a << 0, 1, -k / m, -d / m;
    b << 0, 1 / m;
    EXPECT_TRUE(MatricesNear(lin.A, a, 1e-14));
    EXPECT_TRUE(MatricesNear(lin.B, b, 1e-14));
    const Linearization fd = FiniteDifferenceLinearization(Sm(), t);
    EXPECT_TRUE(MatricesNear(lin.A, fd.A, 1e-6));
    EXPECT_TRUE(MatricesNear(lin.B, fd.B, 1e-6));
    // Linear system: the linearisation holds everywhere, not just at 0.
    const Eigen::Vector2d x(rng.Uniform(-10, 10), rng.Uniform(-10, 10));
    const Eigen::VectorXd u = Vec1(rng.Uniform(-10, 10));
    EXPECT_TRUE(MatricesNear(Sm().Derivative(t, x, u), lin.A * x + lin.B * u, 1e-13));
  }
}

TEST(SmTest, FailureBoundIsAbsPositionAbove20) {
  EXPECT_FALSE(Sm().Failed(Eigen::Vector2d(19.999, 1e6)));  // v is unbounded
  EXPECT_FALSE(Sm().Failed(Eigen::Vector2d(-19.999, -1e6)));
  EXPECT_TRUE(Sm().Failed(Eigen::Vector2d(20.001, 0)));
  EXPECT_TRUE(Sm().Failed(Eigen::Vector2d(-20.001, 0)));
  EXPECT_TRUE(Sm().Failed(Eigen::Vector2d(0, std::numeric_limits<double>::quiet_NaN())));
  EXPECT_TRUE(Sm().Failed(Eigen::Vector2d(0, std::numeric_limits<double>::infinity())));
}

// docs/method.md, Eq. 11: r_h = -||x_{h+1}|| - c_u ||a_h||, with c_u from the options.
TEST(SmTest, RewardIsNextStateNormPlusActionCost) {
  const Task t = SmTask(1.7, 0.1, 3.0, 0.4, 1.2);
  Eigen::MatrixXd actions(4, 1);
  actions << 0.5, -1.5, 2.0, 0.0;
  const RewardOptions reward{0.3, -7.0};
  const Trajectory traj = Sm().SimulateActions(t, t.x0, actions, reward);
  ASSERT_EQ(traj.rewards.size(), 4);
  EXPECT_EQ(traj.failed_at, -1);
  Eigen::VectorXd x = t.x0;
  for (int h = 0; h < 4; ++h) {
    EXPECT_TRUE(MatricesNear(traj.states.row(h).transpose(), x, 1e-15)) << "h=" << h;
    EXPECT_EQ(traj.actions(h, 0), actions(h, 0));
    const Eigen::VectorXd next = Sm().Step(t, x, actions.row(h).transpose());
    EXPECT_NEAR(traj.rewards[h], -next.norm() - 0.3 * std::abs(actions(h, 0)), 1e-14);
    x = next;
  }
}

// A constant force F = 50 on m = 1, k = 1 pushes p toward F/k = 50, so it
// crosses 20 near t = acos(0.6) ~ 0.93 s, partway through the horizon. docs/method.md,
// section 2.1: the failing step and every later one earn r_fail, exactly H rewards; the
// Trajectory keeps the first out-of-bounds state and NaN actions after it.
TEST(SmTest, ConstantForceFailsPartwayAndPadsWithFailReward) {
  const double m = 1.0, d = 0.01, k = 1.0, force = 50.0;
  const Task t = SmTask(m, d, k, 0.0, 0.0);
  const int horizon = 60;
  const RewardOptions reward{0.1, -12.5};
  const Trajectory traj =
      Sm().SimulateActions(t, t.x0, Eigen::MatrixXd::Constant(horizon, 1, force), reward);
  ASSERT_EQ(traj.rewards.size(), horizon);
  ASSERT_EQ(traj.states.rows(), horizon);
  ASSERT_EQ(traj.actions.rows(), horizon);
  // The failing step from the closed form: x_{h+1} is the first with |p| > 20.
  int expected_fail = -1;
  for (int h = 0; h < horizon && expected_fail < 0; ++h)
    if (std::abs(ClosedForm(m, d, k, force, Eigen::Vector2d::Zero(), (h + 1) * 0.05)[0]) > 20)
      expected_fail = h;
  ASSERT_GT(expected_fail, 5);
  EXPECT_EQ(traj.failed_at, expected_fail);
  const int f = traj.failed_at;
  ASSERT_GE(f, 0);
  for (int h = 0; h < f; ++h) {
    EXPECT_LT(traj.rewards[h], 0.0);
    EXPECT_NE(traj.rewards[h], reward.fail_reward);
    EXPECT_LE(std::abs(traj.states(h, 0)), 20.0);
    EXPECT_EQ(traj.actions(h, 0), force);
  }
  // The failing step: its state was in bounds and its action was applied.
  EXPECT_LE(std::abs(traj.states(f, 0)), 20.0);
  EXPECT_EQ(traj.actions(f, 0), force);
  const Eigen::VectorXd first_out = Sm().Step(t, traj.states.row(f).transpose(), Vec1(force));
  EXPECT_GT(std::abs(first_out[0]), 20.0);
  for (int h = f; h < horizon; ++h) EXPECT_EQ(traj.rewards[h], reward.fail_reward) << h;
  for (int h = f + 1; h < horizon; ++h) {
    EXPECT_TRUE(MatricesNear(traj.states.row(h).transpose(), first_out, 0.0)) << h;
    EXPECT_TRUE(std::isnan(traj.actions(h, 0))) << h;
  }
}

TEST(SmTest, HugeForceFailsOnTheFirstStep) {
  const Task t = SmTask(5.0, 0.2, 10.0, 0.0, 0.0);
  const Trajectory traj =
      Sm().SimulateActions(t, t.x0, Eigen::MatrixXd::Constant(10, 1, 1e6), RewardOptions{});
  EXPECT_EQ(traj.failed_at, 0);
  ASSERT_EQ(traj.rewards.size(), 10);
  for (int h = 0; h < 10; ++h) EXPECT_EQ(traj.rewards[h], RewardOptions{}.fail_reward);
  EXPECT_EQ(traj.actions(0, 0), 1e6);
  for (int h = 1; h < 10; ++h) EXPECT_TRUE(std::isnan(traj.actions(h, 0)));
}

// Positive feedback F = 30 p + 30 v drives p past 20 within a second from any
// start near x0 = (1, 1): every episode fails. The batch must count them and
// charge reward_sum = (rewards before failure) + (H - f) r_fail, which the
// manual loop computes from Step/Failed with the same normals in the same order.
TEST(SmTest, RolloutsWithDestabilisingPolicyCountFailures) {
  const Task t = SmTask(1.0, 0.05, 2.0, 1.0, 1.0);
  const Eigen::Vector2d theta(30.0, 30.0);
  RolloutOptions o;
  o.horizon = 50;
  o.sigma = 0.5;
  o.start_noise = 0.01;
  o.reward.fail_reward = -10.0;
  Rng rng(77), mirror(77);
  RolloutBatch batch;
  Sm().Rollouts(t, theta, o, 4, rng, &batch);
  EXPECT_EQ(batch.failures, 4);
  const RolloutBatch expected = domain_test::ManualRollouts(Sm(), t, theta, o, 4, mirror);
  EXPECT_EQ(expected.failures, 4);
  domain_test::ExpectBatchesNear(batch, expected, 1e-12);
  // The failure comes early, so most of the horizon is charged r_fail. (No
  // lower bound: the steps before it, far from the origin with large forces,
  // each cost more than r_fail.)
  for (int e = 0; e < 4; ++e)
    EXPECT_LT(batch.reward_sum[e], 0.5 * o.horizon * o.reward.fail_reward);
}

// One episode, start_noise 0 (the ds start normals are still drawn), against
// the manual loop: every statistic of the batch.
TEST(SmTest, OneEpisodeStatisticsMatchManualLoop) {
  const Task t = SmTask(2.5, 0.12, 6.0, 1.4, 0.3);
  const Eigen::Vector2d theta(-0.8, -0.4);
  RolloutOptions o;
  o.horizon = 100;
  o.sigma = 0.5;
  o.gamma = 0.97;
  o.start_noise = 0.0;
  o.reward.action_cost = 0.2;
  Rng rng(2024), mirror(2024);
  RolloutBatch batch;
  Sm().Rollouts(t, theta, o, 1, rng, &batch);
  EXPECT_EQ(batch.failures, 0);
  domain_test::ExpectBatchesNear(batch, domain_test::ManualRollouts(Sm(), t, theta, o, 1, mirror),
                                 1e-12);
  // Both generators must have consumed exactly the same normals.
  EXPECT_EQ(rng.Normal(), mirror.Normal());
}

}  // namespace
}  // namespace tadell
