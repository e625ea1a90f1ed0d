#include "domains/cartpole.h"

#include "core/check.h"

namespace tadell {

DomainSpec CartPole::Spec() {
  DomainSpec s;
  s.name = "cartpole";
  s.summary = "cart-pole: nonlinear rigid pole on a cart with friction, balance upright";
  s.state_names = {"x", "xdot", "th", "thdot"};
  s.action_names = {"F"};
  s.params = {{"m_c", 0.5, 1.5, "cart mass"},
              {"m_p", 0.1, 0.2, "pole mass"},
              {"l", 0.2, 0.8, "pivot to pole centre of mass"},
              {"d", 0.01, 0.09, "cart friction"}};
  const double a = std::numbers::pi / 6;
  s.start_box = {{0.0, a}, {0.0, a}, {0.0, a}, {0.0, a}};
  s.dt = kDt;
  s.failure = "|x| > 5 or |th| > pi/2";
  s.base_learner = "enac";
  return s;
}

CartPole::Params CartPole::FromVector(const std::vector<double>& v) {
  TADELL_CHECK_EQ(v.size(), 4u);
  return {v[0], v[1], v[2], v[3]};
}

Linearization CartPole::Linearize(const Params& p) {
  // docs/method.md, Eq. 15: with p = I (m_c + m_p) + m_c m_p l^2 and J = I + m_p l^2,
  //   xdd  = (J (F - d xdot) - m_p^2 g l^2 th) / p
  //   thdd = ((m_c + m_p) m_p g l th - m_p l (F - d xdot)) / p
  const double inertia = p.m_p * p.l * p.l / 3.0;
  const double J = inertia + p.m_p * p.l * p.l;
  const double den = inertia * (p.m_c + p.m_p) + p.m_c * p.m_p * p.l * p.l;
  Linearization lin;
  lin.A = Eigen::MatrixXd::Zero(4, 4);
  lin.A(0, 1) = 1.0;
  lin.A(1, 1) = -J * p.d / den;
  lin.A(1, 2) = -p.m_p * p.m_p * kGravity * p.l * p.l / den;
  lin.A(2, 3) = 1.0;
  lin.A(3, 1) = p.m_p * p.l * p.d / den;
  lin.A(3, 2) = (p.m_c + p.m_p) * p.m_p * kGravity * p.l / den;
  lin.B = Eigen::MatrixXd::Zero(4, 1);
  lin.B(1, 0) = J / den;
  lin.B(3, 0) = -p.m_p * p.l / den;
  return lin;
}

}  // namespace tadell
