// The contract every registered domain must honour (OpenSpiel's shared game
// tests): its type record matches docs/method.md, section 2, rollouts are finite,
// deterministic and have exactly H rewards, Rollouts agrees with a
// step-by-step episode, and Linearize agrees with finite differences.
// Each test loops over tadell::Domains().entries(), so a new domain is
// covered as soon as it is registered.
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/rng.h"
#include "domain_test_util.h"
#include "domains/domain.h"

namespace tadell {
namespace {

using domain_test::FiniteDifferenceLinearization;
using domain_test::MatricesNear;
using domain_test::Rk4Step;

// The domain table of docs/method.md, section 2, transcribed. `inside` and `outside` are states on
// either side of the failure rule.
struct NamedRange {
  std::string name;
  double lo, hi;
};

struct SpecRow {
  std::vector<std::string> states, actions;
  std::vector<NamedRange> params;
  std::vector<Interval> start_box;
  double dt;
  std::string base_learner;
  std::vector<std::vector<double>> inside, outside;
};

const std::map<std::string, SpecRow>& SpecTable() {
  const double a = std::numbers::pi / 6, half_pi = std::numbers::pi / 2;
  static const std::map<std::string, SpecRow> table = {
      {"sm",
       {{"p", "v"},
        {"F"},
        {{"m", 0.5, 5}, {"d", 0.01, 0.2}, {"k", 1, 10}},
        {{0, 2}, {0, 2}},
        0.05,
        "enac",
        {{19.9, 100}, {-19.9, -100}},
        {{20.1, 0}, {-20.1, 0}}}},
      {"cartpole",
       {{"x", "xdot", "th", "thdot"},
        {"F"},
        {{"m_c", 0.5, 1.5}, {"m_p", 0.1, 0.2}, {"l", 0.2, 0.8}, {"d", 0.01, 0.09}},
        {{0, a}, {0, a}, {0, a}, {0, a}},
        0.05,
        "enac",
        {{4.9, 50, half_pi - 0.01, 50}, {-4.9, -50, -half_pi + 0.01, -50}},
        {{5.1, 0, 0, 0}, {-5.1, 0, 0, 0}, {0, 0, half_pi + 0.01, 0}, {0, 0, -half_pi - 0.01, 0}}}},
      {"bicycle",
       {{"phi", "phidot"},
        {"T", "Tdot"},
        {{"m", 10, 14},
         {"a", 0.2, 0.6},
         {"h", 0.4, 0.8},
         {"b", 1, 3},
         {"c", 0.05, 0.1},
         {"lambda", 60, 80}},
        {{0, 1}, {0, 1}},
        0.01,
        "enac",
        {{half_pi - 0.01, 50}, {-half_pi + 0.01, -50}},
        {{half_pi + 0.01, 0}, {-half_pi - 0.01, 0}}}},
      {"quadrotor",
       {{"roll", "pitch", "yaw", "rolldot", "pitchdot", "yawdot"},
        {"u_roll", "u_pitch", "u_yaw"},
        {{"Ixx", 4.5e-3, 6.5e-3},
         {"Iyy", 4.2e-3, 5.2e-3},
         {"Izz", 1.5e-2, 2.1e-2},
         {"l", 0.27, 0.30}},
        {{-0.5, 0.5}, {-0.5, 0.5}, {-0.5, 0.5}, {-1, 1}, {-1, 1}, {-1, 1}},
        0.01,
        "reinforce",
        {{half_pi - 0.01, -half_pi + 0.01, 3.0, 50, 50, 50}},
        {{half_pi + 0.01, 0, 0, 0, 0, 0}, {0, -half_pi - 0.01, 0, 0, 0, 0}}}},
  };
  return table;
}

Eigen::VectorXd ToVec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

Eigen::VectorXd RandomTheta(const DomainSpec& spec, double scale, Rng& rng) {
  Eigen::VectorXd theta(spec.policy_dim());
  for (int i = 0; i < theta.size(); ++i) theta[i] = scale * rng.Normal();
  return theta;
}

bool SameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

TEST(DomainContractTest, TheSpecDomainsAreRegistered) {
  EXPECT_TRUE(Domains().Contains("sm"));
  EXPECT_TRUE(Domains().Contains("cartpole"));
  EXPECT_TRUE(Domains().Contains("bicycle"));
  EXPECT_TRUE(Domains().Contains("quadrotor"));
  EXPECT_THROW(GetDomain("no-such-domain"), InputError);
}

TEST(DomainContractTest, SpecRecordMatchesSpecTable) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const DomainSpec& spec = entry.value->spec();
    EXPECT_EQ(spec.name, entry.name);
    auto it = SpecTable().find(entry.name);
    ASSERT_NE(it, SpecTable().end()) << "domain not in the table of docs/method.md, section 2";
    const SpecRow& row = it->second;
    EXPECT_EQ(spec.state_names, row.states);
    EXPECT_EQ(spec.action_names, row.actions);
    ASSERT_EQ(spec.params.size(), row.params.size());
    for (std::size_t i = 0; i < row.params.size(); ++i) {
      EXPECT_EQ(spec.params[i].name, row.params[i].name);
      EXPECT_DOUBLE_EQ(spec.params[i].lo, row.params[i].lo) << row.params[i].name;
      EXPECT_DOUBLE_EQ(spec.params[i].hi, row.params[i].hi) << row.params[i].name;
    }
    ASSERT_EQ(spec.start_box.size(), row.start_box.size());
    for (std::size_t i = 0; i < row.start_box.size(); ++i) {
      EXPECT_DOUBLE_EQ(spec.start_box[i].lo, row.start_box[i].lo) << i;
      EXPECT_DOUBLE_EQ(spec.start_box[i].hi, row.start_box[i].hi) << i;
    }
    EXPECT_DOUBLE_EQ(spec.dt, row.dt);
    EXPECT_EQ(spec.base_learner, row.base_learner);
    EXPECT_EQ(spec.policy_dim(), spec.state_dim() * spec.action_dim());
  }
}

TEST(DomainContractTest, FailureRuleMatchesSpecTable) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    const SpecRow& row = SpecTable().at(entry.name);
    const int ds = domain.spec().state_dim();
    EXPECT_FALSE(domain.Failed(Eigen::VectorXd::Zero(ds)));
    for (const auto& s : row.inside) EXPECT_FALSE(domain.Failed(ToVec(s))) << ToVec(s).transpose();
    for (const auto& s : row.outside) EXPECT_TRUE(domain.Failed(ToVec(s))) << ToVec(s).transpose();
    for (int i = 0; i < ds; ++i) {  // docs/method.md, section 2.1: "a non-finite coordinate"
      for (double bad : {nan, inf, -inf}) {
        Eigen::VectorXd s = Eigen::VectorXd::Zero(ds);
        s[i] = bad;
        EXPECT_TRUE(domain.Failed(s)) << "coordinate " << i << " = " << bad;
      }
    }
  }
}

TEST(DomainContractTest, SampleTaskStaysInRangesAndBox) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const DomainSpec& spec = entry.value->spec();
    Rng rng(41);
    for (int n = 0; n < 50; ++n) {
      const Task t = SampleTask(spec, spec.start_box, rng);
      ASSERT_EQ(t.params.size(), spec.params.size());
      for (std::size_t i = 0; i < spec.params.size(); ++i) {
        EXPECT_GE(t.params[i], spec.params[i].lo);
        EXPECT_LE(t.params[i], spec.params[i].hi);
      }
      ASSERT_EQ(t.x0.size(), spec.state_dim());
      for (int i = 0; i < spec.state_dim(); ++i) {
        EXPECT_GE(t.x0[i], spec.start_box[i].lo);
        EXPECT_LE(t.x0[i], spec.start_box[i].hi);
      }
      EXPECT_FALSE(entry.value->Failed(t.x0));
    }
  }
}

TEST(DomainContractTest, ParamsFromNamedNamesMissingAndUnknown) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const DomainSpec& spec = entry.value->spec();
    std::vector<std::pair<std::string, double>> named;
    for (const auto& p : spec.params) named.emplace_back(p.name, p.lo);
    std::vector<std::pair<std::string, double>> reversed(named.rbegin(), named.rend());
    const std::vector<double> values = ParamsFromNamed(spec, reversed);  // order-free
    for (std::size_t i = 0; i < spec.params.size(); ++i) EXPECT_EQ(values[i], spec.params[i].lo);
    const std::string last = named.back().first;
    named.pop_back();
    try {
      ParamsFromNamed(spec, named);
      ADD_FAILURE() << "missing '" << last << "' accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(last), std::string::npos) << e.what();
    }
    named.emplace_back("no_such_param", 1.0);
    EXPECT_THROW(ParamsFromNamed(spec, named), InputError);
  }
}

// The goal state is the origin and the linearisation is taken there, so with
// no action the origin must be an equilibrium.
TEST(DomainContractTest, OriginIsAnEquilibrium) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    Rng rng(43);
    const Task t = SampleTask(domain.spec(), domain.spec().start_box, rng);
    const Eigen::VectorXd zero_x = Eigen::VectorXd::Zero(domain.spec().state_dim());
    const Eigen::VectorXd zero_u = Eigen::VectorXd::Zero(domain.spec().action_dim());
    EXPECT_TRUE(MatricesNear(domain.Derivative(t, zero_x, zero_u), zero_x, 1e-14));
  }
}

TEST(DomainContractTest, LinearizeMatchesFiniteDifferences) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    const int ds = domain.spec().state_dim(), da = domain.spec().action_dim();
    Rng rng(47);
    for (int n = 0; n < 6; ++n) {
      const Task t = SampleTask(domain.spec(), domain.spec().start_box, rng);
      const Linearization lin = domain.Linearize(t);
      ASSERT_EQ(lin.A.rows(), ds);
      ASSERT_EQ(lin.A.cols(), ds);
      ASSERT_EQ(lin.B.rows(), ds);
      ASSERT_EQ(lin.B.cols(), da);
      const Linearization fd = FiniteDifferenceLinearization(domain, t);
      EXPECT_TRUE(MatricesNear(lin.A, fd.A, 1e-6));
      EXPECT_TRUE(MatricesNear(lin.B, fd.B, 1e-6));
    }
  }
}

// The LQR of the linearisation must balance every task from its own start
// state: a check that Linearize-like data (the step map's Jacobian), the
// nonlinear dynamics and the start box fit together, and that each domain has
// policies that survive the horizon (so learning is possible at all). The
// settling time is fixed in seconds (10 s: 200 steps at dt = 0.05, 1000 at
// dt = 0.01), since the LQR's closed-loop rates do not scale with dt.
TEST(DomainContractTest, LqrOfTheLinearisationStabilisesFromTheStartBox) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    const int steps = static_cast<int>(std::lround(10.0 / domain.spec().dt));
    Rng rng(89);
    for (int n = 0; n < 5; ++n) {
      const Task t = SampleTask(domain.spec(), domain.spec().start_box, rng);
      const Eigen::VectorXd theta = domain_test::LqrTheta(domain, t);
      const Trajectory traj =
          domain.SimulatePolicy(t, t.x0, theta, 0.0, steps, RewardOptions{}, rng);
      EXPECT_EQ(traj.failed_at, -1) << "theta " << theta.transpose();
      EXPECT_LT(traj.states.row(steps - 1).norm(), 0.05 * t.x0.norm() + 1e-9);
    }
  }
}

TEST(DomainContractTest, StepIsRk4OfDerivativeAtSpecDt) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    Rng rng(53);
    for (int n = 0; n < 5; ++n) {
      const Task t = SampleTask(domain.spec(), domain.spec().start_box, rng);
      Eigen::VectorXd u(domain.spec().action_dim());
      for (int j = 0; j < u.size(); ++j) u[j] = rng.Normal();
      EXPECT_TRUE(MatricesNear(domain.Step(t, t.x0, u),
                               Rk4Step(domain, t, t.x0, u, domain.spec().dt), 1e-13));
    }
  }
}

// Random policies on random tasks: every trajectory has exactly H rewards,
// all finite and <= 0; once failed, r_fail to the end, the state frozen at
// the first out-of-bounds state and the actions NaN (domain.h, Trajectory).
TEST(DomainContractTest, RandomTrajectoriesHaveHRewardsAndPadFailures) {
  const RewardOptions reward{0.1, -10.0};
  const int horizon = 60;
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    Rng rng(59);
    int failed = 0, survived = 0;
    for (int n = 0; n < 16; ++n) {
      const Task t = SampleTask(domain.spec(), domain.spec().start_box, rng);
      // Stabilising, gentle and violent gains, so both outcomes occur.
      const Eigen::VectorXd theta = n < 4    ? domain_test::LqrTheta(domain, t)
                                    : n < 10 ? RandomTheta(domain.spec(), 0.3, rng)
                                             : RandomTheta(domain.spec(), 30.0, rng);
      const Trajectory traj = domain.SimulatePolicy(t, t.x0, theta, 0.5, horizon, reward, rng);
      ASSERT_EQ(traj.rewards.size(), horizon);
      ASSERT_EQ(traj.states.rows(), horizon);
      ASSERT_EQ(traj.actions.rows(), horizon);
      const int f = traj.failed_at < 0 ? horizon : traj.failed_at;
      (traj.failed_at < 0 ? survived : failed)++;
      EXPECT_TRUE(SameBits(traj.states.row(0), t.x0.transpose()));  // starts at exactly x0
      for (int h = 0; h < f; ++h) {
        EXPECT_TRUE(std::isfinite(traj.rewards[h]));
        EXPECT_LE(traj.rewards[h], 0.0);
        EXPECT_NE(traj.rewards[h], reward.fail_reward);
        EXPECT_TRUE(traj.states.row(h).allFinite());
        EXPECT_FALSE(domain.Failed(traj.states.row(h).transpose()));
        EXPECT_TRUE(traj.actions.row(h).allFinite());
      }
      for (int h = f; h < horizon; ++h) EXPECT_EQ(traj.rewards[h], reward.fail_reward);
      if (traj.failed_at >= 0) {
        EXPECT_TRUE(traj.actions.row(f).allFinite());  // the failing action was applied
        const Eigen::VectorXd first_out =
            domain.Step(t, traj.states.row(f).transpose(), traj.actions.row(f).transpose());
        EXPECT_TRUE(domain.Failed(first_out));
        for (int h = f + 1; h < horizon; ++h) {
          EXPECT_TRUE(traj.actions.row(h).array().isNaN().all()) << h;
          if (first_out.allFinite()) {
            EXPECT_TRUE(SameBits(traj.states.row(h), first_out.transpose())) << h;
          }
        }
      }
    }
    EXPECT_GT(failed, 0);
    EXPECT_GT(survived, 0);
  }
}

// A huge action throws every domain out of bounds: exactly H rewards, all of
// them r_fail from the failing step on.
TEST(DomainContractTest, HugeActionFailsAndEveryLaterStepEarnsFailReward) {
  const RewardOptions reward{0.1, -3.5};
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    Rng rng(61);
    const Task t = SampleTask(domain.spec(), domain.spec().start_box, rng);
    const Trajectory traj = domain.SimulateActions(
        t, t.x0, Eigen::MatrixXd::Constant(20, domain.spec().action_dim(), 1e6), reward);
    ASSERT_EQ(traj.rewards.size(), 20);
    ASSERT_GE(traj.failed_at, 0);
    EXPECT_LT(traj.failed_at, 5);
    for (int h = traj.failed_at; h < 20; ++h) EXPECT_EQ(traj.rewards[h], reward.fail_reward);
  }
}

// Rollouts' statistics against SimulatePolicy on the same random stream. The
// one episode draws from Rng::ForStream(key, {0}), key the batch stream's
// next NextU64() (domain.h). With start_noise 0 the episode starts at exactly
// x0 but still draws ds start normals, then da per step; SimulatePolicy draws
// only the da per step. So SimulatePolicy on that stream advanced by ds
// normals sees the same policy noise, and the batch must equal what sections 1-3 of
// docs/method.md compute from that trajectory:
// psi = sum_h gamma^h (a_h - Theta x_h) x_h' / sigma^2 over the steps that
// took an action, returns with gamma^h, weighted_xx = (-sum r) sum_h x_h x_h'.
TEST(DomainContractTest, OneEpisodeRolloutMatchesSimulatePolicy) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    const DomainSpec& spec = domain.spec();
    const int ds = spec.state_dim(), da = spec.action_dim();
    Rng task_rng(67);
    int failures = 0;
    for (int n = 0; n < 6; ++n) {
      const Task t = SampleTask(spec, spec.start_box, task_rng);
      const Eigen::VectorXd theta = n % 3 == 0   ? domain_test::LqrTheta(domain, t)
                                    : n % 3 == 1 ? RandomTheta(spec, 0.3, task_rng)
                                                 : RandomTheta(spec, 30.0, task_rng);
      RolloutOptions o;
      o.horizon = 80;
      o.sigma = 0.4;
      o.gamma = 0.95;
      o.start_noise = 0.0;
      o.reward = {0.15, -9.0};
      Rng rng(1000 + n), mirror(1000 + n);
      RolloutBatch batch;
      domain.Rollouts(t, theta, o, 1, rng, &batch);
      Rng sim_rng = Rng::ForStream(mirror.NextU64(), {0});
      EXPECT_EQ(rng.NextU64(), mirror.NextU64()) << "the batch stream advanced by more than one";
      for (int i = 0; i < ds; ++i) sim_rng.Normal();
      const Trajectory traj =
          domain.SimulatePolicy(t, t.x0, theta, o.sigma, o.horizon, o.reward, sim_rng);
      const int acted = traj.failed_at < 0 ? o.horizon : traj.failed_at + 1;
      double reward_sum = 0, disc = 0;
      for (int h = 0; h < o.horizon; ++h) {
        reward_sum += traj.rewards[h];
        disc += std::pow(o.gamma, h) * traj.rewards[h];
      }
      Eigen::MatrixXd psi = Eigen::MatrixXd::Zero(1, ds * da);
      Eigen::MatrixXd xx = Eigen::MatrixXd::Zero(ds, ds);
      for (int h = 0; h < acted; ++h) {
        const Eigen::VectorXd x = traj.states.row(h).transpose();
        const Eigen::VectorXd a = traj.actions.row(h).transpose();
        for (int j = 0; j < da; ++j) {
          double mean = 0;
          for (int i = 0; i < ds; ++i) mean += theta[j * ds + i] * x[i];
          for (int i = 0; i < ds; ++i)
            psi(0, j * ds + i) += std::pow(o.gamma, h) * (a[j] - mean) * x[i] / (o.sigma * o.sigma);
        }
        xx += x * x.transpose();
      }
      failures += batch.failures;
      EXPECT_EQ(batch.failures, traj.failed_at >= 0 ? 1 : 0);
      EXPECT_EQ(batch.horizon, o.horizon);
      ASSERT_EQ(batch.size(), 1);
      EXPECT_NEAR(batch.reward_sum[0], reward_sum, 1e-10 * (1 + std::abs(reward_sum)));
      EXPECT_NEAR(batch.disc_return[0], disc, 1e-10 * (1 + std::abs(disc)));
      EXPECT_NEAR(batch.MeanAverageReward(), reward_sum / o.horizon, 1e-10);
      // The score recomputed from a - Theta x loses a few digits when the
      // gains are large, hence the looser tolerance.
      EXPECT_TRUE(MatricesNear(batch.psi, psi, 1e-8));
      EXPECT_TRUE(MatricesNear(batch.weighted_xx, -reward_sum * xx, 1e-10));
    }
    EXPECT_GT(failures, 0);
    EXPECT_LT(failures, 6);
  }
}

TEST(DomainContractTest, RolloutsMatchManualLoopOverSeveralEpisodes) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    Rng task_rng(71);
    const Task t = SampleTask(domain.spec(), domain.spec().start_box, task_rng);
    const Eigen::VectorXd theta = RandomTheta(domain.spec(), 1.0, task_rng);
    RolloutOptions o;
    o.horizon = 50;
    o.start_noise = 0.05;
    Rng rng(73), mirror(73);
    RolloutBatch batch;
    domain.Rollouts(t, theta, o, 5, rng, &batch);
    domain_test::ExpectBatchesNear(
        batch, domain_test::ManualRollouts(domain, t, theta, o, 5, mirror), 1e-10);
  }
}

TEST(DomainContractTest, RolloutStatisticsAreFiniteAndBounded) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    const DomainSpec& spec = domain.spec();
    Rng rng(79);
    for (int n = 0; n < 4; ++n) {
      const Task t = SampleTask(spec, spec.start_box, rng);
      const Eigen::VectorXd theta = RandomTheta(spec, n < 2 ? 0.3 : 10.0, rng);
      RolloutOptions o;
      o.horizon = 100;
      RolloutBatch b;
      domain.Rollouts(t, theta, o, 8, rng, &b);
      ASSERT_EQ(b.size(), 8);
      ASSERT_EQ(b.psi.rows(), 8);
      ASSERT_EQ(b.psi.cols(), spec.policy_dim());
      ASSERT_EQ(b.weighted_xx.rows(), spec.state_dim());
      EXPECT_TRUE(b.psi.allFinite());
      EXPECT_TRUE(b.disc_return.allFinite());
      EXPECT_TRUE(b.reward_sum.allFinite());
      EXPECT_TRUE(b.weighted_xx.allFinite());
      EXPECT_GE(b.failures, 0);
      EXPECT_LE(b.failures, 8);
      // All rewards are <= 0 and >= min(r_fail, -large), so the sums are too;
      // weighted_xx is a sum of PSD matrices with non-negative weights.
      EXPECT_LE(b.reward_sum.maxCoeff(), 0.0);
      EXPECT_LE(b.disc_return.maxCoeff(), 0.0);
      EXPECT_TRUE((b.reward_sum.array() <= b.disc_return.array() + 1e-12).all());  // gamma < 1
      EXPECT_TRUE(MatricesNear(b.weighted_xx, b.weighted_xx.transpose(), 1e-14));
      EXPECT_GE(b.weighted_xx.diagonal().minCoeff(), 0.0);
      EXPECT_NEAR(b.MeanAverageReward(), b.reward_sum.mean() / o.horizon, 1e-12);
    }
  }
}

TEST(DomainContractTest, SameSeedGivesBitwiseSameBatch) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    Rng task_rng(83);
    const Task t = SampleTask(domain.spec(), domain.spec().start_box, task_rng);
    const Eigen::VectorXd theta = RandomTheta(domain.spec(), 1.0, task_rng);
    RolloutOptions o;
    auto run = [&](std::uint64_t seed, bool score) {
      RolloutOptions oo = o;
      oo.accumulate_score = score;
      Rng rng = Rng::ForStream(seed, {StreamLabel("contract"), 3});
      RolloutBatch b;
      domain.Rollouts(t, theta, oo, 6, rng, &b);
      return b;
    };
    const RolloutBatch a = run(5, true), b = run(5, true), c = run(6, true), d = run(5, false);
    EXPECT_TRUE(SameBits(a.psi, b.psi));
    EXPECT_TRUE(SameBits(a.disc_return, b.disc_return));
    EXPECT_TRUE(SameBits(a.reward_sum, b.reward_sum));
    EXPECT_TRUE(SameBits(a.weighted_xx, b.weighted_xx));
    EXPECT_EQ(a.failures, b.failures);
    EXPECT_FALSE(SameBits(a.reward_sum, c.reward_sum));  // the seed matters
    // Without the score the same normals drive the same episodes.
    EXPECT_EQ(d.psi.rows(), 0);
    EXPECT_TRUE(SameBits(a.reward_sum, d.reward_sum));
    EXPECT_TRUE(SameBits(a.disc_return, d.disc_return));
    EXPECT_EQ(a.failures, d.failures);
  }
}

}  // namespace
}  // namespace tadell
