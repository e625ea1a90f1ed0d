// Cart-pole (docs/method.md, section 2.4): a rigid pole of mass m_p whose centre of mass is
// at distance l from the pivot (moment of inertia about its centre
// I = m_p l^2 / 3), viscous friction d on the cart, th = 0 upright and
// positive toward +x:
//
//   (m_c + m_p) xdd + m_p l cos(th) thdd = F - d xdot + m_p l thdot^2 sin(th)
//   m_p l cos(th) xdd + (I + m_p l^2) thdd = m_p g l sin(th)
//
// solved as a 2x2 linear system at every RK4 stage.
#pragma once

#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

#include "core/lanes.h"
#include "core/vmath.h"
#include "domains/domain.h"

namespace tadell {

struct CartPole {
  static constexpr int kStateDim = 4;   // (x, xdot, th, thdot)
  static constexpr int kActionDim = 1;  // F
  static constexpr double kDt = 0.05;
  static constexpr double kGravity = 9.81;
  static constexpr double kCartBound = 5.0;                    // |x| > 5 fails
  static constexpr double kAngleBound = std::numbers::pi / 2;  // |th| > pi/2 fails

  struct Params {
    double m_c;  // cart mass, [0.5, 1.5]
    double m_p;  // pole mass, [0.1, 0.2]
    double l;    // pivot to pole centre of mass, [0.2, 0.8]
    double d;    // cart friction, [0.01, 0.09]
  };

  static DomainSpec Spec();
  static Params FromVector(const std::vector<double>& v);
  static Linearization Linearize(const Params& p);

  template <class S, class A>
  static S Derivative(const Params& p, const S& x, const A& u) {
    using T = std::decay_t<decltype(x[0])>;  // double, or lanes (core/lanes.h)
    const T xdot = x[1], th = x[2], thdot = x[3];
    T s, c;
    SinCos(th, s, c);  // core/vmath.h: the same bits for one state and for lanes
    const double inertia = p.m_p * p.l * p.l / 3.0;  // I about the centre
    const double m11 = p.m_c + p.m_p;
    const T m12 = p.m_p * p.l * c;
    const double m22 = inertia + p.m_p * p.l * p.l;
    const T rhs1 = u[0] - p.d * xdot + p.m_p * p.l * thdot * thdot * s;
    const T rhs2 = p.m_p * kGravity * p.l * s;
    const T det = m11 * m22 - m12 * m12;  // > 0: m22 > m_p l^2 >= m12^2 / m11
    S dx;
    dx[0] = xdot;
    dx[1] = (m22 * rhs1 - m12 * rhs2) / det;
    dx[2] = thdot;
    dx[3] = (m11 * rhs2 - m12 * rhs1) / det;
    return dx;
  }

  template <class S>
  static auto OutOfBounds(const S& x) {
    return Or(Abs(x[0]) > kCartBound, Abs(x[2]) > kAngleBound);
  }
};

}  // namespace tadell
