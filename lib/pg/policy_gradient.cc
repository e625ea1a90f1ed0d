#include "pg/policy_gradient.h"

#include "core/check.h"

namespace tadell {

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
  rollout_.sigma = pg.sigma;
  rollout_.gamma = pg.gamma;
  rollout_.accumulate_score = true;
}

double PolicyGradient::Iterate(Eigen::VectorXd& theta, Rng& rng) const {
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
  return batch.MeanAverageReward();
}

void PolicyGradient::Run(Eigen::VectorXd& theta, int iterations,
                         const IterationStream& stream) const {
  for (int i = 0; i < iterations; ++i) {
    Rng rng = stream(i);
    Iterate(theta, rng);
  }
}

Eigen::MatrixXd PolicyGradient::Hessian(const Eigen::VectorXd& theta, Rng& rng) const {
  RolloutBatch batch;
  domain_.Rollouts(task_, theta, rollout_, pg_.trajectories, rng, &batch);
  return HessianGamma(batch, pg_.sigma, domain_.spec().action_dim(), pg_.Hessian());
}

double PolicyGradient::Evaluate(const Eigen::VectorXd& theta, int episodes, Rng& rng) const {
  RolloutOptions eval = rollout_;
  eval.accumulate_score = false;
  RolloutBatch batch;
  domain_.Rollouts(task_, theta, eval, episodes, rng, &batch);
  return batch.MeanAverageReward();
}

}  // namespace tadell
