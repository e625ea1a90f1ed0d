#include "sparse/lasso.h"

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "core/check.h"

namespace tadell {

namespace {
double SoftThreshold(double z, double t) {
  if (z > t) return z - t;
  if (z < -t) return z + t;
  return 0.0;
}
}  // namespace

namespace {

// Coordinate-descent sweeps from r->s until the tolerance or `sweeps` run out.
// Returns true when converged.
bool Sweeps(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c, double mu, double tolerance,
            int sweeps, LassoResult* r) {
  const Eigen::Index k = c.size();
  // g = G s, kept up to date so each coordinate update costs O(k).
  Eigen::VectorXd g = gram * r->s;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    ++r->iterations;
    double max_change = 0.0;
    for (Eigen::Index i = 0; i < k; ++i) {
      const double gii = gram(i, i);
      const double old = r->s[i];
      double updated = 0.0;
      if (gii > 0) {
        // Minimise gii s_i^2 - 2 s_i (c_i - sum_{j!=i} G_ij s_j) + mu |s_i|.
        const double z = c[i] - (g[i] - gii * old);
        updated = SoftThreshold(z, 0.5 * mu) / gii;
      }
      const double delta = updated - old;
      if (delta != 0.0) {
        g.noalias() += delta * gram.col(i);
        r->s[i] = updated;
        max_change = std::max(max_change, std::abs(delta) * std::sqrt(std::max(gii, 0.0)));
      }
    }
    const double scale = 1.0 + std::sqrt(std::max(0.0, r->s.dot(g)));
    if (max_change <= tolerance * scale) return true;
  }
  return false;
}

// The exact solution on the support of s, when coordinate descent is slow
// (a singular or ill-conditioned Gram matrix, as when k exceeds the rank of
// K'AK). On the support S with signs z the optimality conditions are linear,
// G_SS s_S = c_S - (mu/2) z. While G_SS is singular, s moves along a null
// vector n of G_SS, which leaves s'Gs - 2 s'c unchanged (c lies in the range
// of G = K'AK), in the direction that does not increase ||s||_1, until a
// coordinate reaches zero; then the linear system is solved. The caller
// keeps the result only if it satisfies the optimality conditions.
Eigen::VectorXd ActiveSetPolish(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c, double mu,
                                Eigen::VectorXd s) {
  for (Eigen::Index round = 0; round <= s.size(); ++round) {
    std::vector<Eigen::Index> support;
    for (Eigen::Index i = 0; i < s.size(); ++i)
      if (s[i] != 0.0) support.push_back(i);
    const auto n = static_cast<Eigen::Index>(support.size());
    if (n == 0) return s;
    Eigen::MatrixXd gss(n, n);
    Eigen::VectorXd rhs(n), z(n), ss(n);
    for (Eigen::Index a = 0; a < n; ++a) {
      z[a] = s[support[a]] > 0 ? 1.0 : -1.0;
      ss[a] = s[support[a]];
      rhs[a] = c[support[a]] - 0.5 * mu * z[a];
      for (Eigen::Index b = 0; b < n; ++b) gss(a, b) = gram(support[a], support[b]);
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gss);
    const double top = std::max(eig.eigenvalues().maxCoeff(), 1e-300);
    if (eig.eigenvalues()[0] > 1e-10 * top) {
      const Eigen::VectorXd solved = gss.ldlt().solve(rhs);
      for (Eigen::Index a = 0; a < n; ++a) {
        if (solved[a] * z[a] <= 0) return s;  // the signs changed: not this support
        s[support[a]] = solved[a];
      }
      return s;
    }
    Eigen::VectorXd dir = eig.eigenvectors().col(0);
    if (z.dot(dir) > 0) dir = -dir;  // d/dt ||s + t dir||_1 = z'dir <= 0
    double step = std::numeric_limits<double>::infinity();
    Eigen::Index hit = -1;
    for (Eigen::Index a = 0; a < n; ++a) {
      if (dir[a] * ss[a] < 0 && -ss[a] / dir[a] < step) {
        step = -ss[a] / dir[a];
        hit = a;
      }
    }
    if (hit < 0) return s;
    for (Eigen::Index a = 0; a < n; ++a) s[support[a]] = ss[a] + step * dir[a];
    s[support[hit]] = 0.0;
  }
  return s;
}

}  // namespace

LassoResult SolveLassoGram(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c, double mu,
                           const LassoOptions& options, const Eigen::VectorXd* warm) {
  const Eigen::Index k = c.size();
  TADELL_CHECK_EQ(gram.rows(), k);
  TADELL_CHECK_EQ(gram.cols(), k);
  TADELL_CHECK_GE(mu, 0.0);
  LassoResult r;
  r.s = warm ? *warm : Eigen::VectorXd::Zero(k);
  TADELL_CHECK_EQ(r.s.size(), k);
  // Every block of sweeps that does not converge is followed by an attempt
  // at the exact active-set solution, accepted when it meets the optimality
  // conditions to the tolerance.
  constexpr int kBlock = 200;
  const double kkt_tolerance = 1e-9 * (1.0 + mu + 2.0 * c.cwiseAbs().maxCoeff());
  while (r.iterations < options.max_iterations) {
    const int sweeps = std::min(kBlock, options.max_iterations - r.iterations);
    if (Sweeps(gram, c, mu, options.tolerance, sweeps, &r)) {
      r.converged = true;
      break;
    }
    const Eigen::VectorXd polished = ActiveSetPolish(gram, c, mu, r.s);
    if (LassoKktViolation(gram, c, mu, polished) <= kkt_tolerance) {
      r.s = polished;
      r.converged = true;
      r.polished = true;
      break;
    }
    if (LassoObjective(gram, c, mu, polished) < LassoObjective(gram, c, mu, r.s)) r.s = polished;
  }
  return r;
}

double LassoObjective(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c, double mu,
                      const Eigen::VectorXd& s) {
  return s.dot(gram * s) - 2.0 * s.dot(c) + mu * s.lpNorm<1>();
}

double LassoKktViolation(const Eigen::MatrixXd& gram, const Eigen::VectorXd& c, double mu,
                         const Eigen::VectorXd& s) {
  const Eigen::VectorXd grad = 2.0 * (gram * s - c);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double v = s[i] != 0.0 ? std::abs(grad[i] + mu * (s[i] > 0 ? 1.0 : -1.0))
                                 : std::max(0.0, std::abs(grad[i]) - mu);
    worst = std::max(worst, v);
  }
  return worst;
}

}  // namespace tadell
