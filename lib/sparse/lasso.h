// Sparse coding (docs/method.md, section 4.2; Eqs. 2 and 10, Alg. 1 line 11):
//
//   s = argmin_s ||beta - K s||_A^2 + mu ||s||_1
//     = argmin_s s' G s - 2 s' c + mu ||s||_1,   G = K'AK, c = K'A beta
//
// (no 1/2, no 1/n), by cyclic coordinate descent on the Gram matrix G. When
// the sweeps are slow (a singular Gram matrix, k above the rank of K'AK),
// every 200 sweeps an exact active-set step is tried and kept only if it
// meets the optimality conditions (lasso.cc).
// Other libraries scale mu differently: SPAMS' lasso minimises
// 0.5 ||x - D a||^2 + lambda1 ||a||_1, so lambda1 = mu / 2 (with A = I);
// scikit-learn's Lasso minimises (1/(2n)) ||y - X w||^2 + alpha ||w||_1, so
// alpha = mu / (2 n) for n rows (docs/lasso.md).
#pragma once

#include <Eigen/Core>

namespace tadell {

struct LassoOptions {
  double tolerance = 1e-12;     // stop when max |change of s_i| * sqrt(G_ii) <= tol * (1 + ||s||_G)
  int max_iterations = 100000;  // full sweeps over the coordinates (each costs O(k^2))

  template <class V>
  void Visit(V& v);
};

struct LassoResult {
  Eigen::VectorXd s;
  int iterations = 0;  // coordinate-descent sweeps done
  bool converged = false;
  bool polished = false;  // finished by the exact active-set step
};

// Solves min s'Gs - 2 s'c + mu ||s||_1 for symmetric positive semi-definite G.
// A coordinate with G_ii = 0 stays at 0. `warm` (optional) is the start.
LassoResult SolveLassoGram(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c, double mu,
                           const LassoOptions& options, const Eigen::VectorXd* warm = nullptr);

// The objective s'Gs - 2 s'c + mu ||s||_1 (up to the constant beta'A beta).
double LassoObjective(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c, double mu,
                      const Eigen::VectorXd& s);

// The largest violation of the optimality (KKT) conditions at s:
// 2 (Gs - c)_i + mu sign(s_i) = 0 where s_i != 0, |2 (Gs - c)_i| <= mu where s_i = 0.
double LassoKktViolation(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c, double mu,
                         const Eigen::VectorXd& s);

}  // namespace tadell

#include "config/schema.h"

template <class V>
void tadell::LassoOptions::Visit(V& v) {
  v("tolerance", tolerance, "coordinate-descent tolerance (relative)", config::Positive());
  v("max_iterations", max_iterations, "coordinate-descent sweeps at most", config::AtLeast(1));
}
