// The supervised variant's base learners (docs/supervised_method.md, section 1):
// the single-task fit alpha(t) of a task's data and Gamma(t), one half of the
// Hessian of the task's mean loss at alpha(t). The dictionary learners see
// only (alpha(t), Gamma(t), descriptor), exactly as in the RL family.
//
//   regression      J(theta) = (1/n) ||y - X theta||^2 + beta theta'P theta           (Eq. S1)
//                   alpha = (X'X/n + beta P)^(-1) X'y/n,  Gamma = X'X/n + beta P      (Eq. S2)
//   classification  J(theta) = (1/n) sum_i log(1 + exp(-y~_i theta'x_i))
//                              + theta'P theta / (2 C n),  y~ = 2 y - 1 in {-1, +1}    (Eq. S3)
//                   alpha = argmin J by Newton's method,
//                   Gamma = X' diag(p (1 - p)) X / (2 n) + P / (2 C n),
//                   p = sigmoid(X alpha)                                              (Eq. S5)
//
// P is the penalty mask: the identity but for a 0 at the intercept entry
// (the constant feature, x's last column), so the intercept is not shrunk
// and a column that is constant within a task gets weight exactly 0 there
// (docs/supervised_method.md, section 1). With base.penalize_intercept P = I,
// the penalty of the public ELLA implementation's landmine example. Gamma
// stays positive definite either way: X's constant column makes the
// intercept direction curved. C is scikit-learn's LogisticRegression C: it minimises
// C sum log-loss + ||theta||^2 / 2, which is C n J(theta), so both have the
// same minimiser. The public ELLA implementation's Gamma is X'X/(2n) for
// regression (ours / 2 at beta = 0) and has I/(2C) for the logistic penalty
// (not a constant factor of ours); docs/supervised_method.md, section 4, maps
// its mu and lambda onto ours.
#pragma once

#include <Eigen/Core>

#include "config/schema.h"
#include "supervised/task.h"

namespace tadell {

// The config section `base:`.
struct BaseLearnerOptions {
  // Ridge weight of Eq. S1, on the scale of the mean squared error. 1e-3
  // shrinks a fit with standardised features (X'X/n near I) by about 0.1%,
  // so with n >> d it is close to least squares, and it keeps Gamma = X'X/n
  // + beta I positive definite (the solve well posed) when n <= d, as in the
  // few-sample studies.
  double beta = 1e-3;
  // scikit-learn's LogisticRegression C (inverse penalty strength), Eq. S3;
  // 1.0 is scikit-learn's default.
  double c = 1.0;
  // Newton's method stops once the Euclidean norm of the gradient of the mean
  // objective J (Eq. S4) is <= tolerance, or once a full Newton step moves
  // no entry of theta by more than 1e-14 (1 + max |theta|): converged to
  // double precision, where an ill-conditioned Hessian can leave the
  // computed gradient above a tight tolerance.
  double tolerance = 1e-10;
  // Newton steps at most; not converging by then is an InputError.
  int max_iterations = 100;
  // false: the intercept entry is not penalised (P of Eqs. S1-S5 has a 0
  // there); true: P = I, the public ELLA implementation's penalty.
  bool penalize_intercept = false;

  template <class V>
  void Visit(V& v) {
    v("beta", beta, "ridge weight of the regression base learner (mean-loss scale)",
      config::Positive());
    v("c", c, "inverse penalty C of the logistic base learner (as in scikit-learn)",
      config::Positive());
    v("tolerance", tolerance, "Newton's method stops at gradient norm <= tolerance",
      config::Positive());
    v("max_iterations", max_iterations, "Newton steps at most (logistic base learner)",
      config::AtLeast(1));
    v("penalize_intercept", penalize_intercept,
      "penalise the intercept entry too (the public ELLA code's penalty); false: unpenalised");
  }
};

// A base learner's result: alpha(t) (d + 1), Gamma(t) ((d + 1) x (d + 1)) and
// the Newton steps taken (0 for the closed-form ridge fit).
struct BaseFit {
  Eigen::VectorXd alpha;
  Eigen::MatrixXd gamma;
  int iterations = 0;
};

// sigmoid(z) = 1 / (1 + exp(-z)), evaluated without overflow for any z.
double Sigmoid(double z);
// log(1 + exp(z)), evaluated without overflow or loss of precision for any z.
double Log1pExp(double z);

// The penalty mask P of Eqs. S1-S5 for p entries: ones, and a 0 at the
// intercept (the last entry) unless penalize_intercept.
Eigen::VectorXd PenaltyMask(Eigen::Index p, bool penalize_intercept);

// Eqs. S1-S2: the ridge minimiser by a Cholesky solve of the normal equations
// (X'X/n + beta P) theta = X'y/n, and Gamma = X'X/n + beta P, P =
// PenaltyMask(p, penalize_intercept). x is n x p with n >= 1, its last column
// the constant feature; beta > 0.
BaseFit FitRidge(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double beta,
                 bool penalize_intercept);

// Eqs. S3-S5: penalised logistic regression on labels y in {0, 1} with the
// inverse penalty `c` (not options.c, so a caller can vary C), by Newton's
// method with a backtracking (Armijo) line search from theta = 0, stopping by
// options.tolerance (or double-precision convergence, above) within
// options.max_iterations. Once the Newton decrease is below the rounding of
// J the full step is taken (no line search can judge it). Throws InputError
// when a label is not 0 or 1, or when it has not converged after
// max_iterations steps (the message gives the gradient norm and what to
// change).
BaseFit FitLogistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double c,
                    const BaseLearnerOptions& options);

// The fit of `problem`'s base learner to a task's data (beta or c from
// options); an InputError names the task: "task 'NAME': ...".
BaseFit FitBase(Problem problem, const SupervisedTask& task, const BaseLearnerOptions& options);

// The mean objective J(theta) of Eq. S1 (regression, options.beta) or Eq. S3
// (classification, options.c).
double MeanLoss(Problem problem, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                const Eigen::VectorXd& theta, const BaseLearnerOptions& options);

// The model's output on x: x theta (regression) or the probabilities
// sigmoid(x theta) of the label 1 (classification).
Eigen::VectorXd Predict(Problem problem, const Eigen::MatrixXd& x, const Eigen::VectorXd& theta);

}  // namespace tadell
