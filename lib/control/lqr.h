// The model-based LQR reference controller (docs/method.md, section 4.7): for a task, the
// discrete-time LQR of its linearisation at the origin, zero-order-hold
// discretised with the domain's dt, with state cost Q = I and action cost
// R = c_u I, expressed as a policy theta that the domain's linear Gaussian
// policy a = Theta x (+ noise) runs unchanged.
//
// It is a reference, not a bound: the domains are integrated with RK4 (not
// the exact ZOH map), cart-pole and quadrotor are nonlinear, and the reward is
// a norm, not the quadratic cost the LQR minimises.
#pragma once

#include <string>

#include <Eigen/Core>

#include "domains/domain.h"

namespace tadell {

// x_{h+1} = A x_h + B a_h.
struct DiscreteSystem {
  Eigen::MatrixXd A;  // ds x ds
  Eigen::MatrixXd B;  // ds x da
};

// Zero-order-hold discretisation of xdot = A x + B u over dt (u held over the
// step): exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]], so Ad = e^{A dt} and
// Bd = int_0^dt e^{A s} ds B. The exponential is Eigen's scaling-and-squaring
// Pade (unsupported/Eigen/MatrixFunctions, MPL2).
DiscreteSystem ZeroOrderHold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

struct DareOptions {
  // Stop the doubling when max|P_{k+1} - P_k| <= tolerance * max(1, max|P_{k+1}|).
  double tolerance = 1e-14;
  // Doubling steps; step k covers a Riccati horizon of 2^k, so 64 is far
  // beyond any problem that converges at all.
  int max_iterations = 64;
  // The returned P must satisfy the DARE to residual <= this * max(1, max|P|),
  // else SolveDare throws (a last guard against a numerically failed solve).
  double residual_tolerance = 1e-9;

  bool IsValid(std::string* error) const;
};

struct DareSolution {
  Eigen::MatrixXd P;    // ds x ds, the stabilising solution (symmetric)
  Eigen::MatrixXd K;    // da x ds, K = (R + B'PB)^{-1} B'PA; the control is a = -K x
  int iterations = 0;   // doubling steps taken
  double residual = 0;  // max-abs of A'PA - A'PB (R+B'PB)^{-1} B'PA + Q - P
};

// The discrete algebraic Riccati equation
//   P = A'PA - A'PB (R + B'PB)^{-1} B'PA + Q
// for symmetric Q >= 0 and symmetric R > 0, by the structured doubling
// algorithm (SDA; Chu, Fan & Lin 2005): with G = B R^{-1} B' the equation is
// P = A'P (I + G P)^{-1} A + Q, and
//   A_{k+1} = A_k (I + G_k H_k)^{-1} A_k
//   G_{k+1} = G_k + A_k (I + G_k H_k)^{-1} G_k A_k'
//   H_{k+1} = H_k + A_k' H_k (I + G_k H_k)^{-1} A_k,
// from (A, G, Q), gives H_k = the Riccati value iteration from P = Q after
// 2^k steps, so it converges quadratically to the stabilising P when (A, B)
// is stabilisable and (A, Q) detectable. Throws CheckError with a message
// when it does not converge (e.g. an unstabilisable pair), when the result
// is not finite, when the residual is too large or when the closed loop
// A - BK is not stable.
DareSolution SolveDare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const DareOptions& options = DareOptions());

// The residual A'PA - A'PB (R + B'PB)^{-1} B'PA + Q - P (a matrix).
Eigen::MatrixXd DareResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                             const Eigen::MatrixXd& P);

// The spectral radius max |eig(M)| of a square matrix.
double SpectralRadius(const Eigen::MatrixXd& M);

// With action_cost = 0 the LQR has no action cost and R = 0 makes the
// equations singular (G = B R^{-1} B'); this regulariser is used instead.
inline constexpr double kLqrMinActionCost = 1e-6;

// The system and cost of the LQR reference of a task (docs/method.md, section 4.7).
struct LqrProblem {
  DiscreteSystem system;  // ZOH of Domain::Linearize over the domain's dt
  Eigen::MatrixXd Q;      // I (ds x ds)
  Eigen::MatrixXd R;      // max(action_cost, kLqrMinActionCost) I (da x da)
};
LqrProblem MakeLqrProblem(const Domain& domain, const Task& task, double action_cost);

// The LQR policy of a task (docs/method.md, section 4.7) in the layout of Domain::Rollouts
// (docs/method.md, section 1, action-major): theta[j*ds + i] = Theta(j, i) with Theta = -K, so
// that the domain's policy a = Theta x is the LQR controller a = -K x.
// action_cost is c_u of the reward (RewardOptions::action_cost); it must be
// >= 0, and 0 is replaced by kLqrMinActionCost.
Eigen::VectorXd LqrPolicy(const Domain& domain, const Task& task, double action_cost);

}  // namespace tadell
