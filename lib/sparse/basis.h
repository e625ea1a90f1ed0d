// The online basis update of PG-ELLA (Bou Ammar et al. 2014, Eqs. 3-5), used
// for L and, in TaDeLL, for D (Alg. 1):
//
//   A <- A + (s s') kron Gamma            (kd x kd, starts at 0)
//   b <- b + vec(Gamma beta s')           (kd, starts at 0)
//   vec(L) = (A / T + lambda I)^(-1) (b / T)      (T = distinct tasks seen)
//
// A revisited task's previous contribution is removed first, so A and b
// always hold each task's latest (s, beta, Gamma) once. This is the minimiser
// of (1/T) sum_t ||beta_t - L s_t||_{Gamma_t}^2 + lambda ||L||_F^2 for the
// codes held fixed; each update costs O(k^2 d^3), independent of T.
#pragma once

#include <map>

#include <Eigen/Core>

namespace tadell {

class OnlineBasis {
 public:
  OnlineBasis(int rows, int k, double lambda);

  // Replaces task `task`'s contribution by (s, beta, weight).
  void SetContribution(int task, const Eigen::VectorXd& s, const Eigen::VectorXd& beta,
                       const Eigen::MatrixXd& weight);
  // The basis (rows x k) minimising the objective above.
  Eigen::MatrixXd Solve() const;

  int tasks() const { return static_cast<int>(contributions_.size()); }
  int rows() const { return rows_; }
  int k() const { return k_; }

  // The batch closed form from explicit (s, beta, weight) triples, for tests
  // and independent re-computation.
  struct Triple {
    Eigen::VectorXd s, beta;
    Eigen::MatrixXd weight;
  };
  static Eigen::MatrixXd BatchSolve(const std::map<int, Triple>& triples, int rows, int k,
                                    double lambda);

 private:
  void Add(const Triple& t, double sign);

  int rows_, k_;
  double lambda_;
  Eigen::MatrixXd a_;  // sum of (s s') kron weight
  Eigen::VectorXd b_;  // sum of vec(weight beta s')
  std::map<int, Triple> contributions_;
};

// Mutual coherence M(Q) = max_{i != j} |q_i' q_j| / (||q_i|| ||q_j||) of the
// columns of Q; NaN (null in JSON) for fewer than two non-zero columns.
double MutualCoherence(const Eigen::MatrixXd& q);

}  // namespace tadell
