// DomainImpl<D>: the episode loop of SPEC section 2, compiled once per
// concrete domain with fixed-size Eigen types, so a simulation step does no
// allocation and no virtual call.
//
// A concrete domain D provides:
//   static constexpr int kStateDim, kActionDim;
//   struct Params;  static Params FromVector(const std::vector<double>&);
//   static DomainSpec Spec();
//   template <class S, class A> static S Derivative(const Params&, const S&, const A&);
//   template <class S> static bool OutOfBounds(const S&);
//   static Linearization Linearize(const Params&);
#pragma once

#include <cmath>
#include <limits>

#include "core/check.h"
#include "domains/domain.h"

namespace tadell {

template <class D>
class DomainImpl final : public Domain {
 public:
  static constexpr int kS = D::kStateDim;
  static constexpr int kA = D::kActionDim;
  using State = Eigen::Matrix<double, kS, 1>;
  using Action = Eigen::Matrix<double, kA, 1>;
  using Gain = Eigen::Matrix<double, kA, kS>;  // Theta
  using Params = typename D::Params;

  DomainImpl() : spec_(D::Spec()) {
    TADELL_CHECK_EQ(spec_.state_dim(), kS);
    TADELL_CHECK_EQ(spec_.action_dim(), kA);
  }

  const DomainSpec& spec() const override { return spec_; }

  // Classic RK4 with the action held over the step.
  static State Rk4(const Params& p, const State& x, const Action& u, double dt) {
    const State k1 = D::Derivative(p, x, u);
    const State k2 = D::Derivative(p, State(x + 0.5 * dt * k1), u);
    const State k3 = D::Derivative(p, State(x + 0.5 * dt * k2), u);
    const State k4 = D::Derivative(p, State(x + dt * k3), u);
    return x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }

  static bool IsFailure(const State& x) { return !x.allFinite() || D::OutOfBounds(x); }

  // theta[j*ds + i] = Theta(j, i) (SPEC section 1, action-major).
  static Gain ToGain(const Eigen::VectorXd& theta) {
    TADELL_CHECK_EQ(theta.size(), kS * kA);
    Gain g;
    for (int j = 0; j < kA; ++j)
      for (int i = 0; i < kS; ++i) g(j, i) = theta[j * kS + i];
    return g;
  }

  // The one episode loop. act(h, x) returns a_h; step(h, x_h, a_h, r_h) sees
  // every step that took an action (the failing one earns r_fail);
  // tail(h, x, r_fail) is called once after a failure, with x the first
  // out-of-bounds state: steps h..H-1 (possibly none) all earn r_fail.
  template <class Act, class StepFn, class Tail>
  void Episode(const Params& p, State x, int horizon, const RewardOptions& reward, Act&& act,
               StepFn&& step, Tail&& tail) const {
    const double dt = spec_.dt;
    for (int h = 0; h < horizon; ++h) {
      const Action a = act(h, x);
      const State next = Rk4(p, x, a, dt);
      if (IsFailure(next)) {
        step(h, x, a, reward.fail_reward);
        tail(h + 1, next, reward.fail_reward);
        return;
      }
      step(h, x, a, -next.norm() - reward.action_cost * a.norm());
      x = next;
    }
  }

  Eigen::VectorXd Derivative(const Task& task, const Eigen::VectorXd& x,
                             const Eigen::VectorXd& u) const override {
    return D::Derivative(D::FromVector(task.params), State(x), Action(u));
  }

  Eigen::VectorXd Step(const Task& task, const Eigen::VectorXd& x,
                       const Eigen::VectorXd& u) const override {
    return Rk4(D::FromVector(task.params), State(x), Action(u), spec_.dt);
  }

  bool Failed(const Eigen::VectorXd& x) const override { return IsFailure(State(x)); }

  Linearization Linearize(const Task& task) const override {
    return D::Linearize(D::FromVector(task.params));
  }

  void Rollouts(const Task& task, const Eigen::VectorXd& theta, const RolloutOptions& o,
                int episodes, Rng& rng, RolloutBatch* out) const override {
    TADELL_CHECK_GT(episodes, 0);
    TADELL_CHECK_GT(o.horizon, 0);
    TADELL_CHECK_EQ(task.x0.size(), kS);
    const Params p = D::FromVector(task.params);
    const Gain gain = ToGain(theta);
    const bool score = o.accumulate_score;
    if (score) TADELL_CHECK_GT(o.sigma, 0.0);
    const double inv_var = score ? 1.0 / (o.sigma * o.sigma) : 0.0;
    const bool whole_box = !o.start_box.empty();
    if (whole_box) TADELL_CHECK_EQ(static_cast<int>(o.start_box.size()), kS);

    out->psi.setZero(score ? episodes : 0, kS * kA);
    out->disc_return.setZero(episodes);
    out->reward_sum.setZero(episodes);
    out->weighted_xx.setZero(kS, kS);
    out->horizon = o.horizon;
    out->failures = 0;

    const State x0 = task.x0;
    Eigen::Matrix<double, kS, kS> xx_total = Eigen::Matrix<double, kS, kS>::Zero();
    for (int e = 0; e < episodes; ++e) {
      State start;
      for (int i = 0; i < kS; ++i)
        start[i] = whole_box ? rng.Uniform(o.start_box[i].lo, o.start_box[i].hi)
                             : x0[i] + o.start_noise * rng.Normal();
      Gain psi = Gain::Zero();  // score sum, as a da x ds matrix
      Eigen::Matrix<double, kS, kS> xx = Eigen::Matrix<double, kS, kS>::Zero();
      double disc = 0.0, sum = 0.0, discount = 1.0;
      Action noise;
      auto act = [&](int, const State& x) -> Action {
        for (int j = 0; j < kA; ++j) noise[j] = o.sigma * rng.Normal();
        return gain * x + noise;
      };
      auto step = [&](int, const State& x, const Action&, double r) {
        if (score) {
          // grad log pi block j = (a_j - Theta_j x) x / sigma^2 (SPEC 1).
          psi.noalias() += (discount * inv_var) * noise * x.transpose();
          xx.noalias() += x * x.transpose();
        }
        disc += discount * r;
        sum += r;
        discount *= o.gamma;
      };
      auto tail = [&](int h, const State&, double r) {
        const int remaining = o.horizon - h;
        // sum_{i<remaining} gamma^i = (1 - gamma^remaining) / (1 - gamma)
        const double geometric =
            o.gamma == 1.0 ? remaining : (1.0 - std::pow(o.gamma, remaining)) / (1.0 - o.gamma);
        disc += discount * geometric * r;
        sum += remaining * r;
        ++out->failures;
      };
      Episode(p, start, o.horizon, o.reward, act, step, tail);
      if (score) {
        for (int j = 0; j < kA; ++j)
          for (int i = 0; i < kS; ++i) out->psi(e, j * kS + i) = psi(j, i);
        xx_total.noalias() += (-sum) * xx;
      }
      out->disc_return[e] = disc;
      out->reward_sum[e] = sum;
    }
    out->weighted_xx = xx_total;
  }

  Trajectory SimulatePolicy(const Task& task, const Eigen::VectorXd& x0,
                            const Eigen::VectorXd& theta, double sigma, int steps,
                            const RewardOptions& reward, Rng& rng) const override {
    const Gain gain = ToGain(theta);
    return Record(task, x0, steps, reward, [&](int, const State& x) -> Action {
      Action a = gain * x;
      if (sigma > 0)
        for (int j = 0; j < kA; ++j) a[j] += sigma * rng.Normal();
      return a;
    });
  }

  Trajectory SimulateActions(const Task& task, const Eigen::VectorXd& x0,
                             const Eigen::MatrixXd& actions,
                             const RewardOptions& reward) const override {
    TADELL_CHECK_EQ(actions.cols(), kA);
    return Record(task, x0, static_cast<int>(actions.rows()), reward,
                  [&](int h, const State&) -> Action { return actions.row(h).transpose(); });
  }

 private:
  template <class Act>
  Trajectory Record(const Task& task, const Eigen::VectorXd& x0, int steps,
                    const RewardOptions& reward, Act&& act) const {
    TADELL_CHECK_EQ(x0.size(), kS);
    TADELL_CHECK_GE(steps, 0);
    Trajectory t;
    t.states.resize(steps, kS);
    t.actions.resize(steps, kA);
    t.rewards.resize(steps);
    auto step = [&](int h, const State& x, const Action& a, double r) {
      t.states.row(h) = x.transpose();
      t.actions.row(h) = a.transpose();
      t.rewards[h] = r;
    };
    auto tail = [&](int h, const State& x, double r) {
      t.failed_at = h - 1;
      for (int i = h; i < steps; ++i) {
        t.states.row(i) = x.transpose();
        t.actions.row(i).setConstant(std::numeric_limits<double>::quiet_NaN());
        t.rewards[i] = r;
      }
    };
    Episode(D::FromVector(task.params), State(x0), steps, reward, act, step, tail);
    return t;
  }

  DomainSpec spec_;
};

}  // namespace tadell
