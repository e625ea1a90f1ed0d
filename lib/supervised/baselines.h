// The zero-shot baselines of the supervised variant that need no learner
// (docs/supervised_method.md, section 3): a model for a task known only by its
// descriptor, built from the training tasks' fits or data.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "supervised/base_learner.h"
#include "supervised/task.h"

namespace tadell {

// Eq. S10: the mean (1/T) sum_t alpha(t) of the training tasks' models (all of
// one size; at least one).
Eigen::VectorXd MeanModel(const std::vector<Eigen::VectorXd>& alphas);

// Eq. S11: the index of the descriptor in `phis` nearest to phi in Euclidean
// distance; of equally near ones the lowest index. At least one descriptor,
// all of phi's size.
int NearestDescriptor(const std::vector<Eigen::VectorXd>& phis, const Eigen::VectorXd& phi);

// Eq. S12: one base-learner fit (FitBase) on the union of the tasks' samples,
// stacked in task order (beta or c from options); an InputError reads "the
// pooled model of N tasks: ...".
// Eq. S14: the constant model of the tasks' pooled rows, theta = (0, ..., 0,
// b): b the mean target (regression) or the log-odds log(r / (1 - r)) of the
// share r of label 1 (classification; r strictly between 0 and 1) — what a
// model that learned nothing from the features predicts.
Eigen::VectorXd ConstantModel(Problem problem, const std::vector<SupervisedTask>& tasks);

BaseFit PooledModel(Problem problem, const std::vector<SupervisedTask>& tasks,
                    const BaseLearnerOptions& options);

}  // namespace tadell
