#include "supervised/base_learner.h"

#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Cholesky>

#include "core/check.h"

namespace tadell {
namespace {

void CheckFitShapes(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  if (x.rows() == 0) throw InputError("no samples to fit");
  TADELL_CHECK_EQ(x.rows(), y.size());
  if (!x.allFinite() || !y.allFinite()) throw InputError("a feature or target is not finite");
}

// The mean logistic objective of Eq. S3 at theta, with its gradient and
// Hessian (Eq. S4), P the penalty mask (a vector of its diagonal):
//   grad J = X'(p - y)/n + P theta/(C n),  hess J = X' diag(p(1-p)) X / n + P/(C n).
struct LogisticObjective {
  double value = 0.0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
};

// theta'P theta for the mask P of PenaltyMask: |theta|^2 with or without
// its last (intercept) entry, so P = I gives squaredNorm() bit for bit.
double MaskedSquaredNorm(const Eigen::VectorXd& theta, const Eigen::VectorXd& mask) {
  const Eigen::Index p = theta.size();
  return p > 0 && mask(p - 1) == 0.0 ? theta.head(p - 1).squaredNorm() : theta.squaredNorm();
}

double LogisticValue(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double c,
                     const Eigen::VectorXd& mask, const Eigen::VectorXd& theta) {
  const Eigen::VectorXd margin = x * theta;
  const double n = static_cast<double>(x.rows());
  double sum = 0.0;
  // log(1 + exp(-y~ m)) with y~ = +1 for label 1 and -1 for label 0.
  for (Eigen::Index i = 0; i < margin.size(); ++i)
    sum += Log1pExp(y[i] > 0.5 ? -margin[i] : margin[i]);
  return sum / n + MaskedSquaredNorm(theta, mask) / (2.0 * c * n);
}

LogisticObjective LogisticAt(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double c,
                             const Eigen::VectorXd& mask, const Eigen::VectorXd& theta) {
  const double n = static_cast<double>(x.rows());
  const Eigen::VectorXd p = Predict(Problem::kClassification, x, theta);
  const Eigen::VectorXd w = p.array() * (1.0 - p.array());
  LogisticObjective s;
  s.value = LogisticValue(x, y, c, mask, theta);
  s.gradient = x.transpose() * (p - y) / n + theta.cwiseProduct(mask) / (c * n);
  s.hessian = x.transpose() * w.asDiagonal() * x / n;
  s.hessian.diagonal() += mask / (c * n);
  return s;
}

void CheckFitLabels(const Eigen::VectorXd& y) {
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (y[i] != 0.0 && y[i] != 1.0) {
      std::ostringstream os;
      os << "label " << y[i] << " of sample " << i << " is not 0 or 1";
      throw InputError(os.str());
    }
  }
}

std::string LogisticNotConvergedMessage(int iterations, double gradient_norm, double tolerance) {
  std::ostringstream os;
  os << "the logistic base learner did not converge in " << iterations
     << " Newton iterations (gradient norm " << gradient_norm << " > base.tolerance " << tolerance
     << "); raise base.max_iterations, or lower base.c (a stronger penalty) if the "
        "classes are (nearly) separable";
  return os.str();
}

}  // namespace

double Sigmoid(double z) {
  if (z >= 0.0) return 1.0 / (1.0 + std::exp(-z));
  const double e = std::exp(z);
  return e / (1.0 + e);
}

double Log1pExp(double z) {
  // For z > 0, log(1 + e^z) = z + log(1 + e^-z): no overflow of e^z.
  return z > 0.0 ? z + std::log1p(std::exp(-z)) : std::log1p(std::exp(z));
}

Eigen::VectorXd PenaltyMask(Eigen::Index p, bool penalize_intercept) {
  Eigen::VectorXd mask = Eigen::VectorXd::Ones(p);
  if (!penalize_intercept && p > 0) mask(p - 1) = 0.0;
  return mask;
}

BaseFit FitRidge(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double beta,
                 bool penalize_intercept) {
  CheckFitShapes(x, y);
  TADELL_CHECK_GT(beta, 0.0);
  const double n = static_cast<double>(x.rows());
  BaseFit fit;
  // Eq. S2: Gamma = X'X/n + beta P is positive definite (P's one zero is at
  // the constant column, whose X'X/n entry is 1), so LLT applies.
  fit.gamma = x.transpose() * x / n;
  fit.gamma.diagonal() += beta * PenaltyMask(x.cols(), penalize_intercept);
  const Eigen::LLT<Eigen::MatrixXd> llt(fit.gamma);
  if (llt.info() != Eigen::Success)
    throw InputError(
        "the ridge normal equations X'X/n + beta P are not numerically positive definite; "
        "raise base.beta");
  fit.alpha = llt.solve(x.transpose() * y / n);
  return fit;
}

BaseFit FitLogistic(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double c,
                    const BaseLearnerOptions& options) {
  CheckFitShapes(x, y);
  CheckFitLabels(y);
  TADELL_CHECK_GT(c, 0.0);
  constexpr double kArmijo = 1e-4;  // sufficient decrease: J(new) <= J - kArmijo t g'step
  constexpr int kMaxHalvings = 60;  // a step of 2^-60 changes nothing in double precision
  constexpr double kRoundoff = 1e-14;  // relative changes below this are rounding
  const Eigen::VectorXd mask = PenaltyMask(x.cols(), options.penalize_intercept);
  BaseFit fit;
  fit.alpha = Eigen::VectorXd::Zero(x.cols());
  LogisticObjective state = LogisticAt(x, y, c, mask, fit.alpha);
  while (!(state.gradient.norm() <= options.tolerance)) {
    if (fit.iterations >= options.max_iterations)
      throw InputError(
          LogisticNotConvergedMessage(fit.iterations, state.gradient.norm(), options.tolerance));
    // The Hessian of Eq. S4 is positive definite (the penalty), so LDLT solves.
    const Eigen::VectorXd step = state.hessian.ldlt().solve(state.gradient);
    const double decrease = state.gradient.dot(step);  // the Newton decrement squared
    double t = 1.0;
    // Near the optimum the decrease falls below the rounding of J itself,
    // where the line search cannot tell better from worse: there the full
    // step is taken (Newton's quadratic region).
    if (decrease > kRoundoff * std::max(1.0, std::abs(state.value)))
      for (int h = 0; h < kMaxHalvings; ++h, t *= 0.5) {
        if (LogisticValue(x, y, c, mask, fit.alpha - t * step) <=
            state.value - kArmijo * t * decrease)
          break;
      }
    fit.alpha -= t * step;
    ++fit.iterations;
    state = LogisticAt(x, y, c, mask, fit.alpha);
    // Converged to double precision: a full step no longer moves alpha.
    if (t == 1.0 && step.lpNorm<Eigen::Infinity>() <=
                        kRoundoff * (1.0 + fit.alpha.lpNorm<Eigen::Infinity>()))
      break;
  }
  // Eq. S5: one half of the Hessian at alpha.
  fit.gamma = 0.5 * state.hessian;
  return fit;
}

BaseFit FitBase(Problem problem, const SupervisedTask& task, const BaseLearnerOptions& options) {
  try {
    if (problem == Problem::kRegression)
      return FitRidge(task.x, task.y, options.beta, options.penalize_intercept);
    return FitLogistic(task.x, task.y, options.c, options);
  } catch (const InputError& e) {
    throw InputError("task '" + task.name + "': " + e.what());
  }
}

double MeanLoss(Problem problem, const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                const Eigen::VectorXd& theta, const BaseLearnerOptions& options) {
  CheckFitShapes(x, y);
  const Eigen::VectorXd mask = PenaltyMask(x.cols(), options.penalize_intercept);
  if (problem == Problem::kClassification) return LogisticValue(x, y, options.c, mask, theta);
  // Eq. S1.
  return (y - x * theta).squaredNorm() / static_cast<double>(x.rows()) +
         options.beta * MaskedSquaredNorm(theta, mask);
}

Eigen::VectorXd Predict(Problem problem, const Eigen::MatrixXd& x, const Eigen::VectorXd& theta) {
  TADELL_CHECK_EQ(x.cols(), theta.size());
  Eigen::VectorXd out = x * theta;
  if (problem == Problem::kClassification) out = out.unaryExpr([](double z) { return Sigmoid(z); });
  return out;
}

}  // namespace tadell
