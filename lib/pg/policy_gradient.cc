#include "pg/policy_gradient.h"

#include <cmath>

#include "core/check.h"
#include "core/finite.h"
#include "core/format.h"

namespace tadell {

namespace {

// Divergence checks of one PG run (core/finite.h).
void RequireFinitePolicy(const Eigen::VectorXd& theta, const char* when) {
  if (!theta.allFinite()) throw DivergenceError(std::string("theta is non-finite ") + when);
}

void RequireFiniteReward(double reward) {
  if (!std::isfinite(reward))
    throw DivergenceError("the mean per-step reward of the batch is " + FormatDouble(reward));
}

}  // namespace

bool PgOptions::IsValid(std::string* error) const {
  if (!(sigma >= kMinPgSigma)) {
    if (error)
      *error = "'pg.sigma' must be >= " + FormatDouble(kMinPgSigma) + ", got " +
               FormatDouble(sigma) + " (Gamma and the score scale as 1/sigma^2)";
    return false;
  }
  return true;
}

Eigen::VectorXd PgOptions::ThetaInit(int d) const {
  if (theta_init.empty()) return Eigen::VectorXd::Zero(d);
  TADELL_CHECK_EQ(static_cast<int>(theta_init.size()), d);
  return Eigen::Map<const Eigen::VectorXd>(theta_init.data(), d);
}

PolicyGradient::PolicyGradient(const Domain& domain, const Task& task, const PgOptions& pg,
                               const RolloutOptions& rollout)
    : domain_(domain),
      task_(task),
      pg_(pg),
      rollout_(rollout),
      estimator_(BaseLearners().Get(pg.learner)) {
  if (std::string error; !pg.IsValid(&error)) throw InputError(error);
  rollout_.sigma = pg.sigma;
  rollout_.gamma = pg.gamma;
  rollout_.accumulate_score = true;
}

double PolicyGradient::Iterate(Eigen::VectorXd& theta, Rng& rng) const {
  RequireFinitePolicy(theta, "at the start of the iteration");
  RolloutOptions step_options = rollout_;
  step_options.accumulate_xx = false;  // the estimators read psi and the returns only
  RolloutBatch batch;
  domain_.Rollouts(task_, theta, step_options, pg_.trajectories, rng, &batch);
  Eigen::VectorXd step = estimator_(batch);
  if (pg_.normalize_step) {
    const double norm = step.norm();
    step = norm > 0 ? Eigen::VectorXd(step / norm) : Eigen::VectorXd::Zero(step.size());
  }
  if (step.allFinite()) theta += pg_.learning_rate * step;  // a degenerate batch takes no step
  if (!theta.allFinite())
    throw DivergenceError(
        "theta is non-finite after the step (eta = " + FormatDouble(pg_.learning_rate) +
        " times a step of norm " + FormatDouble(step.norm()) + ")");
  const double reward = batch.MeanAverageReward();
  RequireFiniteReward(reward);
  return reward;
}

void PolicyGradient::Run(Eigen::VectorXd& theta, int iterations,
                         const IterationStream& stream) const {
  for (int i = 0; i < iterations; ++i) {
    Rng rng = stream(i);
    Iterate(theta, rng);
  }
}

Eigen::MatrixXd PolicyGradient::Hessian(const Eigen::VectorXd& theta, Rng& rng) const {
  RequireFinitePolicy(theta, "where Gamma is estimated");
  RolloutBatch batch;
  RolloutOptions hessian_options = rollout_;
  if (pg_.hessian_horizon > 0) hessian_options.horizon = pg_.hessian_horizon;
  domain_.Rollouts(task_, theta, hessian_options, pg_.trajectories, rng, &batch);
  Eigen::MatrixXd gamma =
      HessianGamma(batch, pg_.sigma, domain_.spec().action_dim(), pg_.Hessian());
  if (!gamma.allFinite())
    throw DivergenceError("the Hessian Gamma is non-finite (its data is scaled by 1/sigma^2 = " +
                          FormatDouble(1.0 / (pg_.sigma * pg_.sigma)) + ")");
  return gamma;
}

double PolicyGradient::Evaluate(const Eigen::VectorXd& theta, int episodes, Rng& rng) const {
  RequireFinitePolicy(theta, "where its reward is measured");
  RolloutOptions eval = rollout_;
  eval.accumulate_score = false;
  RolloutBatch batch;
  domain_.Rollouts(task_, theta, eval, episodes, rng, &batch);
  const double reward = batch.MeanAverageReward();
  RequireFiniteReward(reward);
  return reward;
}

}  // namespace tadell
