// One policy-gradient learner on one task (docs/method.md, section 3): sample N
// episodes at theta, estimate a direction, theta <- theta + eta * step.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "config/schema.h"
#include "core/enum_names.h"
#include "domains/domain.h"
#include "pg/estimators.h"

namespace tadell {

// The smallest pg.sigma a run accepts. The score and the Hessian Gamma scale
// as 1/sigma^2 (docs/method.md, section 3), so below it Gamma is more than 10^12 times
// its data and the learners' products of Gamma overflow to inf and nan
// (sigma = 1e-100 did). Policies this close to deterministic have
// nothing to learn from anyway.
inline constexpr double kMinPgSigma = 1e-6;

// pg.hessian: the Hessian Gamma as the full matrix or its diagonal.
enum class HessianForm { kFull, kDiagonal };
template <>
struct EnumNames<HessianForm> {
  static constexpr NameTable<HessianForm, 2> kNames = {{
      {HessianForm::kFull, "full"},
      {HessianForm::kDiagonal, "diagonal"},
  }};
};

// pg.gamma_weight: how Gamma(t) weights task t in the learners (PgOptions).
enum class GammaWeight { kCost, kNormalized };
template <>
struct EnumNames<GammaWeight> {
  static constexpr NameTable<GammaWeight, 2> kNames = {{
      {GammaWeight::kCost, "cost"},
      {GammaWeight::kNormalized, "normalized"},
  }};
};

struct PgOptions {
  std::string learner = "enac";    // registered base learner
  double sigma = 0.5;              // policy noise standard deviation
  double learning_rate = 0.5;      // eta
  bool normalize_step = true;      // scale the step to unit length before eta
  int trajectories = 20;           // episodes per iteration (N)
  double gamma = 0.99;             // discount inside the estimators
  std::vector<double> theta_init;  // initial policy, empty = zeros (shared by every method)
  HessianForm hessian = HessianForm::kFull;  // full | diagonal
  double hessian_ridge = 1e-6;     // relative ridge on Gamma
  // How Gamma(t) weights task t in the learners (docs/method.md, section 8): cost = the
  // PG lower bound's Hessian as is (its scale is the task's cost -sum r, so
  // the worst policies weigh most); normalized = Gamma(t) / mean(diag(Gamma(t))),
  // unit mean diagonal, so every task counts equally in L, D and rho(t).
  GammaWeight gamma_weight = GammaWeight::kCost;
  // Steps of each episode of the Gamma batch; 0 = domain.horizon. The PG-ELLA
  // authors' code used 5 (with 100 rollouts).
  int hessian_horizon = 0;

  template <class V>
  void Visit(V& v) {
    v("learner", learner, "base policy-gradient learner", config::OneOf{BaseLearners().Names()});
    v("sigma", sigma, "policy noise standard deviation (fixed, not learned)", config::Positive());
    v("learning_rate", learning_rate, "step size eta", config::Positive());
    v("normalize_step", normalize_step, "scale each step to unit length before eta");
    v("trajectories", trajectories, "episodes per PG iteration (N)", config::AtLeast(1));
    v("gamma", gamma, "discount inside the estimators", config::Between(0.0, 1.0));
    v("theta_init", theta_init, "initial policy for every method, action-major; [] means zeros",
      config::AnyNumber());
    v("hessian", hessian, "Hessian Gamma: full matrix or its diagonal", config::Choice{});
    v("hessian_ridge", hessian_ridge, "ridge added to Gamma, times mean(diag(Gamma))",
      config::NonNegative());
    v("gamma_weight", gamma_weight,
      "task weighting of Gamma: cost = as estimated (scale -sum r); normalized = unit mean "
      "diagonal per task",
      config::Choice{});
    v("hessian_horizon", hessian_horizon,
      "steps of each episode of the Gamma batch; 0 = domain.horizon", config::AtLeast(0));
  }

  // Ceres' IsValid: false, with the reason in *error naming the key, when
  // sigma is below kMinPgSigma (the one range the YAML schema above cannot
  // say: Positive() admits 1e-100).
  bool IsValid(std::string* error) const;

  HessianOptions Hessian() const {
    return {hessian == HessianForm::kDiagonal, hessian_ridge,
            gamma_weight == GammaWeight::kNormalized};
  }
  Eigen::VectorXd ThetaInit(int d) const;  // zeros when theta_init is empty
};

// The random stream of the rollouts of one iteration.
using IterationStream = std::function<Rng(int iteration)>;

class PolicyGradient {
 public:
  PolicyGradient(const Domain& domain, const Task& task, const PgOptions& pg,
                 const RolloutOptions& rollout);

  // Throws InputError when !pg.IsValid().
  //
  // Finite or flagged (core/finite.h): every method throws DivergenceError,
  // saying what went non-finite, when its policy theta (given or after the
  // step), a batch's mean reward or Gamma is not finite; nothing else about
  // its results changes.

  // One iteration: N episodes at theta from `rng`, then the step.
  // Returns the batch's mean per-step reward (before the step).
  double Iterate(Eigen::VectorXd& theta, Rng& rng) const;

  // `iterations` iterations, the i-th drawing from stream(i).
  void Run(Eigen::VectorXd& theta, int iterations, const IterationStream& stream) const;

  // Gamma from N fresh episodes at theta (docs/method.md, section 3), each of
  // pg.hessian_horizon steps (0: the rollout's horizon), weighted as
  // pg.gamma_weight says.
  Eigen::MatrixXd Hessian(const Eigen::VectorXd& theta, Rng& rng) const;

  // Mean per-step reward of `episodes` episodes at theta (no score).
  double Evaluate(const Eigen::VectorXd& theta, int episodes, Rng& rng) const;

 private:
  const Domain& domain_;
  const Task& task_;
  PgOptions pg_;
  RolloutOptions rollout_;
  GradientEstimator estimator_;
};

}  // namespace tadell
