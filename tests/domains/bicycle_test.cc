// Exact tests of the bicycle (docs/method.md, section 2.5): the linear roll-balance model
//   phidd = A21 phi + A22 phidot + B21 T + B22 Tdot, V = 20, g = 9.81,
// with the head angle lambda given in degrees, dt = 0.01, failure |phi| > pi/2.
// The model is linear, so under zero-order hold its exact solution is the
// matrix exponential of the augmented [A B; 0 0]: these tests compare RK4
// against it, not just against tolerances.
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/rng.h"
#include "domain_test_util.h"
#include "domains/domain.h"

namespace tadell {
namespace {

using domain_test::FiniteDifferenceLinearization;
using domain_test::MakeTask;
using domain_test::MatricesNear;
using domain_test::Rk4Step;

constexpr double kDt = 0.01;

const Domain& BicycleDomain() { return GetDomain("bicycle"); }

struct Bike {
  double m, a, h, b, c, lambda_deg;
};

Bike RandomBike(Rng& rng) {
  return {rng.Uniform(10, 14), rng.Uniform(0.2, 0.6),  rng.Uniform(0.4, 0.8),
          rng.Uniform(1, 3),   rng.Uniform(0.05, 0.1), rng.Uniform(60, 80)};
}

Task BikeTask(const Bike& k, const Eigen::Vector2d& x0 = Eigen::Vector2d::Zero()) {
  return MakeTask({k.m, k.a, k.h, k.b, k.c, k.lambda_deg}, x0);
}

// docs/method.md, Eq. 16, written out here from that page: (A, B) of
// xdot = A x + B u for x = (phi, phidot), u = (T, Tdot).
void SpecMatrices(const Bike& k, Eigen::MatrixXd* a, Eigen::MatrixXd* b) {
  const double g = 9.81, v = 20.0;
  const double lambda = k.lambda_deg * std::numbers::pi / 180.0;  // degrees in the task
  const double dm = k.m * k.a * k.h, j = k.m * k.h * k.h;
  const double q = v * v * std::sin(lambda) - k.b * g * std::cos(lambda);
  a->resize(2, 2);
  b->resize(2, 2);
  *a << 0, 1,  //
      -k.m * g * g * (k.b * k.h * std::cos(lambda) - k.a * k.c * std::sin(lambda)) / (j * q),
      -dm * v * g / (j * q);
  *b << 0, 0,  //
      k.b * (v * v * k.h - k.a * k.c * g) / (j * k.a * k.c * q),
      dm * v * k.b / (j * k.a * k.c * k.m * q);
}

// The augmented generator of the zero-order hold: d/dt [x; u] = M [x; u].
Eigen::Matrix4d Augmented(const Bike& k) {
  Eigen::MatrixXd a, b;
  SpecMatrices(k, &a, &b);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner(2, 2) = a;
  m.topRightCorner(2, 2) = b;
  return m;
}

// The exact state after holding u for time t: the top of exp(M t) [x; u].
Eigen::Vector2d ExactHold(const Eigen::Matrix4d& m, const Eigen::Vector2d& x,
                          const Eigen::Vector2d& u, double t) {
  Eigen::Vector4d z;
  z << x, u;
  const Eigen::Matrix4d e = (m * t).exp();
  return (e * z).head<2>();
}

TEST(BicycleTest, DerivativeIsTheSpecEquationWithLambdaInDegrees) {
  Rng rng(101);
  for (int n = 0; n < 20; ++n) {
    const Bike k = RandomBike(rng);
    Eigen::MatrixXd a, b;
    SpecMatrices(k, &a, &b);
    const Eigen::Vector2d x(rng.Uniform(-1.5, 1.5), rng.Uniform(-5, 5));
    const Eigen::Vector2d u(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
    const Eigen::VectorXd dx = BicycleDomain().Derivative(BikeTask(k), x, u);
    EXPECT_TRUE(MatricesNear(dx, a * x + b * u, 1e-13));
    // Reading lambda as radians would give a different system.
    Bike radians = k;
    radians.lambda_deg = k.lambda_deg * 180.0 / std::numbers::pi;
    Eigen::MatrixXd a_rad, b_rad;
    SpecMatrices(radians, &a_rad, &b_rad);
    EXPECT_FALSE(MatricesNear(dx, a_rad * x + b_rad * u, 1e-6));
  }
}

// On every corner of the parameter box Q > 0 and the coefficients are finite
// with fixed signs: b h cos(lambda) >= 1 * 0.4 * cos(80 deg) = 0.069 exceeds
// a c sin(lambda) <= 0.06, so A21 < 0; with A22 < 0 the unforced model of
// docs/method.md, Eq. 16, is a damped oscillator (stable), and torque tips it (B21 > 0).
TEST(BicycleTest, CoefficientsAreFiniteWithFixedSignsOnTheWholeRange) {
  const double lo[6] = {10, 0.2, 0.4, 1, 0.05, 60}, hi[6] = {14, 0.6, 0.8, 3, 0.1, 80};
  for (int corner = 0; corner < 64; ++corner) {
    std::vector<double> v(6);
    for (int i = 0; i < 6; ++i) v[i] = (corner >> i & 1) ? hi[i] : lo[i];
    const Linearization lin = BicycleDomain().Linearize(MakeTask(v, Eigen::Vector2d::Zero()));
    ASSERT_TRUE(lin.A.allFinite() && lin.B.allFinite()) << corner;
    EXPECT_LT(lin.A(1, 0), 0.0) << corner;
    EXPECT_LT(lin.A(1, 1), 0.0) << corner;
    EXPECT_GT(lin.B(1, 0), 0.0) << corner;
    EXPECT_GT(lin.B(1, 1), 0.0) << corner;
  }
}

TEST(BicycleTest, LinearizeIsTheSpecSystemAndMatchesFiniteDifferences) {
  Rng rng(103);
  for (int n = 0; n < 10; ++n) {
    const Bike k = RandomBike(rng);
    const Task t = BikeTask(k);
    Eigen::MatrixXd a, b;
    SpecMatrices(k, &a, &b);
    const Linearization lin = BicycleDomain().Linearize(t);
    EXPECT_TRUE(MatricesNear(lin.A, a, 1e-13));
    EXPECT_TRUE(MatricesNear(lin.B, b, 1e-13));
    const Linearization fd = FiniteDifferenceLinearization(BicycleDomain(), t);
    EXPECT_TRUE(MatricesNear(lin.A, fd.A, 1e-6));
    EXPECT_TRUE(MatricesNear(lin.B, fd.B, 1e-6));
  }
}

// For a linear system under zero-order hold, one RK4 step is exactly the
// degree-4 Taylor polynomial of exp(M dt) applied to [x; u].
TEST(BicycleTest, StepIsTheQuarticTaylorPolynomialOfTheHoldExponential) {
  Rng rng(107);
  for (int n = 0; n < 10; ++n) {
    const Bike k = RandomBike(rng);
    const Eigen::Matrix4d mh = Augmented(k) * kDt;
    Eigen::Matrix4d taylor = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
    for (int p = 1; p <= 4; ++p) {
      term = (term * mh / p).eval();
      taylor += term;
    }
    const Eigen::Vector2d x(rng.Uniform(-1.5, 1.5), rng.Uniform(-3, 3));
    const Eigen::Vector2d u(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
    Eigen::Vector4d z;
    z << x, u;
    EXPECT_TRUE(
        MatricesNear(BicycleDomain().Step(BikeTask(k), x, u), (taylor * z).head<2>(), 1e-14));
  }
}

// Random piecewise-constant actions over 10 s: repeated Step calls follow the
// exact zero-order-hold solution to RK4 accuracy (local error
// ||M dt||^5 / 5!, about 1e-11 here). At dt = 0.2 the truncation dominates
// rounding, and halving dt must cut the error by about 2^4.
TEST(BicycleTest, StepFollowsTheMatrixExponentialSolution) {
  Rng rng(109);
  for (int n = 0; n < 4; ++n) {
    const Bike k = RandomBike(rng);
    const Task t = BikeTask(k);
    const Eigen::Matrix4d m = Augmented(k);
    Eigen::Vector2d x(rng.Uniform(0, 1), rng.Uniform(0, 1));
    Eigen::VectorXd y = x;
    double err = 0;
    for (int h = 0; h < 1000; ++h) {
      const Eigen::Vector2d u(0.3 * rng.Normal(), 0.3 * rng.Normal());
      x = ExactHold(m, x, u, kDt);
      y = BicycleDomain().Step(t, y, u);
      err = std::max(err, (y - x).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(err, 1e-9) << n;

    auto hold_error = [&](double dt, int steps) {
      const Eigen::Vector2d u(0.2, -0.1);
      Eigen::Vector2d exact(0.8, 0.4);
      Eigen::VectorXd rk = exact;
      double worst = 0;
      for (int h = 0; h < steps; ++h) {
        exact = ExactHold(m, exact, u, dt);
        rk = Rk4Step(BicycleDomain(), t, rk, u, dt);
        worst = std::max(worst, (rk - exact).cwiseAbs().maxCoeff());
      }
      return worst;
    };
    const double coarse = hold_error(0.2, 25), fine = hold_error(0.1, 50);
    EXPECT_GT(coarse, 1e-11);  // truncation, not rounding
    EXPECT_GT(coarse / fine, 10.0) << coarse << " vs " << fine;
  }
}

TEST(BicycleTest, FailureBoundIsAbsRollAboveHalfPi) {
  const double half_pi = std::numbers::pi / 2;
  const Domain& bike = BicycleDomain();
  EXPECT_FALSE(bike.Failed(Eigen::Vector2d(half_pi - 1e-9, 1e6)));  // phidot is unbounded
  EXPECT_FALSE(bike.Failed(Eigen::Vector2d(-half_pi + 1e-9, -1e6)));
  EXPECT_TRUE(bike.Failed(Eigen::Vector2d(half_pi + 1e-9, 0)));
  EXPECT_TRUE(bike.Failed(Eigen::Vector2d(-half_pi - 1e-9, 0)));
  EXPECT_TRUE(bike.Failed(Eigen::Vector2d(0, std::numeric_limits<double>::quiet_NaN())));
}

// docs/method.md, Eq. 11: r_h = -||x_{h+1}|| - c_u ||a_h||, the norm over both actions.
TEST(BicycleTest, RewardChargesTheNormOfBothActions) {
  const Task t = BikeTask({12, 0.4, 0.6, 2, 0.07, 70}, Eigen::Vector2d(0.3, 0.2));
  Eigen::MatrixXd actions(3, 2);
  actions << 0.3, -0.4, 0.0, 1.0, -1.2, 0.5;
  const RewardOptions reward{0.25, -10.0};
  const Trajectory traj = BicycleDomain().SimulateActions(t, t.x0, actions, reward);
  ASSERT_EQ(traj.failed_at, -1);
  Eigen::VectorXd x = t.x0;
  for (int h = 0; h < 3; ++h) {
    const Eigen::VectorXd u = actions.row(h).transpose();
    const Eigen::VectorXd next = BicycleDomain().Step(t, x, u);
    EXPECT_NEAR(traj.rewards[h], -next.norm() - 0.25 * u.norm(), 1e-14) << h;
    x = next;
  }
}

// A constant torque tips the bicycle past pi/2 partway through the horizon.
// The failing step comes from the exact solution; that step and every later
// one earn r_fail, and the trajectory keeps the first out-of-bounds state.
TEST(BicycleTest, ConstantTorqueFailsPartwayAndPadsWithFailReward) {
  const Bike k{12, 0.4, 0.6, 2, 0.07, 70};
  const Task t = BikeTask(k);
  const Eigen::Vector2d u(1.0, 0.0);
  const int horizon = 150;
  const RewardOptions reward{0.1, -11.0};
  Eigen::MatrixXd actions(horizon, 2);
  actions.rowwise() = u.transpose();
  const Trajectory traj = BicycleDomain().SimulateActions(t, t.x0, actions, reward);
  int expected = -1;
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  for (int h = 0; h < horizon && expected < 0; ++h) {
    x = ExactHold(Augmented(k), x, u, kDt);
    if (std::abs(x[0]) > std::numbers::pi / 2) expected = h;
  }
  ASSERT_GT(expected, 10);
  ASSERT_LT(expected, horizon - 10);
  EXPECT_EQ(traj.failed_at, expected);
  const int f = traj.failed_at;
  ASSERT_GE(f, 0);
  for (int h = 0; h < f; ++h) EXPECT_NE(traj.rewards[h], reward.fail_reward) << h;
  for (int h = f; h < horizon; ++h) EXPECT_EQ(traj.rewards[h], reward.fail_reward) << h;
  EXPECT_LE(traj.states(f, 0), std::numbers::pi / 2);
  EXPECT_GT(traj.states(f + 1, 0), std::numbers::pi / 2);
  EXPECT_EQ(traj.actions(f, 0), 1.0);
  EXPECT_TRUE(traj.actions.row(f + 1).array().isNaN().all());
}

}  // namespace
}  // namespace tadell
