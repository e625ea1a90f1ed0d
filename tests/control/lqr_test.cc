// Tests of the LQR reference (docs/method.md, section 4.7): the ZOH discretisation against
// closed forms, the DARE against the scalar closed form, its residual and
// closed-loop stability on every domain, the policy layout against the
// domain's own simulation, and optimality against an independent simulation
// of the infinite-horizon cost.
#include "control/lqr.h"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "core/check.h"
#include "core/rng.h"
#include "domains/domain.h"

namespace tadell {
namespace {

double MaxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

Task MidRangeTask(const Domain& domain) {
  const DomainSpec& spec = domain.spec();
  Task t;
  for (const auto& p : spec.params) t.params.push_back(0.5 * (p.lo + p.hi));
  t.x0.resize(spec.state_dim());
  for (int i = 0; i < spec.state_dim(); ++i)
    t.x0[i] = 0.5 * (spec.start_box[i].lo + spec.start_box[i].hi);
  return t;
}

// sum_{h>=0} x_h'Q x_h + a_h'R a_h for x_{h+1} = (A - BK) x_h, a_h = -K x_h,
// simulated until the remaining cost is negligible (the closed loop must be
// stable).
double ClosedLoopCost(const DiscreteSystem& sys, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                      const Eigen::MatrixXd& K, Eigen::VectorXd x) {
  const Eigen::MatrixXd closed = sys.A - sys.B * K;
  double cost = 0.0;
  for (int h = 0; h < 200000; ++h) {
    const Eigen::VectorXd a = -K * x;
    const double stage = x.dot(Q * x) + a.dot(R * a);
    cost += stage;
    if (stage <= 1e-20 * cost) break;
    x = closed * x;
  }
  return cost;
}

// ---- ZeroOrderHold ----

TEST(ZeroOrderHoldTest, ScalarSystemIsTheClosedForm) {
  for (const double a : {-0.7, 1.3, -25.0, 1e-3}) {
    const double b = 2.5, dt = 0.05;
    const DiscreteSystem d =
        ZeroOrderHold(Eigen::MatrixXd::Constant(1, 1, a), Eigen::MatrixXd::Constant(1, 1, b), dt);
    const double ad = std::exp(a * dt);
    const double bd = std::expm1(a * dt) * b / a;
    EXPECT_NEAR(d.A(0, 0), ad, 1e-14 * ad) << "a = " << a;
    EXPECT_NEAR(d.B(0, 0), bd, 1e-13 * std::abs(bd)) << "a = " << a;
  }
}

TEST(ZeroOrderHoldTest, DoubleIntegratorIsExact) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  for (const double dt : {0.01, 0.05, 0.3}) {
    const DiscreteSystem d = ZeroOrderHold(A, B, dt);
    Eigen::MatrixXd ad(2, 2), bd(2, 1);
    ad << 1, dt, 0, 1;
    bd << dt * dt / 2, dt;
    EXPECT_LE(MaxAbs(d.A - ad), 1e-15) << "dt = " << dt;
    EXPECT_LE(MaxAbs(d.B - bd), 1e-15) << "dt = " << dt;
  }
}

// The domain integrates with RK4 under zero-order hold, so on the linear sm
// one RK4 step and the exact ZOH map differ only by RK4's local error,
// O((||A|| dt)^5), ~1e-5 at the stiffest corner of the ranges (k/m = 20).
TEST(ZeroOrderHoldTest, MatchesTheDomainStepOnTheLinearSpringMassDamper) {
  const Domain& sm = GetDomain("sm");
  Task t;
  t.params = {0.5, 0.2, 10.0};
  t.x0 = Eigen::Vector2d(1, 0);
  const Linearization lin = sm.Linearize(t);
  const DiscreteSystem d = ZeroOrderHold(lin.A, lin.B, sm.spec().dt);
  const Eigen::Vector2d x(0.7, -1.2);
  const Eigen::VectorXd u = Eigen::VectorXd::Constant(1, 0.4);
  const Eigen::VectorXd step = sm.Step(t, x, u);
  EXPECT_LE(MaxAbs(d.A * x + d.B * u - step), 2e-5);
}

// ---- SolveDare ----

TEST(SolveDareTest, DefaultOptionsAreValid) {
  std::string error;
  EXPECT_TRUE(DareOptions().IsValid(&error)) << error;
  DareOptions bad;
  bad.max_iterations = 0;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("max_iterations"), std::string::npos);
}

// Scalar DARE: p = a^2 p - a^2 b^2 p^2 / (r + b^2 p) + q. Multiplying by
// (r + b^2 p): b^2 p^2 + (r (1 - a^2) - q b^2) p - q r = 0, whose positive
// root is the stabilising solution; k = a b p / (r + b^2 p).
TEST(SolveDareTest, ScalarProblemIsThePositiveRootOfTheQuadratic) {
  struct Case {
    double a, b, q, r;
  };
  for (const Case c :
       {Case{0.5, 1.0, 1.0, 1.0}, Case{1.2, 0.5, 1.0, 0.1}, Case{-2.0, 0.3, 2.0, 0.5},
        Case{1.0, 0.05, 1.0, 0.1}, Case{0.0, 1.0, 3.0, 1.0}}) {
    const double lin = c.r * (1 - c.a * c.a) - c.q * c.b * c.b;
    const double p = (-lin + std::sqrt(lin * lin + 4 * c.b * c.b * c.q * c.r)) / (2 * c.b * c.b);
    const double k = c.a * c.b * p / (c.r + c.b * c.b * p);
    const DareSolution s =
        SolveDare(Eigen::MatrixXd::Constant(1, 1, c.a), Eigen::MatrixXd::Constant(1, 1, c.b),
                  Eigen::MatrixXd::Constant(1, 1, c.q), Eigen::MatrixXd::Constant(1, 1, c.r));
    EXPECT_NEAR(s.P(0, 0), p, 1e-12 * p) << "a = " << c.a;
    EXPECT_NEAR(s.K(0, 0), k, 1e-12 * std::max(1.0, std::abs(k))) << "a = " << c.a;
    EXPECT_LT(std::abs(c.a - c.b * s.K(0, 0)), 1.0);
    EXPECT_LE(s.residual, 1e-12 * p);
  }
}

// An uncontrollable mode outside the unit disc (2) or on it (1, which with
// Q = I makes the cost infinite) has no stabilising solution.
TEST(SolveDareTest, UnstabilisablePairThrows) {
  Eigen::MatrixXd B(2, 1);
  B << 0, 1;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(1, 1);
  for (const double unstable : {2.0, 1.0}) {
    Eigen::MatrixXd A(2, 2);
    A << unstable, 0, 0, 0.5;
    EXPECT_THROW(SolveDare(A, B, Q, R), CheckError) << "uncontrollable eigenvalue " << unstable;
  }
}

TEST(SolveDareTest, SingularActionCostThrows) {
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  EXPECT_THROW(SolveDare(one, one, one, Eigen::MatrixXd::Zero(1, 1)), CheckError);
}

// ---- The LQR of every domain ----

// Residual relative to max|P| (P's scale differs between domains).
void ExpectSolvedAndStable(const Domain& domain, const Task& task, double action_cost,
                           double rel_residual) {
  const LqrProblem p = MakeLqrProblem(domain, task, action_cost);
  const DareSolution s = SolveDare(p.system.A, p.system.B, p.Q, p.R);
  const double residual = MaxAbs(DareResidual(p.system.A, p.system.B, p.Q, p.R, s.P));
  EXPECT_LE(residual, rel_residual * MaxAbs(s.P)) << domain.spec().name;
  EXPECT_DOUBLE_EQ(s.residual, residual);
  EXPECT_LE(MaxAbs(s.P - s.P.transpose()), 1e-12 * MaxAbs(s.P));
  // P >= Q = I: the cost from x includes x'Qx.
  const Eigen::MatrixXd excess = s.P - p.Q;
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(excess, Eigen::EigenvaluesOnly)
                .eigenvalues()
                .minCoeff(),
            -1e-9 * MaxAbs(s.P));
  EXPECT_LT(SpectralRadius(p.system.A - p.system.B * s.K), 1.0) << domain.spec().name;
}

TEST(LqrTest, SpringMassDamperTasksAreSolvedAndStable) {
  const Domain& sm = GetDomain("sm");
  Rng rng(2024);
  for (int n = 0; n < 20; ++n) {
    const Task t = SampleTask(sm.spec(), sm.spec().start_box, rng);
    SCOPED_TRACE(::testing::Message()
                 << "m=" << t.params[0] << " d=" << t.params[1] << " k=" << t.params[2]);
    ExpectSolvedAndStable(sm, t, 0.1, 1e-9);
  }
  // The corners of the ranges, with the default and a large action cost.
  for (const double m : {0.5, 5.0})
    for (const double k : {1.0, 10.0})
      for (const double cu : {0.1, 1.0}) {
        Task t;
        t.params = {m, 0.01, k};
        t.x0 = Eigen::Vector2d(1, 1);
        ExpectSolvedAndStable(sm, t, cu, 1e-9);
      }
}

TEST(LqrTest, OtherDomainsAtMidRangeAreStable) {
  for (const char* name : {"cartpole", "bicycle", "quadrotor"}) {
    SCOPED_TRACE(name);
    const Domain& domain = GetDomain(name);
    ExpectSolvedAndStable(domain, MidRangeTask(domain), 0.1, 1e-9);
  }
}

TEST(LqrTest, ZeroActionCostUsesTheRegulariserAndStaysStable) {
  const Domain& sm = GetDomain("sm");
  const Task t = MidRangeTask(sm);
  const LqrProblem p = MakeLqrProblem(sm, t, 0.0);
  EXPECT_DOUBLE_EQ(p.R(0, 0), kLqrMinActionCost);
  ExpectSolvedAndStable(sm, t, 0.0, 1e-9);
  EXPECT_THROW(LqrPolicy(sm, t, -0.1), CheckError);
}

// The layout of docs/method.md, section 1: the domain's own deterministic rollout of theta
// applies a_h = -K x_h at the states it visits.
TEST(LqrTest, PolicyLayoutGivesMinusKxInTheDomainSimulation) {
  for (const char* name : {"sm", "quadrotor"}) {  // da = 1 and da = 3
    SCOPED_TRACE(name);
    const Domain& domain = GetDomain(name);
    const Task t = MidRangeTask(domain);
    const LqrProblem p = MakeLqrProblem(domain, t, 0.1);
    const DareSolution s = SolveDare(p.system.A, p.system.B, p.Q, p.R);
    const Eigen::VectorXd theta = LqrPolicy(domain, t, 0.1);
    ASSERT_EQ(theta.size(), domain.spec().policy_dim());
    Rng rng(1);
    const Trajectory traj = domain.SimulatePolicy(t, t.x0, theta, 0.0, 5, RewardOptions(), rng);
    ASSERT_EQ(traj.failed_at, -1);
    for (int h = 0; h < 5; ++h) {
      const Eigen::VectorXd x = traj.states.row(h).transpose();
      const Eigen::VectorXd expected = -s.K * x;
      const Eigen::VectorXd actual = traj.actions.row(h).transpose();
      EXPECT_LE(MaxAbs(actual - expected), 1e-12 * std::max(1.0, MaxAbs(expected))) << "step " << h;
    }
  }
}

// Optimality, checked independently of the Riccati equation: the
// infinite-horizon cost sum_h x_h'Q x_h + a_h'R a_h of the closed loop on the
// discrete linear system is x0'P x0, and perturbing K only raises it (K is
// the minimiser for every start).
TEST(LqrTest, ClosedLoopCostIsTheQuadraticFormOfPAndMinimal) {
  const Domain& sm = GetDomain("sm");
  Rng rng(7);
  for (int n = 0; n < 4; ++n) {
    const Task t = SampleTask(sm.spec(), sm.spec().start_box, rng);
    const LqrProblem p = MakeLqrProblem(sm, t, 0.1);
    const DareSolution s = SolveDare(p.system.A, p.system.B, p.Q, p.R);
    for (const Eigen::Vector2d& x0 :
         {Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(t.x0)}) {
      const double value = x0.dot(s.P * x0);
      const double cost = ClosedLoopCost(p.system, p.Q, p.R, s.K, x0);
      EXPECT_NEAR(cost, value, 1e-8 * value);
      for (const Eigen::RowVector2d& dk :
           {Eigen::RowVector2d(1, 0), Eigen::RowVector2d(0, 1), Eigen::RowVector2d(-1, 1)}) {
        const Eigen::MatrixXd k_perturbed = s.K + 0.02 * MaxAbs(s.K) * Eigen::MatrixXd(dk);
        ASSERT_LT(SpectralRadius(p.system.A - p.system.B * k_perturbed), 1.0);
        EXPECT_GT(ClosedLoopCost(p.system, p.Q, p.R, k_perturbed, x0), cost);
      }
    }
  }
}

}  // namespace
}  // namespace tadell
