#include "sparse/basis.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "core/check.h"

namespace tadell {

namespace {
// The side rows k of the Eq. 5 system, checked before anything is allocated:
// both factors positive and their product (in 64 bits) at most
// kMaxBasisSystem, whose square matrix of doubles (128 GiB) no machine here
// holds. Configs are refused long before (k <= 4 d, and the memory
// estimates of rl/resources.h and supervised/resources.h).
constexpr long long kMaxBasisSystem = 1LL << 17;
Eigen::Index BasisSystemSize(int rows, int k) {
  TADELL_CHECK_GT(rows, 0);
  TADELL_CHECK_GT(k, 0);
  const long long n = static_cast<long long>(rows) * k;
  TADELL_CHECK_LE(n, kMaxBasisSystem);
  return static_cast<Eigen::Index>(n);
}
}  // namespace

OnlineBasis::OnlineBasis(int rows, int k, double lambda)
    : rows_(rows),
      k_(k),
      lambda_(lambda),
      a_(Eigen::MatrixXd::Zero(BasisSystemSize(rows, k), BasisSystemSize(rows, k))),
      b_(Eigen::VectorXd::Zero(BasisSystemSize(rows, k))) {
  TADELL_CHECK_GT(lambda, 0.0);
}

void OnlineBasis::Add(const Triple& t, double sign) {
  const int d = rows_;
  // (s s') kron W: block (i, j) is s_i s_j W.
  for (int i = 0; i < k_; ++i) {
    for (int j = 0; j < k_; ++j) {
      const double sij = t.s[i] * t.s[j];
      if (sij != 0.0) a_.block(i * d, j * d, d, d).noalias() += (sign * sij) * t.weight;
    }
  }
  // vec(W beta s') = s kron (W beta): segment i is s_i W beta.
  const Eigen::VectorXd wb = t.weight * t.beta;
  for (int i = 0; i < k_; ++i)
    if (t.s[i] != 0.0) b_.segment(i * d, d).noalias() += (sign * t.s[i]) * wb;
}

void OnlineBasis::SetContribution(int task, const Eigen::VectorXd& s, const Eigen::VectorXd& beta,
                                  const Eigen::MatrixXd& weight) {
  TADELL_CHECK_EQ(s.size(), k_);
  TADELL_CHECK_EQ(beta.size(), rows_);
  TADELL_CHECK_EQ(weight.rows(), rows_);
  TADELL_CHECK_EQ(weight.cols(), rows_);
  auto it = contributions_.find(task);
  if (it != contributions_.end()) {
    Add(it->second, -1.0);  // Eqs. 3-4: remove the revisited task's old contribution
    it->second = {s, beta, weight};
  } else {
    it = contributions_.emplace(task, Triple{s, beta, weight}).first;
  }
  Add(it->second, +1.0);
}

namespace {
Eigen::MatrixXd SolveSystem(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, int tasks, int rows,
                            int k, double lambda) {
  const double inv_t = 1.0 / std::max(tasks, 1);
  Eigen::MatrixXd m = a * inv_t;
  m.diagonal().array() += lambda;
  // Eq. 5: vec(L) = (A/T + lambda I)^-1 (b/T); the matrix is symmetric positive definite.
  const Eigen::VectorXd vec_l = m.ldlt().solve(b * inv_t);
  return Eigen::Map<const Eigen::MatrixXd>(vec_l.data(), rows, k);  // vec is column-major
}
}  // namespace

Eigen::MatrixXd OnlineBasis::Solve() const {
  return SolveSystem(a_, b_, tasks(), rows_, k_, lambda_);
}

Eigen::MatrixXd OnlineBasis::BatchSolve(const std::map<int, Triple>& triples, int rows, int k,
                                        double lambda) {
  // Sum of (s s') kron W and of vec(W beta s') computed directly with Eigen's
  // Kronecker-free formulas, independent of the incremental bookkeeping.
  const Eigen::Index n = BasisSystemSize(rows, k);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  for (const auto& [task, t] : triples) {
    const Eigen::MatrixXd ss = t.s * t.s.transpose();
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) a.block(i * rows, j * rows, rows, rows) += ss(i, j) * t.weight;
    const Eigen::MatrixXd wbs = t.weight * t.beta * t.s.transpose();  // rows x k
    b += Eigen::Map<const Eigen::VectorXd>(wbs.data(), n);
  }
  return SolveSystem(a, b, static_cast<int>(triples.size()), rows, k, lambda);
}

double MutualCoherence(const Eigen::MatrixXd& q) {
  double worst = std::numeric_limits<double>::quiet_NaN();  // no pair of columns yet
  for (Eigen::Index i = 0; i < q.cols(); ++i) {
    const double ni = q.col(i).norm();
    if (ni == 0) continue;
    for (Eigen::Index j = i + 1; j < q.cols(); ++j) {
      const double nj = q.col(j).norm();
      if (nj == 0) continue;
      const double m = std::abs(q.col(i).dot(q.col(j))) / (ni * nj);
      worst = std::isnan(worst) ? m : std::max(worst, m);
    }
  }
  return worst;
}

}  // namespace tadell
