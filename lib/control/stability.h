// Stability of a linear policy on a task (docs/method.md, section 4.8): the spectral radius of
// the closed loop of the task's linearisation at its equilibrium, sampled
// with the domain's dt.
//
// The equilibrium is the origin (x = 0, u = 0: sm at rest, the pole upright,
// the bicycle level, the quadrotor hovering), where the reward -||x|| is
// largest and Domain::Linearize is taken. The policy a = Theta x (docs/method.md, section 1,
// theta action-major) closes the loop x_{h+1} = (Ad + Bd Theta) x_h; it is
// asymptotically stable iff every eigenvalue lies inside the unit circle.
//
// Which discretisation. The simulator integrates the continuous dynamics
// with RK4, the action held over the step (domain.h): an approximation of the
// zero-order-hold sampled system, not an Euler step. Linearised at the
// origin, one RK4 step is exactly the degree-4 Taylor polynomial of the ZOH
// exponential (Rk4Linearization), so the two differ by O(||M||^5 / 5!),
// M = [[A, B], [0, 0]] dt: relative to the entries, up to 1.1e-4 on the
// stiffest cart-pole (l = 0.2), 1.3e-6 on sm, 2e-11 on the bicycle and 0 on
// the quadrotor, whose M is nilpotent (tests/control/stability_test.cc). The
// spectral radii differ by as little. The diagnostic uses ZOH,
// as the LQR reference's design does (lqr.h), so an LQR
// policy's radius here is the one SolveDare guarantees below 1.
#pragma once

#include <Eigen/Core>

#include "control/lqr.h"
#include "domains/domain.h"

namespace tadell {

// A policy counts as unstable when its spectral radius is at least this
// (radius exactly 1 is marginal, e.g. the quadrotor's undamped double
// integrators at theta = 0, and counts as unstable: not asymptotically stable).
inline constexpr double kUnstableSpectralRadius = 1.0;

// ZeroOrderHold of Domain::Linearize(task) over the domain's dt.
DiscreteSystem SampledLinearization(const Domain& domain, const Task& task);

// The Jacobian at the origin of one simulator step (Domain::Step, RK4 with
// u held): with M = [[A, B], [0, 0]] dt of Domain::Linearize(task),
// [[Ad, Bd], [0, I]] = I + M + M^2/2 + M^3/6 + M^4/24 (at an equilibrium
// every RK4 stage is evaluated at the origin, so the stages' Jacobians are
// those of the linearisation). For the linear sm and bicycle it is the step
// itself, everywhere.
DiscreteSystem Rk4Linearization(const Domain& domain, const Task& task);

// Theta (da x ds) of theta in the action-major layout of docs/method.md, section 1:
// Theta(j, i) = theta[j * ds + i] (as DomainImpl::ToGain and LqrPolicy).
Eigen::MatrixXd PolicyGain(const Eigen::VectorXd& theta, int state_dim, int action_dim);

// Ad + Bd Theta.
Eigen::MatrixXd ClosedLoop(const DiscreteSystem& system, const Eigen::VectorXd& theta);

// max |eig(Ad + Bd Theta)|. The eigenvalues are those of the matrix divided
// by a power of two near its largest entry (an exact scaling, undone after),
// so huge gains do not overflow inside the eigensolver. NaN if the matrix is
// not finite.
double ClosedLoopSpectralRadius(const DiscreteSystem& system, const Eigen::VectorXd& theta);

}  // namespace tadell
