// The stability diagnostic (control/stability.h): the sampled linearisation
// against closed forms, the linear domains' model and the finite differences
// of every domain's simulator step, ZOH against the simulator's RK4 map, the
// policy layout, and the spectral radius of known stable and unstable loops.
#include "control/stability.h"

#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "../domains/domain_test_util.h"
#include "control/lqr.h"
#include "core/rng.h"
#include "domains/domain.h"

namespace tadell {
namespace {

using domain_test::MatricesNear;

Task MidTask(const Domain& domain) {
  const DomainSpec& spec = domain.spec();
  Task t;
  for (const auto& p : spec.params) t.params.push_back(0.5 * (p.lo + p.hi));
  t.x0 = Eigen::VectorXd::Zero(spec.state_dim());
  return t;
}

// Random tasks of a domain plus the corners of its parameter ranges.
std::vector<Task> StabilityTasks(const Domain& domain, std::uint64_t seed) {
  const DomainSpec& spec = domain.spec();
  std::vector<Task> tasks = {MidTask(domain)};
  Rng rng(seed);
  for (int n = 0; n < 6; ++n) tasks.push_back(SampleTask(spec, spec.start_box, rng));
  for (int corner = 0; corner < 2; ++corner) {
    Task t = MidTask(domain);
    for (std::size_t i = 0; i < spec.params.size(); ++i)
      t.params[i] = ((corner + i) % 2 == 0) ? spec.params[i].lo : spec.params[i].hi;
    tasks.push_back(t);
  }
  return tasks;
}

// Central differences of Domain::Step at the origin: the Jacobian of the map
// the simulator applies, (Ad, Bd).
DiscreteSystem FiniteDifferenceStep(const Domain& domain, const Task& task, double h = 1e-6) {
  const int ds = domain.spec().state_dim(), da = domain.spec().action_dim();
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(ds), u0 = Eigen::VectorXd::Zero(da);
  DiscreteSystem sys;
  sys.A.resize(ds, ds);
  sys.B.resize(ds, da);
  for (int i = 0; i < ds; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(ds);
    e[i] = h;
    sys.A.col(i) = (domain.Step(task, x0 + e, u0) - domain.Step(task, x0 - e, u0)) / (2 * h);
  }
  for (int j = 0; j < da; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(da);
    e[j] = h;
    sys.B.col(j) = (domain.Step(task, x0, u0 + e) - domain.Step(task, x0, u0 - e)) / (2 * h);
  }
  return sys;
}

double InfinityNorm(const Eigen::MatrixXd& m) { return m.cwiseAbs().rowwise().sum().maxCoeff(); }

// x' = a x + b u: Ad = e^{a dt}, Bd = (e^{a dt} - 1) b / a, radius |Ad + Bd k|.
TEST(StabilityTest, ScalarClosedLoopIsTheClosedForm) {
  const double dt = 0.05;
  for (const double a : {-0.7, 1.3, 4.0})
    for (const double k : {-3.0, 0.0, 0.5}) {
      const DiscreteSystem sys = ZeroOrderHold(Eigen::MatrixXd::Constant(1, 1, a),
                                               Eigen::MatrixXd::Constant(1, 1, 2.0), dt);
      const double ad = std::exp(a * dt), bd = (ad - 1) * 2.0 / a;
      EXPECT_NEAR(ClosedLoopSpectralRadius(sys, Eigen::VectorXd::Constant(1, k)),
                  std::abs(ad + bd * k), 1e-14)
          << a << " " << k;
    }
}

// theta[j ds + i] is the gain of action j on state i, as LqrPolicy writes it:
// its closed loop is A - B K.
TEST(StabilityTest, PolicyGainIsActionMajorAsLqrPolicy) {
  Eigen::VectorXd theta(6);
  theta << 1, 2, 3, 4, 5, 6;
  Eigen::MatrixXd expected(2, 3);
  expected << 1, 2, 3, 4, 5, 6;
  EXPECT_EQ(PolicyGain(theta, 3, 2), expected);
  for (const char* name : {"sm", "bicycle", "quadrotor"}) {  // da = 1, 2, 3
    SCOPED_TRACE(name);
    const Domain& domain = GetDomain(name);
    const Task t = MidTask(domain);
    const LqrProblem p = MakeLqrProblem(domain, t, 0.1);
    const DareSolution s = SolveDare(p.system.A, p.system.B, p.Q, p.R);
    const DiscreteSystem sys = SampledLinearization(domain, t);
    EXPECT_TRUE(MatricesNear(sys.A, p.system.A, 0.0));
    EXPECT_TRUE(
        MatricesNear(ClosedLoop(sys, LqrPolicy(domain, t, 0.1)), sys.A - sys.B * s.K, 1e-13));
  }
}

// sm and the bicycle are linear: the linearisation is the model itself, and
// the RK4 map of the linearisation is the simulator's step, at any state.
TEST(StabilityTest, LinearDomainsAreTheirLinearisationExactly) {
  for (const char* name : {"sm", "bicycle"}) {
    SCOPED_TRACE(name);
    const Domain& domain = GetDomain(name);
    const int ds = domain.spec().state_dim(), da = domain.spec().action_dim();
    Rng rng(301);
    for (const Task& t : StabilityTasks(domain, 302)) {
      const Linearization lin = domain.Linearize(t);
      const DiscreteSystem rk4 = Rk4Linearization(domain, t);
      for (int n = 0; n < 5; ++n) {
        Eigen::VectorXd x(ds), u(da);
        for (int i = 0; i < ds; ++i) x[i] = 10 * rng.Normal();  // far from the origin too
        for (int j = 0; j < da; ++j) u[j] = 10 * rng.Normal();
        EXPECT_TRUE(MatricesNear(domain.Derivative(t, x, u), lin.A * x + lin.B * u, 1e-14));
        EXPECT_TRUE(MatricesNear(domain.Step(t, x, u), rk4.A * x + rk4.B * u, 1e-14));
      }
    }
  }
}

// Every domain: the Jacobian of the simulator's step at the equilibrium is
// the RK4 map of the linearisation (central differences, h = 1e-6: error
// O(h^2) from cart-pole's and the quadrotor's nonlinearity, O(eps / h) from
// rounding).
TEST(StabilityTest, Rk4LinearizationIsTheStepJacobianForEveryDomain) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    for (const Task& t : StabilityTasks(domain, 303)) {
      const DiscreteSystem fd = FiniteDifferenceStep(domain, t);
      const DiscreteSystem rk4 = Rk4Linearization(domain, t);
      EXPECT_TRUE(MatricesNear(rk4.A, fd.A, 1e-6));
      EXPECT_TRUE(MatricesNear(rk4.B, fd.B, 1e-6));
    }
  }
}

// ZOH (the diagnostic's discretisation) differs from the simulator's RK4 map
// by the Taylor tail sum_{p>=5} M^p / p!, at most ||M||^5 / 5! e^||M|| in the
// infinity norm, M = [[A, B], [0, 0]] dt; and within 2e-4 of the entries on
// every domain's ranges (docs/results.md, "zero_shot.csv").
TEST(StabilityTest, ZeroOrderHoldDiffersFromTheSimulatorAtFifthOrder) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    const double dt = domain.spec().dt;
    for (const Task& t : StabilityTasks(domain, 304)) {
      const Linearization lin = domain.Linearize(t);
      const Eigen::Index ds = lin.A.rows(), da = lin.B.cols();
      Eigen::MatrixXd m = Eigen::MatrixXd::Zero(ds + da, ds + da);
      m.topLeftCorner(ds, ds) = lin.A * dt;
      m.topRightCorner(ds, da) = lin.B * dt;
      const double norm = InfinityNorm(m);
      const double bound = std::pow(norm, 5) / 120 * std::exp(norm) + 1e-14;
      const DiscreteSystem zoh = SampledLinearization(domain, t), rk4 = Rk4Linearization(domain, t);
      const double state_gap = InfinityNorm(zoh.A - rk4.A),
                   action_gap = InfinityNorm(zoh.B - rk4.B);
      EXPECT_LE(state_gap, bound);
      EXPECT_LE(action_gap, bound);
      // Relative to the entries (measured): up to 1.1e-4 on the stiffest
      // cart-pole (l = 0.2), 1.3e-6 on sm, 2e-11 on the bicycle, rounding on
      // the quadrotor (its M is nilpotent: the Taylor polynomial is exact).
      EXPECT_LE(state_gap, 2e-4 * InfinityNorm(zoh.A));
      EXPECT_LE(action_gap, 2e-4 * InfinityNorm(zoh.B));
    }
  }
}

// A stabilising LQR gain: radius < 1 on every domain. theta = 0: cart-pole
// upright is open-loop unstable (> 1); the quadrotor's undamped double
// integrators sit exactly at 1, marginal, which counts as unstable; the
// damped spring-mass-damper is stable (< 1).
TEST(StabilityTest, LqrIsStableAndOpenLoopRadiiAreThePhysics) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    for (const Task& t : StabilityTasks(domain, 305)) {
      const DiscreteSystem sys = SampledLinearization(domain, t);
      EXPECT_LT(ClosedLoopSpectralRadius(sys, LqrPolicy(domain, t, 0.1)), 1.0);
      EXPECT_LT(ClosedLoopSpectralRadius(sys, LqrPolicy(domain, t, 10.0)), 1.0);
      const Eigen::VectorXd zero = Eigen::VectorXd::Zero(domain.spec().policy_dim());
      const double open = ClosedLoopSpectralRadius(sys, zero);
      if (entry.name == "cartpole") {
        EXPECT_GT(open, 1.0);
        EXPECT_GE(open, kUnstableSpectralRadius);
        // The upright pole's growth rate: the positive eigenvalue of A.
        const Eigen::VectorXcd eig =
            Eigen::EigenSolver<Eigen::MatrixXd>(domain.Linearize(t).A).eigenvalues();
        double rate = 0;
        for (Eigen::Index i = 0; i < eig.size(); ++i) rate = std::max(rate, eig[i].real());
        EXPECT_NEAR(open, std::exp(rate * domain.spec().dt), 1e-12);
      } else if (entry.name == "quadrotor") {
        EXPECT_EQ(open, 1.0);
      } else if (entry.name == "sm") {
        EXPECT_LT(open, 1.0);
      }
    }
  }
}

// The cart-pole's simulated deviations grow at the rate the radius predicts:
// from 1e-12 off the upright equilibrium, with no noise and theta = 0, the
// nonlinearity is negligible and ||x_h|| ~ rho^h once the falling mode
// dominates; an LQR policy's deviations decay.
TEST(StabilityTest, RadiusPredictsTheSimulatedGrowthNearTheEquilibrium) {
  const Domain& domain = GetDomain("cartpole");
  const Task t = MidTask(domain);
  const DiscreteSystem sys = SampledLinearization(domain, t);
  Rng rng(306);
  Eigen::VectorXd x0(4);
  x0 << 1e-12, -2e-12, 3e-12, 1e-12;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(4);
  const int steps = 60;
  const Trajectory fall = domain.SimulatePolicy(t, x0, zero, 0.0, steps, RewardOptions{}, rng);
  ASSERT_EQ(fall.failed_at, -1);
  const double rate =
      std::pow(fall.states.row(steps - 1).norm() / fall.states.row(steps - 31).norm(), 1.0 / 30);
  const double rho = ClosedLoopSpectralRadius(sys, zero);
  EXPECT_NEAR(rate, rho, 2e-3 * rho);
  const Eigen::VectorXd lqr = LqrPolicy(domain, t, 0.1);
  ASSERT_LT(ClosedLoopSpectralRadius(sys, lqr), 1.0);
  const Trajectory held = domain.SimulatePolicy(t, x0, lqr, 0.0, 400, RewardOptions{}, rng);
  EXPECT_LT(held.states.row(399).norm(), 0.1 * x0.norm());
}

TEST(StabilityTest, HugeGainsDoNotOverflowAndNaNIsNaN) {
  const Domain& domain = GetDomain("sm");
  const DiscreteSystem sys = SampledLinearization(domain, MidTask(domain));
  const Eigen::Vector2d theta(-3.0, -1.5);
  const double rho = ClosedLoopSpectralRadius(sys, theta);
  // Scaling every entry of the closed loop's gain part: the radius of a
  // matrix dominated by Bd Theta scales with it.
  const double big = ClosedLoopSpectralRadius(sys, std::ldexp(1.0, 1000) * theta);
  EXPECT_TRUE(std::isfinite(big));
  EXPECT_GT(big, 1e290);
  EXPECT_TRUE(std::isfinite(rho));
  EXPECT_TRUE(std::isnan(ClosedLoopSpectralRadius(sys, Eigen::Vector2d(std::nan(""), 0.0))));
  EXPECT_EQ(ClosedLoopSpectralRadius({Eigen::MatrixXd::Zero(2, 2), Eigen::MatrixXd::Zero(2, 1)},
                                     Eigen::Vector2d(0.0, 0.0)),
            0.0);
}

}  // namespace
}  // namespace tadell
