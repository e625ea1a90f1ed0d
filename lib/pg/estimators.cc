#include "pg/estimators.h"

#include <cmath>

#include <Eigen/Dense>

#include "core/check.h"

namespace tadell {

namespace {
Eigen::VectorXd EnacDirection(const RolloutBatch& batch) { return EnacGradient(batch); }
}  // namespace

Eigen::VectorXd EnacGradient(const RolloutBatch& batch, EnacInfo* info) {
  const int n = batch.size();
  const int d = static_cast<int>(batch.psi.cols());
  TADELL_CHECK_EQ(batch.psi.rows(), n);
  TADELL_CHECK_GT(n, 0);
  // Unit-standard-deviation scaling of each psi column (undone below).
  Eigen::VectorXd scale(d);
  for (int i = 0; i < d; ++i) {
    const double mean = batch.psi.col(i).mean();
    const double var = (batch.psi.col(i).array() - mean).square().mean();
    scale[i] = var > 1e-300 ? std::sqrt(var) : 1.0;
  }
  Eigen::MatrixXd phi(n, d + 1);
  phi.leftCols(d) = batch.psi * scale.cwiseInverse().asDiagonal();
  phi.col(d).setOnes();
  Eigen::MatrixXd gram = phi.transpose() * phi;
  const Eigen::VectorXd rhs = phi.transpose() * batch.disc_return;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram, Eigen::EigenvaluesOnly);
  const double max_eig = std::max(eig.eigenvalues().maxCoeff(), 1e-300);
  const double min_eig = eig.eigenvalues().minCoeff();
  const bool ill = n < d + 1 || min_eig < 1e-12 * max_eig;
  if (ill) gram.diagonal().array() += 1e-6 * max_eig;
  const Eigen::VectorXd c = gram.ldlt().solve(rhs);
  if (info) {
    info->baseline = c[d];
    info->ridged = ill;
  }
  return c.head(d).cwiseQuotient(scale);
}

Eigen::VectorXd ReinforceGradient(const RolloutBatch& batch) {
  const int n = batch.size();
  TADELL_CHECK_GT(n, 0);
  const Eigen::ArrayXXd psi = batch.psi.array();
  const Eigen::ArrayXXd psi2 = psi.square();
  const Eigen::VectorXd& r = batch.disc_return;
  const Eigen::ArrayXd num = (psi2.colwise() * r.array()).colwise().sum().transpose();
  const Eigen::ArrayXd den = psi2.colwise().sum().transpose();
  const Eigen::ArrayXd b = (den > 0).select(num / den.max(1e-300), 0.0);
  Eigen::VectorXd g(psi.cols());
  for (Eigen::Index i = 0; i < psi.cols(); ++i) g[i] = (psi.col(i) * (r.array() - b[i])).mean();
  return g;
}

Eigen::MatrixXd HessianGamma(const RolloutBatch& batch, double sigma, int action_dim,
                             const HessianOptions& options) {
  TADELL_CHECK_GT(sigma, 0.0);
  TADELL_CHECK_GT(batch.size(), 0);
  const Eigen::Index ds = batch.weighted_xx.rows();
  const Eigen::Index d = ds * action_dim;
  const Eigen::MatrixXd block =
      batch.weighted_xx / (static_cast<double>(batch.size()) * sigma * sigma);
  Eigen::MatrixXd gamma = Eigen::MatrixXd::Zero(d, d);
  for (int j = 0; j < action_dim; ++j) gamma.block(j * ds, j * ds, ds, ds) = block;  // I_da kron W
  gamma = 0.5 * (gamma + gamma.transpose()).eval();
  // Through a copy: assigning gamma.diagonal().asDiagonal() to gamma itself
  // aliases (Eigen zeroes the destination first, then reads a zero diagonal).
  if (options.diagonal) gamma = Eigen::MatrixXd(gamma.diagonal().asDiagonal());
  const double mean_diag = gamma.diagonal().mean();
  gamma.diagonal().array() += options.ridge * (mean_diag > 0 ? mean_diag : 1.0);
  if (options.normalize) {
    const double scale = gamma.diagonal().mean();
    if (scale > 0) gamma /= scale;
  }
  return gamma;
}

const BaseLearnerRegistry& BaseLearners() {
  static const BaseLearnerRegistry registry = [] {
    BaseLearnerRegistry r("base learner");
    r.Add("enac", "episodic Natural Actor-Critic (Peters & Schaal 2008)", &EnacDirection);
    r.Add("reinforce", "episodic REINFORCE with per-component optimal baseline (Williams 1992)",
          &ReinforceGradient);
    return r;
  }();
  return registry;
}

}  // namespace tadell
