#include "control/lqr.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

#include "core/check.h"

namespace tadell {
namespace {

double MaxAbs(const Eigen::MatrixXd& m) { return m.size() ? m.cwiseAbs().maxCoeff() : 0.0; }

Eigen::MatrixXd Symmetrized(const Eigen::MatrixXd& m) { return 0.5 * (m + m.transpose()); }

bool IsSymmetric(const Eigen::MatrixXd& m) {
  return MaxAbs(m - m.transpose()) <= 1e-12 * std::max(1.0, MaxAbs(m));
}

}  // namespace

DiscreteSystem ZeroOrderHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) {
  const Eigen::Index ds = A.rows(), da = B.cols();
  TADELL_CHECK_EQ(A.cols(), ds);
  TADELL_CHECK_EQ(B.rows(), ds);
  TADELL_CHECK_MSG(dt > 0 && std::isfinite(dt), "dt = " << dt);
  // exp([[A, B], [0, 0]] dt) = [[e^{A dt}, int_0^dt e^{As} ds B], [0, I]]: the
  // block ODE d/dt [x; u] = [[A, B], [0, 0]] [x; u] holds u constant.
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(ds + da, ds + da);
  m.topLeftCorner(ds, ds) = A * dt;
  m.topRightCorner(ds, da) = B * dt;
  const Eigen::MatrixXd e = m.exp();
  DiscreteSystem sys;
  sys.A = e.topLeftCorner(ds, ds);
  sys.B = e.topRightCorner(ds, da);
  return sys;
}

bool DareOptions::IsValid(std::string* error) const {
  std::ostringstream os;
  if (!(tolerance > 0)) os << "tolerance must be > 0 (got " << tolerance << "); ";
  if (max_iterations < 1) os << "max_iterations must be >= 1 (got " << max_iterations << "); ";
  if (!(residual_tolerance > 0))
    os << "residual_tolerance must be > 0 (got " << residual_tolerance << "); ";
  if (error) *error = os.str();
  return os.str().empty();
}

Eigen::MatrixXd DareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& P) {
  const Eigen::MatrixXd pa = P * A, pb = P * B;
  const Eigen::MatrixXd s = R + B.transpose() * pb;
  const Eigen::MatrixXd bpa = B.transpose() * pa;
  return A.transpose() * pa - bpa.transpose() * s.ldlt().solve(bpa) + Q - P;
}

double SpectralRadius(const Eigen::MatrixXd& M) {
  TADELL_CHECK_EQ(M.rows(), M.cols());
  if (M.size() == 0) return 0.0;
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, /*computeEigenvectors=*/false)
      .eigenvalues()
      .cwiseAbs()
      .maxCoeff();
}

DareSolution SolveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const DareOptions& options) {
  std::string why;
  TADELL_CHECK_MSG(options.IsValid(&why), why);
  const Eigen::Index ds = A.rows(), da = B.cols();
  TADELL_CHECK_EQ(A.cols(), ds);
  TADELL_CHECK_EQ(B.rows(), ds);
  TADELL_CHECK_EQ(Q.rows(), ds);
  TADELL_CHECK_EQ(Q.cols(), ds);
  TADELL_CHECK_EQ(R.rows(), da);
  TADELL_CHECK_EQ(R.cols(), da);
  TADELL_CHECK_MSG(A.allFinite() && B.allFinite() && Q.allFinite() && R.allFinite(),
                   "SolveDare: non-finite input");
  TADELL_CHECK_MSG(IsSymmetric(Q), "SolveDare: Q is not symmetric");
  TADELL_CHECK_MSG(IsSymmetric(R), "SolveDare: R is not symmetric");
  const Eigen::LLT<Eigen::MatrixXd> r_llt(Symmetrized(R));
  TADELL_CHECK_MSG(r_llt.info() == Eigen::Success, "SolveDare: R is not positive definite");

  // SDA (header): (A_k, G_k, H_k) from (A, B R^{-1} B', Q).
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(ds, ds);
  Eigen::MatrixXd a = A;
  Eigen::MatrixXd g = Symmetrized(B * r_llt.solve(B.transpose()));
  Eigen::MatrixXd h = Symmetrized(Q);
  int it = 0;
  bool converged = false;
  while (it < options.max_iterations) {
    ++it;
    // I + G H is invertible for G, H >= 0 (the eigenvalues of GH are >= 0).
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(I + g * h);
    const Eigen::MatrixXd w_a = w.solve(a);  // (I + G H)^{-1} A_k
    const Eigen::MatrixXd w_g = w.solve(g);  // (I + G H)^{-1} G_k
    Eigen::MatrixXd h_next = Symmetrized(h + a.transpose() * h * w_a);
    g = Symmetrized(g + a * w_g * a.transpose());
    a = (a * w_a).eval();
    TADELL_CHECK_MSG(h_next.allFinite() && g.allFinite() && a.allFinite(),
                     "SolveDare: the doubling diverged after "
                         << it << " steps; is (A, B) stabilisable and (A, Q) detectable?");
    const double change = MaxAbs(h_next - h);
    h = std::move(h_next);
    if (change <= options.tolerance * std::max(1.0, MaxAbs(h))) {
      converged = true;
      break;
    }
  }
  TADELL_CHECK_MSG(converged, "SolveDare: no convergence in "
                                  << options.max_iterations
                                  << " doubling steps (Riccati horizon 2^steps); is (A, B) "
                                     "stabilisable and (A, Q) detectable?");

  DareSolution sol;
  sol.P = h;
  sol.iterations = it;
  const Eigen::MatrixXd s = R + B.transpose() * sol.P * B;
  sol.K = s.ldlt().solve(B.transpose() * sol.P * A);
  sol.residual = MaxAbs(DareResidual(A, B, Q, R, sol.P));
  const double scale = std::max(1.0, MaxAbs(sol.P));
  TADELL_CHECK_MSG(sol.residual <= options.residual_tolerance * scale,
                   "SolveDare: residual " << sol.residual << " above " << options.residual_tolerance
                                          << " * " << scale);
  const double rho = SpectralRadius(A - B * sol.K);
  TADELL_CHECK_MSG(rho < 1.0, "SolveDare: closed loop A - BK not stable (spectral radius "
                                  << rho << "); is (A, B) stabilisable?");
  return sol;
}

LqrProblem MakeLqrProblem(const Domain& domain, const Task& task, double action_cost) {
  TADELL_CHECK_MSG(action_cost >= 0 && std::isfinite(action_cost),
                   "LQR action_cost must be finite and >= 0, got " << action_cost);
  const DomainSpec& spec = domain.spec();
  const Linearization lin = domain.Linearize(task);
  LqrProblem p;
  p.system = ZeroOrderHold(lin.A, lin.B, spec.dt);
  p.Q = Eigen::MatrixXd::Identity(spec.state_dim(), spec.state_dim());
  // c_u = 0 would make R singular: use the tiny regulariser (header).
  p.R = std::max(action_cost, kLqrMinActionCost) *
        Eigen::MatrixXd::Identity(spec.action_dim(), spec.action_dim());
  return p;
}

Eigen::VectorXd LqrPolicy(const Domain& domain, const Task& task, double action_cost) {
  const LqrProblem p = MakeLqrProblem(domain, task, action_cost);
  const DareSolution sol = SolveDare(p.system.A, p.system.B, p.Q, p.R);
  const int ds = domain.spec().state_dim(), da = domain.spec().action_dim();
  // The layout of docs/method.md, section 1 (action-major, as DomainImpl::ToGain):
  // theta[j*ds + i] = Theta(j, i), Theta = -K.
  Eigen::VectorXd theta(ds * da);
  for (int j = 0; j < da; ++j)
    for (int i = 0; i < ds; ++i) theta[j * ds + i] = -sol.K(j, i);
  return theta;
}

}  // namespace tadell
