// Exact tests of the cart-pole (docs/method.md, section 2.4): a rigid pole, centre of mass
// at distance l from the pivot, I = m_p l^2 / 3 about its centre, viscous
// friction d on the cart, th = 0 upright and positive toward +x:
//   (m_c + m_p) xdd + m_p l cos(th) thdd = F - d xdot + m_p l thdot^2 sin(th)
//   m_p l cos(th) xdd + (I + m_p l^2) thdd = m_p g l sin(th)
#include <cmath>
#include <limits>
#include <numbers>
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

constexpr double kG = 9.81;

const Domain& CartPoleDomain() { return GetDomain("cartpole"); }

struct Pole {
  double m_c, m_p, l, d;
};

Task PoleTask(const Pole& p, const Eigen::Vector4d& x0 = Eigen::Vector4d::Zero()) {
  return MakeTask({p.m_c, p.m_p, p.l, p.d}, x0);
}

Pole RandomPole(Rng& rng) {
  return {rng.Uniform(0.5, 1.5), rng.Uniform(0.1, 0.2), rng.Uniform(0.2, 0.8),
          rng.Uniform(0.01, 0.09)};
}

Eigen::VectorXd Force(double f) { return Eigen::VectorXd::Constant(1, f); }

// The Lagrangian's energy. The pole's centre moves at
// (xdot + l cos(th) thdot, -l sin(th) thdot), so
// T = m_c xdot^2/2 + m_p |v_c|^2/2 + I thdot^2/2 and V = m_p g l cos(th).
// Its rate is dE/dt = (F - d xdot) xdot: conserved when d = 0 and F = 0.
double PoleEnergy(const Pole& p, const Eigen::VectorXd& s) {
  const double xdot = s[1], th = s[2], thdot = s[3];
  const double inertia = p.m_p * p.l * p.l / 3.0;
  const double vx = xdot + p.l * std::cos(th) * thdot;
  const double vy = -p.l * std::sin(th) * thdot;
  return 0.5 * p.m_c * xdot * xdot + 0.5 * p.m_p * (vx * vx + vy * vy) +
         0.5 * inertia * thdot * thdot + p.m_p * kG * p.l * std::cos(th);
}

TEST(CartPoleTest, DerivativeSatisfiesTheSpecEquationsOfMotion) {
  Rng rng(19);
  for (int n = 0; n < 50; ++n) {
    const Pole p = RandomPole(rng);
    const Eigen::Vector4d s(rng.Uniform(-5, 5), rng.Uniform(-3, 3),
                            rng.Uniform(-std::numbers::pi, std::numbers::pi), rng.Uniform(-6, 6));
    const double f = rng.Uniform(-20, 20);
    const Eigen::VectorXd ds = CartPoleDomain().Derivative(PoleTask(p), s, Force(f));
    ASSERT_EQ(ds.size(), 4);
    EXPECT_DOUBLE_EQ(ds[0], s[1]);
    EXPECT_DOUBLE_EQ(ds[2], s[3]);
    const double xdd = ds[1], thdd = ds[3], th = s[2], thdot = s[3];
    const double inertia = p.m_p * p.l * p.l / 3.0;
    const double rhs1 = f - p.d * s[1] + p.m_p * p.l * thdot * thdot * std::sin(th);
    const double rhs2 = p.m_p * kG * p.l * std::sin(th);
    const double eq1 = (p.m_c + p.m_p) * xdd + p.m_p * p.l * std::cos(th) * thdd - rhs1;
    const double eq2 =
        p.m_p * p.l * std::cos(th) * xdd + (inertia + p.m_p * p.l * p.l) * thdd - rhs2;
    const double scale = 1 + std::abs(rhs1) + std::abs(rhs2) + std::abs(xdd) + std::abs(thdd);
    EXPECT_NEAR(eq1, 0.0, 1e-12 * scale);
    EXPECT_NEAR(eq2, 0.0, 1e-12 * scale);
  }
}

TEST(CartPoleTest, EquilibriaAndMirrorSymmetry) {
  const Pole p{1.0, 0.15, 0.5, 0.05};
  const Task t = PoleTask(p);
  // Upright and hanging, at rest and unforced: equilibria.
  EXPECT_TRUE(MatricesNear(CartPoleDomain().Derivative(t, Eigen::Vector4d::Zero(), Force(0)),
                           Eigen::Vector4d::Zero(), 0.0));
  EXPECT_TRUE(MatricesNear(
      CartPoleDomain().Derivative(t, Eigen::Vector4d(2, 0, std::numbers::pi, 0), Force(0)),
      Eigen::Vector4d::Zero(), 1e-14));
  // Mirroring x -> -x (all four coordinates and F) mirrors the motion.
  const Eigen::Vector4d s(0.3, -0.7, 0.4, 1.3);
  EXPECT_TRUE(MatricesNear(CartPoleDomain().Derivative(t, -s, Force(-2.0)),
                           -CartPoleDomain().Derivative(t, s, Force(2.0)), 1e-14));
}

TEST(CartPoleTest, StepIsRk4OfDerivative) {
  const Task t = PoleTask({0.7, 0.12, 0.35, 0.03});
  const Eigen::Vector4d s(0.1, 0.2, 0.3, -0.4);
  EXPECT_TRUE(MatricesNear(CartPoleDomain().Step(t, s, Force(1.5)),
                           Rk4Step(CartPoleDomain(), t, s, Force(1.5), 0.05), 1e-14));
}

// Frictionless, unforced: E is conserved, and repeated Step calls keep it to
// RK4 accuracy. Both a swing about the hanging position and a fall from near
// upright through the bottom (fast rotation, cart pushed back and forth) are
// integrated; Step does not apply the failure bounds, so the fall goes on.
TEST(CartPoleTest, FrictionlessUnforcedStepConservesEnergy) {
  // RK4's energy error grows with (omega dt)^4: the swing stays slow, while
  // the fall of the shortest pole on the lightest cart whips through the
  // bottom (measured worst 1.4e-2 of m_p g l), hence a tolerance per start.
  const std::vector<std::pair<Eigen::Vector4d, double>> starts = {
      {Eigen::Vector4d(0, 0.3, std::numbers::pi - 0.6, 0.5), 2e-3},
      {Eigen::Vector4d(0, 0, 0.2, 0), 3e-2}};
  for (const Pole& p :
       {Pole{1.0, 0.15, 0.5, 0.0}, Pole{0.5, 0.2, 0.2, 0.0}, Pole{1.5, 0.1, 0.8, 0.0}}) {
    for (const auto& [s0, tolerance] : starts) {
      const Task t = PoleTask(p, s0);
      const double e0 = PoleEnergy(p, s0);
      const double scale = p.m_p * kG * p.l;  // the potential's amplitude
      Eigen::VectorXd s = s0;
      double worst = 0;
      for (int h = 0; h < 200; ++h) {  // 10 s
        s = CartPoleDomain().Step(t, s, Force(0.0));
        worst = std::max(worst, std::abs(PoleEnergy(p, s) - e0) / scale);
      }
      EXPECT_LT(worst, tolerance) << "l=" << p.l << " th0=" << s0[2];
      // Momentum in x is conserved too (no external horizontal force):
      // (m_c + m_p) xdot + m_p l cos(th) thdot.
      auto momentum = [&](const Eigen::VectorXd& v) {
        return (p.m_c + p.m_p) * v[1] + p.m_p * p.l * std::cos(v[2]) * v[3];
      };
      EXPECT_NEAR(momentum(s), momentum(s0), 1e-3 * (1 + std::abs(momentum(s0))));
    }
  }
}

// Halving dt shrinks the energy error by about 2^4 over the same 5 s.
TEST(CartPoleTest, EnergyErrorShrinksFourthOrderWhenDtIsHalved) {
  const Pole p{0.5, 0.2, 0.2, 0.0};  // the shortest, fastest pole
  const Eigen::Vector4d s0(0, 0, 0.2, 0);
  const Task t = PoleTask(p, s0);
  const double e0 = PoleEnergy(p, s0);
  auto energy_error = [&](double dt, int steps) {
    Eigen::VectorXd s = s0;
    double worst = 0;
    for (int h = 0; h < steps; ++h) {
      s = Rk4Step(CartPoleDomain(), t, s, Force(0.0), dt);
      worst = std::max(worst, std::abs(PoleEnergy(p, s) - e0));
    }
    return worst;
  };
  const double coarse = energy_error(0.05, 100);
  const double fine = energy_error(0.025, 200);
  EXPECT_GT(coarse, 1e-10);  // truncation, not rounding
  EXPECT_GT(coarse / fine, 10.0) << coarse << " vs " << fine;
}

// With friction and force, E(T) - E(0) must equal the work
// W = int (F - d xdot) xdot dt; W is integrated alongside the state with a
// fine RK4 so both sides are accurate. A sign error on d or F breaks this.
TEST(CartPoleTest, EnergyChangeEqualsWorkOfForceAndFriction) {
  const Pole p{0.8, 0.18, 0.6, 0.09};
  const double f = 0.8;
  const Eigen::Vector4d s0(0, 0.5, std::numbers::pi - 0.8, -0.5);
  const Task t = PoleTask(p, s0);
  Eigen::VectorXd y(5);  // state and accumulated work
  y << s0, 0.0;
  auto rate = [&](const Eigen::VectorXd& z) {
    Eigen::VectorXd r(5);
    r.head(4) = CartPoleDomain().Derivative(t, z.head(4), Force(f));
    r[4] = (f - p.d * z[1]) * z[1];
    return r;
  };
  const double dt = 0.005;
  for (int h = 0; h < 600; ++h) {
    const Eigen::VectorXd k1 = rate(y), k2 = rate(y + 0.5 * dt * k1);
    const Eigen::VectorXd k3 = rate(y + 0.5 * dt * k2), k4 = rate(y + dt * k3);
    y += (dt / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const double work = y[4];
  const double gained = PoleEnergy(p, y.head(4)) - PoleEnergy(p, s0);
  EXPECT_GT(std::abs(work), 0.05);  // the test has something to measure
  EXPECT_NEAR(gained, work, 1e-7);
}

// The linearisation of docs/method.md, Eq. 15, written out here from that page: with
// p = I (m_c + m_p) + m_c m_p l^2 and J = I + m_p l^2,
//   xdd  = (J (F - d xdot) - m_p^2 g l^2 th) / p
//   thdd = ((m_c + m_p) m_p g l th - m_p l (F - d xdot)) / p
TEST(CartPoleTest, LinearizeMatchesSpecFormula) {
  Rng rng(23);
  std::vector<Pole> poles = {{0.5, 0.1, 0.2, 0.01}, {1.5, 0.2, 0.8, 0.09}};
  for (int n = 0; n < 8; ++n) poles.push_back(RandomPole(rng));
  for (const Pole& c : poles) {
    const double inertia = c.m_p * c.l * c.l / 3;
    const double pp = inertia * (c.m_c + c.m_p) + c.m_c * c.m_p * c.l * c.l;
    const double jj = inertia + c.m_p * c.l * c.l;
    // Rows: d/dt of (x, xdot, th, thdot); columns (x, xdot, th, thdot).
    Eigen::MatrixXd a(4, 4), b(4, 1);
    a << 0, 1, 0, 0,                                                 //
        0, -jj * c.d / pp, -c.m_p * c.m_p * kG * c.l * c.l / pp, 0,  //
        0, 0, 0, 1,                                                  //
        0, c.m_p * c.l * c.d / pp, (c.m_c + c.m_p) * c.m_p * kG * c.l / pp, 0;
    b << 0, jj / pp, 0, -c.m_p * c.l / pp;
    const Linearization lin = CartPoleDomain().Linearize(PoleTask(c));
    EXPECT_TRUE(MatricesNear(lin.A, a, 1e-13));
    EXPECT_TRUE(MatricesNear(lin.B, b, 1e-13));
    // Physical signs: pushing +x accelerates the cart +x and tips the pole
    // back (-th); a pole leaning +th falls further +th (unstable upright).
    EXPECT_GT(lin.B(1, 0), 0);
    EXPECT_LT(lin.B(3, 0), 0);
    EXPECT_GT(lin.A(3, 2), 0);
  }
}

TEST(CartPoleTest, LinearizeMatchesFiniteDifferences) {
  Rng rng(29);
  for (int n = 0; n < 10; ++n) {
    const Task t = PoleTask(RandomPole(rng));
    const Linearization lin = CartPoleDomain().Linearize(t);
    const Linearization fd = FiniteDifferenceLinearization(CartPoleDomain(), t);
    EXPECT_TRUE(MatricesNear(lin.A, fd.A, 1e-6));
    EXPECT_TRUE(MatricesNear(lin.B, fd.B, 1e-6));
  }
}

TEST(CartPoleTest, FailureBoundsAreCartAt5AndPoleAtHalfPi) {
  const double half_pi = std::numbers::pi / 2;
  const Domain& cp = CartPoleDomain();
  EXPECT_FALSE(cp.Failed(Eigen::Vector4d(4.99, 1e3, half_pi - 1e-9, -1e3)));
  EXPECT_FALSE(cp.Failed(Eigen::Vector4d(-4.99, 0, -half_pi + 1e-9, 0)));
  EXPECT_TRUE(cp.Failed(Eigen::Vector4d(5.01, 0, 0, 0)));
  EXPECT_TRUE(cp.Failed(Eigen::Vector4d(-5.01, 0, 0, 0)));
  EXPECT_TRUE(cp.Failed(Eigen::Vector4d(0, 0, half_pi + 1e-9, 0)));
  EXPECT_TRUE(cp.Failed(Eigen::Vector4d(0, 0, -half_pi - 1e-9, 0)));
  EXPECT_TRUE(cp.Failed(Eigen::Vector4d(0, std::numeric_limits<double>::quiet_NaN(), 0, 0)));
}

// Unforced, from a small lean, the pole falls toward +th and the cart recoils
// toward -x; the episode fails partway once th > pi/2 and the rest of the
// horizon earns r_fail.
TEST(CartPoleTest, UnforcedPoleFallsAndFailsPartway) {
  const Task t = PoleTask({1.0, 0.15, 0.5, 0.05}, Eigen::Vector4d(0, 0, 0.05, 0));
  const int horizon = 100;
  const RewardOptions reward{0.1, -10.0};
  const Trajectory traj =
      CartPoleDomain().SimulateActions(t, t.x0, Eigen::MatrixXd::Zero(horizon, 1), reward);
  ASSERT_EQ(traj.rewards.size(), horizon);
  const int f = traj.failed_at;
  ASSERT_GT(f, 3);
  ASSERT_LT(f, horizon - 3);
  for (int h = 1; h <= f; ++h) {
    EXPECT_GT(traj.states(h, 2), traj.states(h - 1, 2)) << h;  // falling
    EXPECT_LT(traj.states(h, 0), 0.0) << h;                    // recoil
    EXPECT_NE(traj.rewards[h - 1], reward.fail_reward);
  }
  for (int h = f; h < horizon; ++h) EXPECT_EQ(traj.rewards[h], reward.fail_reward);
  EXPECT_GT(traj.states(f + 1, 2), std::numbers::pi / 2);
  EXPECT_LE(traj.states(f, 2), std::numbers::pi / 2);
  EXPECT_TRUE(std::isnan(traj.actions(f + 1, 0)));
  EXPECT_EQ(traj.actions(f, 0), 0.0);
}

// theta = 0 cannot balance the pole: every episode fails; the batch matches
// the manual loop with the same normals (several episodes, so the stream's
// position after a failed episode matters).
TEST(CartPoleTest, RolloutsOfFallingPolicyMatchManualLoop) {
  const Task t = PoleTask({1.2, 0.11, 0.7, 0.02}, Eigen::Vector4d(0.2, 0.1, 0.3, 0.05));
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(4);
  RolloutOptions o;
  o.horizon = 100;
  o.sigma = 0.5;
  o.start_noise = 0.01;
  Rng rng(31), mirror(31);
  RolloutBatch batch;
  CartPoleDomain().Rollouts(t, theta, o, 3, rng, &batch);
  EXPECT_EQ(batch.failures, 3);
  domain_test::ExpectBatchesNear(
      batch, domain_test::ManualRollouts(CartPoleDomain(), t, theta, o, 3, mirror), 1e-12);
  EXPECT_EQ(rng.Normal(), mirror.Normal());
}

}  // namespace
}  // namespace tadell
