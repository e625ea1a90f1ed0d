// Exact tests of the quadrotor attitude model (docs/method.md, section 2.6, Bouabdallah &
// Siegwart 2005): state (roll, pitch, yaw, rolldot, pitchdot, yawdot), actions
// (u_roll, u_pitch, u_yaw) on top of hover thrust U1 = mass g, rotor speeds
// from the inverse mixing (W_i^2 clipped at 0), Wr = -W1 + W2 - W3 + W4, and
//   rolldd  = pitchd yawd (Iyy - Izz)/Ixx - (Jr/Ixx) pitchd Wr + (l/Ixx) u_roll
//   pitchdd = rolld yawd (Izz - Ixx)/Iyy + (Jr/Iyy) rolld Wr + (l/Iyy) u_pitch
//   yawdd   = rolld pitchd (Ixx - Iyy)/Izz + u_yaw/Izz
#include "domains/quadrotor.h"

#include <algorithm>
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
using State = Eigen::Matrix<double, 6, 1>;
using Action = Eigen::Vector3d;

// The constants of docs/method.md, section 2.6, transcribed, not taken from quadrotor.h.
constexpr double kMass = 0.65, kGravity = 9.81, kThrust = 3.13e-5, kDrag = 7.5e-7, kJr = 6.5e-5;

const Domain& Quad() { return GetDomain("quadrotor"); }

struct Frame {
  double ixx, iyy, izz, l;
};

Frame RandomFrame(Rng& rng) {
  return {rng.Uniform(4.5e-3, 6.5e-3), rng.Uniform(4.2e-3, 5.2e-3), rng.Uniform(1.5e-2, 2.1e-2),
          rng.Uniform(0.27, 0.30)};
}

Task QuadTask(const Frame& f, const State& x0 = State::Zero()) {
  return MakeTask({f.ixx, f.iyy, f.izz, f.l}, x0);
}

// The inverse mixing (docs/method.md, Eq. 17), each W_i^2 clipped at 0, and the signed speed sum.
double SpecWr(const Action& u) {
  const double u1 = kMass * kGravity;
  const double w1 = u1 / (4 * kThrust) + u[1] / (2 * kThrust) - u[2] / (4 * kDrag);
  const double w2 = u1 / (4 * kThrust) - u[0] / (2 * kThrust) + u[2] / (4 * kDrag);
  const double w3 = u1 / (4 * kThrust) - u[1] / (2 * kThrust) - u[2] / (4 * kDrag);
  const double w4 = u1 / (4 * kThrust) + u[0] / (2 * kThrust) + u[2] / (4 * kDrag);
  auto w = [](double sq) { return sq > 0 ? std::sqrt(sq) : 0.0; };
  return -w(w1) + w(w2) - w(w3) + w(w4);
}

State SpecDerivative(const Frame& f, const State& x, const Action& u, double jr = kJr) {
  const double wr = SpecWr(u);
  State d;
  d << x[3], x[4], x[5],
      x[4] * x[5] * (f.iyy - f.izz) / f.ixx - (jr / f.ixx) * x[4] * wr + (f.l / f.ixx) * u[0],
      x[3] * x[5] * (f.izz - f.ixx) / f.iyy + (jr / f.iyy) * x[3] * wr + (f.l / f.iyy) * u[1],
      x[3] * x[4] * (f.ixx - f.iyy) / f.izz + u[2] / f.izz;
  return d;
}

State RandomState(Rng& rng) {
  State x;
  for (int i = 0; i < 3; ++i) x[i] = rng.Uniform(-1.5, 1.5);
  for (int i = 3; i < 6; ++i) x[i] = rng.Uniform(-5, 5);
  return x;
}

TEST(QuadrotorTest, DerivativeIsTheSpecEquation) {
  Rng rng(131);
  for (int n = 0; n < 40; ++n) {
    const Frame f = RandomFrame(rng);
    const State x = RandomState(rng);
    // Small actions, and (every fourth) ones past what the rotors can give,
    // so that the clip of W_i^2 at 0 is exercised.
    const double scale = n % 4 == 3 ? 10.0 : 0.1;
    const Action u(scale * rng.Normal(), scale * rng.Normal(), 0.01 * scale * rng.Normal());
    const Eigen::VectorXd dx = Quad().Derivative(QuadTask(f), x, u);
    EXPECT_TRUE(MatricesNear(dx, SpecDerivative(f, x, u), 1e-12)) << n;
  }
}

// The inverse mixing must invert the forward definitions of the actions: pick rotor
// speeds near hover whose total thrust is U1, form u from
// u_roll = b_t (W4^2 - W2^2), u_pitch = b_t (W1^2 - W3^2),
// u_yaw = d_t (-W1^2 + W2^2 - W3^2 + W4^2), and Wr must come back.
TEST(QuadrotorTest, RotorSpeedSumInvertsTheForwardMixing) {
  Rng rng(137);
  const double hover = kMass * kGravity / (4 * kThrust);
  for (int n = 0; n < 20; ++n) {
    double w[4];
    for (int i = 0; i < 3; ++i) w[i] = std::sqrt(hover) * rng.Uniform(0.8, 1.2);
    const double w4sq = kMass * kGravity / kThrust - w[0] * w[0] - w[1] * w[1] - w[2] * w[2];
    ASSERT_GT(w4sq, 0);
    w[3] = std::sqrt(w4sq);
    const double sq[4] = {w[0] * w[0], w[1] * w[1], w[2] * w[2], w[3] * w[3]};
    const double u_roll = kThrust * (sq[3] - sq[1]), u_pitch = kThrust * (sq[0] - sq[2]);
    const double u_yaw = kDrag * (-sq[0] + sq[1] - sq[2] + sq[3]);
    EXPECT_NEAR(Quadrotor::RotorSpeedSum(u_roll, u_pitch, u_yaw), -w[0] + w[1] - w[2] + w[3], 1e-9);
  }
  EXPECT_EQ(Quadrotor::RotorSpeedSum(0, 0, 0), 0.0);  // exactly, at hover
}

// u_pitch = U1 drives W3^2 = U1/(4 b_t) - U1/(2 b_t) < 0: it is clipped to 0,
// so Wr = -W1 + W2 + W4 with W2 = W4 = sqrt(U1 / (4 b_t)).
TEST(QuadrotorTest, NegativeRotorSpeedSquaresAreClippedAtZero) {
  const double u1 = kMass * kGravity;
  const double hover = u1 / (4 * kThrust);
  const double w1 = std::sqrt(hover + u1 / (2 * kThrust));
  EXPECT_NEAR(Quadrotor::RotorSpeedSum(0, u1, 0), -w1 + 2 * std::sqrt(hover), 1e-10);
  // Without the clip the square root would be NaN.
  EXPECT_TRUE(std::isfinite(Quadrotor::RotorSpeedSum(1e3, -1e3, 1e3)));
}

// The linearisation at hover (derivation in quadrotor.cc): the gyroscopic
// terms are rate * Wr with Wr(0) = 0, so neither A nor B sees them.
TEST(QuadrotorTest, LinearizeIsTheIntegratorChainAndMatchesFiniteDifferences) {
  Rng rng(139);
  for (int n = 0; n < 10; ++n) {
    const Frame f = RandomFrame(rng);
    const Task t = QuadTask(f);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(6, 6), b = Eigen::MatrixXd::Zero(6, 3);
    a.topRightCorner(3, 3).setIdentity();
    b(3, 0) = f.l / f.ixx;
    b(4, 1) = f.l / f.iyy;
    b(5, 2) = 1 / f.izz;
    const Linearization lin = Quad().Linearize(t);
    EXPECT_TRUE(MatricesNear(lin.A, a, 1e-14));
    EXPECT_TRUE(MatricesNear(lin.B, b, 1e-14));
    const Linearization fd = FiniteDifferenceLinearization(Quad(), t);
    EXPECT_TRUE(MatricesNear(lin.A, fd.A, 1e-6));
    EXPECT_TRUE(MatricesNear(lin.B, fd.B, 1e-6));
  }
}

TEST(QuadrotorTest, ZeroActionStaysExactlyAtTheOrigin) {
  Rng rng(149);
  const Task t = QuadTask(RandomFrame(rng));
  Eigen::VectorXd x = State::Zero();
  for (int h = 0; h < 500; ++h) x = Quad().Step(t, x, Action::Zero());
  EXPECT_TRUE((x.array() == 0.0).all()) << x.transpose();
}

// With roll and pitch rates zero every coupling term has a zero factor, so a
// pure yaw rate is kept exactly and the yaw angle grows linearly; a yaw
// torque (which makes Wr non-zero) only changes the yaw rate.
TEST(QuadrotorTest, PureYawRateIsKeptWithoutCoupling) {
  Rng rng(151);
  const Frame f = RandomFrame(rng);
  State x0 = State::Zero();
  x0[2] = 0.2;
  x0[5] = 0.7;
  const Task t = QuadTask(f, x0);
  Eigen::VectorXd x = x0;
  const int steps = 300;
  for (int h = 0; h < steps; ++h) x = Quad().Step(t, x, Action::Zero());
  for (int i : {0, 1, 3, 4}) EXPECT_EQ(x[i], 0.0) << i;
  EXPECT_EQ(x[5], 0.7);
  EXPECT_NEAR(x[2], 0.2 + 0.7 * steps * 0.01, 1e-12);

  const double u_yaw = 2e-3;
  ASSERT_NE(SpecWr(Action(0, 0, u_yaw)), 0.0);
  x = x0;
  for (int h = 0; h < steps; ++h) x = Quad().Step(t, x, Action(0, 0, u_yaw));
  for (int i : {0, 1, 3, 4}) EXPECT_EQ(x[i], 0.0) << i;
  const double time = steps * 0.01;
  EXPECT_NEAR(x[5], 0.7 + u_yaw / f.izz * time, 1e-12);
  EXPECT_NEAR(x[2], 0.2 + 0.7 * time + 0.5 * u_yaw / f.izz * time * time, 1e-12);
}

// With Jr = 0 the gyroscopic term is gone: roll and pitch accelerations no
// longer depend on the yaw torque (which only acts through Wr there), and
// the difference from the model's Jr is exactly -(Jr/Ixx) pitchd Wr and
// +(Jr/Iyy) rolld Wr.
TEST(QuadrotorTest, GyroscopicTermVanishesWhenRotorInertiaIsZero) {
  Rng rng(157);
  for (int n = 0; n < 10; ++n) {
    const Frame f = RandomFrame(rng);
    const Quadrotor::Params with = Quadrotor::FromVector({f.ixx, f.iyy, f.izz, f.l});
    EXPECT_EQ(with.Jr, kJr);  // the model's value
    Quadrotor::Params without = with;
    without.Jr = 0.0;
    const State x = RandomState(rng);
    // An action whose Wr is large enough for the term to show.
    Action u;
    do u = Action(0.05 * rng.Normal(), 0.05 * rng.Normal(), 1e-3 * rng.Normal());
    while (std::abs(SpecWr(u)) <= 1.0);
    const double wr = SpecWr(u);
    const State d_with = Quadrotor::Derivative(with, x, u);
    const State d_without = Quadrotor::Derivative(without, x, u);
    EXPECT_TRUE(MatricesNear(d_without, SpecDerivative(f, x, u, 0.0), 1e-12));
    EXPECT_NEAR(d_with[3] - d_without[3], -(kJr / f.ixx) * x[4] * wr, 1e-9);
    EXPECT_NEAR(d_with[4] - d_without[4], (kJr / f.iyy) * x[3] * wr, 1e-9);
    EXPECT_EQ(d_with[5], d_without[5]);
    // The yaw torque enters roll and pitch only through Wr.
    const Action u_other_yaw(u[0], u[1], -u[2]);
    const State d_other = Quadrotor::Derivative(without, x, u_other_yaw);
    EXPECT_EQ(d_other[3], d_without[3]);
    EXPECT_EQ(d_other[4], d_without[4]);
    EXPECT_NE(Quadrotor::Derivative(with, x, u_other_yaw)[3], d_with[3]);
  }
}

TEST(QuadrotorTest, FailureBoundsAreRollAndPitchAtHalfPi) {
  const double hp = std::numbers::pi / 2;
  auto s = [](double roll, double pitch, double yaw, double rate) {
    State x;
    x << roll, pitch, yaw, rate, rate, rate;
    return Eigen::VectorXd(x);
  };
  EXPECT_FALSE(Quad().Failed(s(hp - 1e-9, -hp + 1e-9, 100.0, 1e6)));  // yaw and rates free
  EXPECT_FALSE(Quad().Failed(s(-hp + 1e-9, hp - 1e-9, -100.0, -1e6)));
  EXPECT_TRUE(Quad().Failed(s(hp + 1e-9, 0, 0, 0)));
  EXPECT_TRUE(Quad().Failed(s(-hp - 1e-9, 0, 0, 0)));
  EXPECT_TRUE(Quad().Failed(s(0, hp + 1e-9, 0, 0)));
  EXPECT_TRUE(Quad().Failed(s(0, -hp - 1e-9, 0, 0)));
  EXPECT_TRUE(Quad().Failed(s(0, 0, std::numeric_limits<double>::quiet_NaN(), 0)));
}

// A constant roll torque from rest: roll = (l/Ixx) u t^2 / 2 = alpha t^2 / 2,
// and, through the gyroscopic term with the constant Wr of that action
// (Wr < 0: W2 + W4 < 2 W1 by concavity of the square root), pitch =
// (Jr/Iyy) Wr alpha t^3 / 6 to leading order. Both are polynomials of degree
// <= 3, which RK4 integrates exactly. Next order, roll and pitch rates drive
// a yaw rate (rolld pitchd (Ixx - Iyy)/Izz) that feeds back into pitch: a few
// percent of the pitch by the time of failure, and below 1e-6 in roll. The
// episode fails once roll > pi/2, partway through the horizon, and the rest
// earns r_fail.
TEST(QuadrotorTest, ConstantRollTorqueFailsPartwayAndPadsWithFailReward) {
  const Frame f{5.5e-3, 4.7e-3, 1.8e-2, 0.285};
  const double u_roll = 0.05, alpha = f.l / f.ixx * u_roll;
  const double wr = SpecWr(Action(u_roll, 0, 0));
  ASSERT_LT(wr, 0.0);
  const int horizon = 200;
  const RewardOptions reward{0.1, -9.0};
  Eigen::MatrixXd actions = Eigen::MatrixXd::Zero(horizon, 3);
  actions.col(0).setConstant(u_roll);
  const Trajectory traj = Quad().SimulateActions(QuadTask(f), State::Zero(), actions, reward);
  int expected = -1;
  for (int h = 0; h < horizon && expected < 0; ++h) {
    const double time = (h + 1) * 0.01;
    if (0.5 * alpha * time * time > std::numbers::pi / 2) expected = h;
  }
  ASSERT_GT(expected, 50);
  ASSERT_LT(expected, horizon - 10);
  EXPECT_EQ(traj.failed_at, expected);
  const int fail = traj.failed_at;
  ASSERT_GE(fail, 0);
  for (int h = 0; h <= fail; ++h) {
    const double time = h * 0.01;
    EXPECT_NEAR(traj.states(h, 0), 0.5 * alpha * time * time, 1e-6) << h;
    const double pitch = kJr / f.iyy * wr * alpha * time * time * time / 6;
    EXPECT_NEAR(traj.states(h, 1), pitch, 0.05 * std::abs(pitch) + 1e-15) << h;
  }
  for (int h = 0; h < fail; ++h) EXPECT_NE(traj.rewards[h], reward.fail_reward) << h;
  for (int h = fail; h < horizon; ++h) EXPECT_EQ(traj.rewards[h], reward.fail_reward) << h;
  EXPECT_GT(traj.states(fail + 1, 0), std::numbers::pi / 2);
  EXPECT_TRUE(traj.actions.row(fail + 1).array().isNaN().all());
}

}  // namespace
}  // namespace tadell
