// The base policy-gradient estimators and the Hessian Gamma (docs/method.md, section 3),
// as pure functions of a batch of episode statistics.
#pragma once

#include <string>

#include <Eigen/Core>

#include "core/registry.h"
#include "domains/domain.h"

namespace tadell {

struct EnacInfo {
  double baseline = 0;  // v of [w; v]
  bool ridged = false;  // the least-squares system needed the ridge fallback
};

// Episodic Natural Actor-Critic (Peters & Schaal 2008): least squares of
// R_j on [psi_j, 1] gives [w; v]; w is the natural gradient. The psi columns
// are scaled to unit standard deviation before solving (as the reference
// code does) and a ridge term is added when the system is ill-conditioned
// (fewer episodes than d + 1, or a condition number above 1e6).
Eigen::VectorXd EnacGradient(const RolloutBatch& batch, EnacInfo* info = nullptr);

// Episodic REINFORCE (Williams 1992): g = (1/N) sum_j psi_j (R_j - b) with
// the variance-minimising per-component baseline
// b_i = sum_j psi_ji^2 R_j / sum_j psi_ji^2.
Eigen::VectorXd ReinforceGradient(const RolloutBatch& batch);

struct HessianOptions {
  bool diagonal = false;   // keep only the diagonal (as the authors' code for some domains)
  double ridge = 1e-6;     // added times mean(diag(Gamma)) to the diagonal
  bool normalize = false;  // divide by mean(diag(Gamma)): unit mean diagonal (gamma_weight)
};

// Gamma = (1/N) sum_j (-sum_h r_h^j) (1/sigma^2) sum_h (I_da kron x_h x_h')
// (PG-ELLA section 4.2), symmetrised, plus ridge * mean(diag) * I so it is
// positive definite. Action-major layout: block j of theta is action j.
// With `normalize`, that matrix divided by its mean diagonal (after the
// ridge; left as is if the mean diagonal is not positive), so its scale, the
// task's cost, no longer weights the task (docs/method.md, section 8).
Eigen::MatrixXd HessianGamma(const RolloutBatch& batch, double sigma, int action_dim,
                             const HessianOptions& options);

// A base learner: the ascent direction from a batch (before the step size).
using GradientEstimator = Eigen::VectorXd (*)(const RolloutBatch&);
using BaseLearnerRegistry = Registry<GradientEstimator>;
const BaseLearnerRegistry& BaseLearners();

}  // namespace tadell
