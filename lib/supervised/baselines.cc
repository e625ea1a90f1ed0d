#include "supervised/baselines.h"

#include <cmath>
#include <string>

#include "core/check.h"

namespace tadell {

Eigen::VectorXd MeanModel(const std::vector<Eigen::VectorXd>& alphas) {
  TADELL_CHECK(!alphas.empty());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(alphas.front().size());
  for (const Eigen::VectorXd& a : alphas) {
    TADELL_CHECK_EQ(a.size(), sum.size());
    sum += a;
  }
  return sum / static_cast<double>(alphas.size());
}

int NearestDescriptor(const std::vector<Eigen::VectorXd>& phis, const Eigen::VectorXd& phi) {
  TADELL_CHECK(!phis.empty());
  int best = 0;
  double best_distance = 0.0;
  for (std::size_t i = 0; i < phis.size(); ++i) {
    TADELL_CHECK_EQ(phis[i].size(), phi.size());
    const double distance = (phis[i] - phi).squaredNorm();
    // Strictly nearer only, so a tie keeps the lowest index.
    if (i == 0 || distance < best_distance) {
      best = static_cast<int>(i);
      best_distance = distance;
    }
  }
  return best;
}

Eigen::VectorXd ConstantModel(Problem problem, const std::vector<SupervisedTask>& tasks) {
  TADELL_CHECK(!tasks.empty());
  double sum = 0.0, n = 0.0;
  for (const SupervisedTask& t : tasks) {
    sum += t.y.sum();
    n += static_cast<double>(t.y.size());
  }
  TADELL_CHECK_GT(n, 0.0);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(tasks.front().x.cols());
  const double mean = sum / n;
  if (problem == Problem::kRegression) {
    theta(theta.size() - 1) = mean;
  } else {
    if (!(mean > 0.0 && mean < 1.0))
      throw InputError("the constant model: the training rows hold one class only");
    theta(theta.size() - 1) = std::log(mean / (1.0 - mean));
  }
  return theta;
}

BaseFit PooledModel(Problem problem, const std::vector<SupervisedTask>& tasks,
                    const BaseLearnerOptions& options) {
  TADELL_CHECK(!tasks.empty());
  Eigen::Index rows = 0;
  for (const SupervisedTask& t : tasks) {
    TADELL_CHECK_EQ(t.x.cols(), tasks.front().x.cols());
    TADELL_CHECK_EQ(t.x.rows(), t.y.size());
    rows += t.x.rows();
  }
  Eigen::MatrixXd x(rows, tasks.front().x.cols());
  Eigen::VectorXd y(rows);
  Eigen::Index at = 0;
  for (const SupervisedTask& t : tasks) {
    x.middleRows(at, t.x.rows()) = t.x;
    y.segment(at, t.y.size()) = t.y;
    at += t.x.rows();
  }
  try {
    if (problem == Problem::kRegression) return FitRidge(x, y, options.beta, options.penalize_intercept);
    return FitLogistic(x, y, options.c, options);
  } catch (const InputError& e) {
    throw InputError("the pooled model of " + std::to_string(tasks.size()) + " tasks: " + e.what());
  }
}

}  // namespace tadell
