// Bicycle (docs/method.md, section 2.5): the linear roll-balance model used by the PG-ELLA
// authors, at forward speed V = 20 m/s, g = 9.81, with Dm = m a h, J = m h^2
// and Q = V^2 sin(lambda) - b g cos(lambda):
//
//   phidd = A21 phi + A22 phidot + B21 T + B22 Tdot
//   A21 = -m g^2 (b h cos(lambda) - a c sin(lambda)) / (J Q)
//   A22 = -Dm V g / (J Q)
//   B21 = b (V^2 h - a c g) / (J a c Q)
//   B22 = Dm V b / (J a c m Q)
//
// The action (T, Tdot) is the handlebar torque and its derivative, both
// chosen by the policy (as in the paper), so Tdot is an independent input, not
// the time derivative of T. The head angle lambda is a task parameter in
// degrees (docs/method.md, section 2.5, and the configs) and converted to radians here.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "core/lanes.h"
#include "domains/domain.h"

namespace tadell {

struct Bicycle {
  static constexpr int kStateDim = 2;   // (phi, phidot)
  static constexpr int kActionDim = 2;  // (T, Tdot)
  static constexpr double kDt = 0.01;
  static constexpr double kSpeed = 20.0;  // V, m/s
  static constexpr double kGravity = 9.81;
  static constexpr double kRollBound = std::numbers::pi / 2;  // |phi| > pi/2 fails

  // The four coefficients of phidd; the model is linear, so they are all the
  // dynamics need and are computed once per task (FromVector), not per step.
  struct Coefficients {
    double a21, a22, b21, b22;
  };

  struct Params {
    double m;           // mass, [10, 14]
    double a;           // [0.2, 0.6]
    double h;           // height of the centre of mass, [0.4, 0.8]
    double b;           // wheel base, [1, 3]
    double c;           // trail, [0.05, 0.1]
    double lambda_deg;  // head angle in degrees, [60, 80]
    Coefficients k;     // derived from the above by Coefficients()
  };

  static DomainSpec Spec();
  static Params FromVector(const std::vector<double>& v);
  static Linearization Linearize(const Params& p);
  // The formulas of docs/method.md, Eq. 16, lambda converted from degrees to radians.
  static Coefficients CoefficientsOf(double m, double a, double h, double b, double c,
                                     double lambda_deg);

  template <class S, class A>
  static S Derivative(const Params& p, const S& x, const A& u) {
    S dx;
    dx[0] = x[1];
    dx[1] = p.k.a21 * x[0] + p.k.a22 * x[1] + p.k.b21 * u[0] + p.k.b22 * u[1];
    return dx;
  }

  template <class S>
  static auto OutOfBounds(const S& x) {
    return Abs(x[0]) > kRollBound;
  }
};

}  // namespace tadell
