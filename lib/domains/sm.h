// Spring-mass-damper (docs/method.md, section 2.3): pdot = v, vdot = (F - k p - d v) / m.
// Ranges from Table 1 of Bou Ammar et al. 2014 (PG-ELLA).
#pragma once

#include <cmath>
#include <vector>

#include "core/lanes.h"
#include "domains/domain.h"

namespace tadell {

struct SpringMassDamper {
  static constexpr int kStateDim = 2;   // (p, v)
  static constexpr int kActionDim = 1;  // F
  static constexpr double kDt = 0.05;
  static constexpr double kPositionBound = 20.0;  // failure: |p| > 20

  struct Params {
    double m;  // mass, [0.5, 5]
    double d;  // damping, [0.01, 0.2]
    double k;  // spring constant, [1, 10]
  };

  static DomainSpec Spec();
  static Params FromVector(const std::vector<double>& v);
  static Linearization Linearize(const Params& p);

  template <class S, class A>
  static S Derivative(const Params& p, const S& x, const A& u) {
    S dx;
    dx[0] = x[1];
    dx[1] = (u[0] - p.k * x[0] - p.d * x[1]) / p.m;
    return dx;
  }

  // bool for one state, a lane mask for lanes (core/lanes.h).
  template <class S>
  static auto OutOfBounds(const S& x) {
    return Abs(x[0]) > kPositionBound;
  }
};

}  // namespace tadell
