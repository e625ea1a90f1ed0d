#include "domains/bicycle.h"

#include "core/check.h"

namespace tadell {

DomainSpec Bicycle::Spec() {
  DomainSpec s;
  s.name = "bicycle";
  s.summary = "bicycle: linear roll balance at 20 m/s, handlebar torque and its rate";
  s.state_names = {"phi", "phidot"};
  s.action_names = {"T", "Tdot"};
  // Names and ranges of docs/method.md, section 2.5; lambda in degrees.
  s.params = {{"m", 10.0, 14.0, "mass"},
              {"a", 0.2, 0.6, "horizontal distance, rear contact to centre of mass"},
              {"h", 0.4, 0.8, "height of the centre of mass"},
              {"b", 1.0, 3.0, "wheel base"},
              {"c", 0.05, 0.1, "trail"},
              {"lambda", 60.0, 80.0, "head angle, degrees"}};
  s.start_box = {{0.0, 1.0}, {0.0, 1.0}};
  s.dt = kDt;
  s.failure = "|phi| > pi/2";
  s.base_learner = "enac";
  return s;
}

Bicycle::Coefficients Bicycle::CoefficientsOf(double m, double a, double h, double b, double c,
                                              double lambda_deg) {
  const double g = kGravity, v = kSpeed;
  const double lambda = lambda_deg * std::numbers::pi / 180.0;
  const double dm = m * a * h;
  const double j = m * h * h;
  // Q > 0 on the whole range (V^2 sin(60 deg) = 346 > b g cos(60 deg) <= 14.7),
  // so every coefficient is finite.
  const double q = v * v * std::sin(lambda) - b * g * std::cos(lambda);
  Coefficients k;
  k.a21 = -m * g * g * (b * h * std::cos(lambda) - a * c * std::sin(lambda)) / (j * q);
  k.a22 = -dm * v * g / (j * q);
  k.b21 = b * (v * v * h - a * c * g) / (j * a * c * q);
  k.b22 = dm * v * b / (j * a * c * m * q);
  return k;
}

Bicycle::Params Bicycle::FromVector(const std::vector<double>& v) {
  TADELL_CHECK_EQ(v.size(), 6u);
  return {v[0], v[1], v[2], v[3], v[4], v[5], CoefficientsOf(v[0], v[1], v[2], v[3], v[4], v[5])};
}

Linearization Bicycle::Linearize(const Params& p) {
  // The model is linear: A = [0 1; A21 A22], B = [0 0; B21 B22].
  Linearization lin;
  lin.A.resize(2, 2);
  lin.A << 0.0, 1.0, p.k.a21, p.k.a22;
  lin.B.resize(2, 2);
  lin.B << 0.0, 0.0, p.k.b21, p.k.b22;
  return lin;
}

}  // namespace tadell
