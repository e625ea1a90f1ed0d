// Helpers shared by the domain tests: an RK4 of our own over the public
// Derivative (so a step length other than the domain's dt can be used), a
// central-difference linearisation, and an episode loop written from docs/method.md,
// section 2, that mirrors the order in which Rollouts draws its normals.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/rng.h"
#include "domains/domain.h"

namespace tadell::domain_test {

// Classic RK4 with the action held over the step (docs/method.md, section 2), for any dt.
inline Eigen::VectorXd Rk4Step(const Domain& domain, const Task& task, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& u, double dt) {
  const Eigen::VectorXd k1 = domain.Derivative(task, x, u);
  const Eigen::VectorXd k2 = domain.Derivative(task, x + 0.5 * dt * k1, u);
  const Eigen::VectorXd k3 = domain.Derivative(task, x + 0.5 * dt * k2, u);
  const Eigen::VectorXd k4 = domain.Derivative(task, x + dt * k3, u);
  return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// Central differences of Derivative at the origin: error O(h^2) from the
// nonlinearity plus O(eps / h) from rounding, both far below 1e-6 here.
inline Linearization FiniteDifferenceLinearization(const Domain& domain, const Task& task,
                                                   double h = 1e-6) {
  const int ds = domain.spec().state_dim();
  const int da = domain.spec().action_dim();
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(ds);
  const Eigen::VectorXd u0 = Eigen::VectorXd::Zero(da);
  Linearization lin;
  lin.A.resize(ds, ds);
  lin.B.resize(ds, da);
  for (int i = 0; i < ds; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(ds);
    e[i] = h;
    lin.A.col(i) =
        (domain.Derivative(task, x0 + e, u0) - domain.Derivative(task, x0 - e, u0)) / (2 * h);
  }
  for (int j = 0; j < da; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(da);
    e[j] = h;
    lin.B.col(j) =
        (domain.Derivative(task, x0, u0 + e) - domain.Derivative(task, x0, u0 - e)) / (2 * h);
  }
  return lin;
}

// max |a - b| <= rel * max(1, max |b|), elementwise over the matrix.
inline ::testing::AssertionResult MatricesNear(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                               double rel) {
  if (a.rows() != b.rows() || a.cols() != b.cols())
    return ::testing::AssertionFailure()
           << "shape " << a.rows() << "x" << a.cols() << " vs " << b.rows() << "x" << b.cols();
  const double scale = std::max(1.0, b.size() ? b.cwiseAbs().maxCoeff() : 0.0);
  const double err = a.size() ? (a - b).cwiseAbs().maxCoeff() : 0.0;
  if (err <= rel * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "max error " << err << " > " << rel << " * " << scale << "\nactual:\n"
         << a << "\nexpected:\n"
         << b;
}

// The RolloutBatch that docs/method.md, sections 1-3, defines, computed step by step with
// the public Step/Failed, one episode after the other. Streams as domain.h
// states: one NextU64() of `rng` is the key, episode e draws from
// Rng::ForStream(key, {e}): start x0 + start_noise * N(0, I) (ds normals,
// drawn even when start_noise is 0), then per step da normals for the policy noise;
// r_h = -||x_{h+1}|| - c_u ||a_h||; on failure that step and the rest of the
// horizon earn r_fail, no more normals are drawn and no more actions enter
// psi or sum x x'. Discounts are gamma^h for h = 0..H-1.
inline RolloutBatch ManualRollouts(const Domain& domain, const Task& task,
                                   const Eigen::VectorXd& theta, const RolloutOptions& o,
                                   int episodes, Rng& rng) {
  const int ds = domain.spec().state_dim();
  const int da = domain.spec().action_dim();
  Eigen::MatrixXd gain(da, ds);
  for (int j = 0; j < da; ++j)
    for (int i = 0; i < ds; ++i) gain(j, i) = theta[j * ds + i];  // action-major (docs/method.md)
  RolloutBatch b;
  b.psi = Eigen::MatrixXd::Zero(episodes, ds * da);
  b.disc_return = Eigen::VectorXd::Zero(episodes);
  b.reward_sum = Eigen::VectorXd::Zero(episodes);
  b.weighted_xx = Eigen::MatrixXd::Zero(ds, ds);
  b.horizon = o.horizon;
  const std::uint64_t key = rng.NextU64();
  for (int e = 0; e < episodes; ++e) {
    Rng episode_rng = Rng::ForStream(key, {static_cast<std::uint64_t>(e)});
    Eigen::VectorXd x(ds);
    for (int i = 0; i < ds; ++i) x[i] = task.x0[i] + o.start_noise * episode_rng.Normal();
    std::vector<double> rewards;
    Eigen::MatrixXd xx = Eigen::MatrixXd::Zero(ds, ds);
    bool failed = false;
    for (int h = 0; h < o.horizon; ++h) {
      if (failed) {
        rewards.push_back(o.reward.fail_reward);
        continue;
      }
      Eigen::VectorXd eps(da);
      for (int j = 0; j < da; ++j) eps[j] = o.sigma * episode_rng.Normal();
      const Eigen::VectorXd a = gain * x + eps;
      const Eigen::VectorXd next = domain.Step(task, x, a);
      // The score of a ~ N(Theta x, sigma^2 I): block j is eps_j x / sigma^2.
      const double w = std::pow(o.gamma, h) / (o.sigma * o.sigma);
      for (int j = 0; j < da; ++j)
        for (int i = 0; i < ds; ++i) b.psi(e, j * ds + i) += w * eps[j] * x[i];
      xx += x * x.transpose();
      if (domain.Failed(next)) {
        failed = true;
        ++b.failures;
        rewards.push_back(o.reward.fail_reward);
      } else {
        rewards.push_back(-next.norm() - o.reward.action_cost * a.norm());
        x = next;
      }
    }
    for (int h = 0; h < o.horizon; ++h) {
      b.reward_sum[e] += rewards[h];
      b.disc_return[e] += std::pow(o.gamma, h) * rewards[h];
    }
    b.weighted_xx += -b.reward_sum[e] * xx;
  }
  return b;
}

inline void ExpectBatchesNear(const RolloutBatch& actual, const RolloutBatch& expected,
                              double rel) {
  EXPECT_EQ(actual.horizon, expected.horizon);
  EXPECT_EQ(actual.failures, expected.failures);
  EXPECT_TRUE(MatricesNear(actual.reward_sum, expected.reward_sum, rel)) << "reward_sum";
  EXPECT_TRUE(MatricesNear(actual.disc_return, expected.disc_return, rel)) << "disc_return";
  EXPECT_TRUE(MatricesNear(actual.psi, expected.psi, rel)) << "psi";
  EXPECT_TRUE(MatricesNear(actual.weighted_xx, expected.weighted_xx, rel)) << "weighted_xx";
}

// A stabilising gain for any domain, from nothing but its public interface:
// the discrete LQR (state cost I, action cost r I, as docs/method.md, section 4.7) of the
// step map's Jacobian at the origin, by Riccati iteration. Returned as theta
// in the action-major layout of docs/method.md, section 1 (Theta = -K).
inline Eigen::VectorXd LqrTheta(const Domain& domain, const Task& task, double r = 0.1) {
  const int ds = domain.spec().state_dim();
  const int da = domain.spec().action_dim();
  const double h = 1e-6;
  Eigen::MatrixXd a(ds, ds), b(ds, da);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(ds), u0 = Eigen::VectorXd::Zero(da);
  for (int i = 0; i < ds; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(ds);
    e[i] = h;
    a.col(i) = (domain.Step(task, x0 + e, u0) - domain.Step(task, x0 - e, u0)) / (2 * h);
  }
  for (int j = 0; j < da; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(da);
    e[j] = h;
    b.col(j) = (domain.Step(task, x0, u0 + e) - domain.Step(task, x0, u0 - e)) / (2 * h);
  }
  const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(ds, ds);
  const Eigen::MatrixXd rr = r * Eigen::MatrixXd::Identity(da, da);
  Eigen::MatrixXd p = q, k(da, ds);
  for (int it = 0; it < 3000; ++it) {
    k = (rr + b.transpose() * p * b).ldlt().solve(b.transpose() * p * a);
    Eigen::MatrixXd next = q + a.transpose() * p * (a - b * k);
    next = 0.5 * (next + next.transpose()).eval();
    const bool converged = (next - p).cwiseAbs().maxCoeff() <= 1e-12 * p.cwiseAbs().maxCoeff();
    p = std::move(next);
    if (converged) break;
  }
  k = (rr + b.transpose() * p * b).ldlt().solve(b.transpose() * p * a);
  Eigen::VectorXd theta(ds * da);
  for (int j = 0; j < da; ++j)
    for (int i = 0; i < ds; ++i) theta[j * ds + i] = -k(j, i);
  return theta;
}

inline Task MakeTask(std::vector<double> params, Eigen::VectorXd x0) {
  Task t;
  t.params = std::move(params);
  t.x0 = std::move(x0);
  return t;
}

}  // namespace tadell::domain_test
