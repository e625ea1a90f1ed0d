// The domain interface (docs/method.md, section 2): a family of continuous-time
// dynamical systems, one per task, integrated with RK4 under zero-order hold,
// with the reward, failure rule and linearisation every learner and test
// relies on.
//
// Concrete domains are plain structs with a pure Derivative(params, x, u)
// (see sm.h); DomainImpl<D> (domain_impl.h) turns one into a Domain with the
// episode loop compiled for its fixed state and action sizes.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/kernel.h"
#include "core/registry.h"
#include "core/rng.h"

namespace tadell {

struct ParamRange {
  std::string name;
  double lo = 0;
  double hi = 0;
  std::string doc;
};

struct Interval {
  double lo = 0;
  double hi = 0;
};

// What a domain is: the type record of OpenSpiel's games.
struct DomainSpec {
  std::string name;
  std::string summary;
  std::vector<std::string> state_names;
  std::vector<std::string> action_names;
  std::vector<ParamRange> params;   // the task descriptor, in this order
  std::vector<Interval> start_box;  // per state coordinate
  double dt = 0;
  std::string failure;       // human-readable failure rule
  std::string base_learner;  // the paper's choice (eNAC / REINFORCE)

  int state_dim() const { return static_cast<int>(state_names.size()); }
  int action_dim() const { return static_cast<int>(action_names.size()); }
  int policy_dim() const { return state_dim() * action_dim(); }
};

// One task: its physical parameters (in DomainSpec::params order) and its own
// start state x0, drawn once and kept (docs/method.md, section 2.2).
struct Task {
  std::vector<double> params;
  Eigen::VectorXd x0;
};

// Reward r_h = -||x_{h+1}|| - c_u ||a_h||, and r_fail for the failing step and
// every step after it (docs/method.md, section 2).
struct RewardOptions {
  double action_cost = 0.1;
  double fail_reward = -10.0;
};

struct RolloutOptions {
  int horizon = 100;
  double sigma = 0.5;         // policy noise std (docs/method.md, section 1: fixed, not learned)
  double gamma = 0.99;        // discount inside the estimators (docs/method.md, section 3)
  double start_noise = 0.01;  // episodes start at x0 + N(0, start_noise^2 I)
  RewardOptions reward;
  // When non-empty, every episode starts uniformly in this box instead of
  // at x0 + noise (the "whole-box" switch of docs/method.md, section 2.2).
  std::vector<Interval> start_box;
  // When false, only rewards are accumulated (evaluation episodes).
  bool accumulate_score = true;
  // When false (and accumulate_score true), weighted_xx is left zero: a
  // policy-gradient step needs only psi and the returns; the Hessian Gamma
  // needs it. Saves ds (ds + 1) / 2 multiply-adds per step.
  bool accumulate_xx = true;
};

// Per-episode sufficient statistics of a batch of N episodes: all that eNAC,
// REINFORCE, the Hessian Gamma and the learning curves need, so no
// trajectory is stored.
struct RolloutBatch {
  Eigen::MatrixXd psi;          // N x d: sum_h gamma^h grad log pi(a_h|x_h)
  Eigen::VectorXd disc_return;  // N: sum_h gamma^h r_h
  Eigen::VectorXd reward_sum;   // N: sum_h r_h (undiscounted, H terms)
  // ds x ds: sum_j (-reward_sum_j) sum_h x_h x_h' over the steps that took an
  // action: the data of the Hessian Gamma (docs/method.md, Eq. 23).
  Eigen::MatrixXd weighted_xx;
  int horizon = 0;
  long failures = 0;  // episodes that failed

  int size() const { return static_cast<int>(reward_sum.size()); }
  // The learning-curve statistic: mean over episodes of (1/H) sum_h r_h.
  double MeanAverageReward() const { return reward_sum.mean() / horizon; }
};

// One trajectory, step by step (tadell simulate, tests). Row h holds x_h, a_h
// and r_h. After a failure the state stays at the first out-of-bounds state,
// the action is NaN (none was applied) and the reward is r_fail.
struct Trajectory {
  Eigen::MatrixXd states;   // steps x ds
  Eigen::MatrixXd actions;  // steps x da
  Eigen::VectorXd rewards;  // steps
  int failed_at = -1;       // first step whose result left the bounds, or -1
};

struct Linearization {
  Eigen::MatrixXd A;  // ds x ds, d(xdot)/dx at the origin
  Eigen::MatrixXd B;  // ds x da, d(xdot)/du at the origin
};

class Domain {
 public:
  virtual ~Domain() = default;

  virtual const DomainSpec& spec() const = 0;

  // Continuous-time dynamics xdot = f(x, u) for the task's parameters.
  virtual Eigen::VectorXd Derivative(const Task& task, const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& u) const = 0;
  // One RK4 step of length dt with u held constant.
  virtual Eigen::VectorXd Step(const Task& task, const Eigen::VectorXd& x,
                               const Eigen::VectorXd& u) const = 0;
  // Whether x has left the domain's bounds or stopped being finite.
  virtual bool Failed(const Eigen::VectorXd& x) const = 0;
  // The analytic linearisation at the origin (x = 0, u = 0).
  virtual Linearization Linearize(const Task& task) const = 0;

  // N episodes of the linear Gaussian policy a ~ N(Theta x, sigma^2 I),
  // theta = vec of Theta in action-major layout (docs/method.md, section 1).
  // Randomness: the call takes one NextU64() `key` from `rng`, and episode e
  // draws its start state and then its action noise, step by step, from its
  // own stream Rng::ForStream(key, {e}). So an episode's numbers depend on
  // nothing but the batch's stream and e: not on how many episodes run
  // together, nor on when another episode fails.
  virtual void Rollouts(const Task& task, const Eigen::VectorXd& theta,
                        const RolloutOptions& options, int episodes, Rng& rng,
                        RolloutBatch* out) const = 0;
  // Rollouts with `lanes` (1, 2, 4 or 8) episodes advanced in lock step, on
  // the sse2 kernel. Every choice gives the same bits. lanes = 1 is the plain
  // one-episode-at-a-time loop (tests and benchmarks compare it).
  virtual void RolloutsInLockStep(const Task& task, const Eigen::VectorXd& theta,
                                  const RolloutOptions& options, int episodes, Rng& rng,
                                  RolloutBatch* out, int lanes) const = 0;
  // Rollouts on the given kernel (core/kernel.h), with its lane width; Rollouts
  // is this with ActiveKernel(). Every kernel gives the same bits. The CPU must
  // support the kernel (CpuSupports; a failed check otherwise).
  virtual void RolloutsOnKernel(const Task& task, const Eigen::VectorXd& theta,
                                const RolloutOptions& options, int episodes, Rng& rng,
                                RolloutBatch* out, Kernel kernel) const = 0;

  // One trajectory from exactly x0 (no start noise): with `theta` the policy
  // Theta x plus sigma noise; with `actions` (steps x da) those actions.
  virtual Trajectory SimulatePolicy(const Task& task, const Eigen::VectorXd& x0,
                                    const Eigen::VectorXd& theta, double sigma, int steps,
                                    const RewardOptions& reward, Rng& rng) const = 0;
  virtual Trajectory SimulateActions(const Task& task, const Eigen::VectorXd& x0,
                                     const Eigen::MatrixXd& actions,
                                     const RewardOptions& reward) const = 0;
};

using DomainRegistry = Registry<std::shared_ptr<const Domain>>;

// Every registered domain (registry.cc lists them).
const DomainRegistry& Domains();
inline const Domain& GetDomain(const std::string& name) { return *Domains().Get(name); }

// Draws a task: parameters uniform in their ranges, x0 uniform in the box.
Task SampleTask(const DomainSpec& spec, const std::vector<Interval>& start_box, Rng& rng);

// Named-parameter helper for the CLI and tests ("m=1,d=0.1,k=2"). Throws
// InputError naming missing or unknown parameters.
std::vector<double> ParamsFromNamed(const DomainSpec& spec,
                                    const std::vector<std::pair<std::string, double>>& named);

}  // namespace tadell
