#include "control/stability.h"

#include <cmath>
#include <limits>

#include "core/check.h"

namespace tadell {

DiscreteSystem SampledLinearization(const Domain& domain, const Task& task) {
  const Linearization lin = domain.Linearize(task);
  return ZeroOrderHold(lin.A, lin.B, domain.spec().dt);
}

DiscreteSystem Rk4Linearization(const Domain& domain, const Task& task) {
  const Linearization lin = domain.Linearize(task);
  const Eigen::Index ds = lin.A.rows(), da = lin.B.cols();
  const double dt = domain.spec().dt;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(ds + da, ds + da);
  m.topLeftCorner(ds, ds) = lin.A * dt;
  m.topRightCorner(ds, da) = lin.B * dt;
  // sum_{p=0}^{4} M^p / p!, each term the previous one times M / p.
  Eigen::MatrixXd taylor = Eigen::MatrixXd::Identity(ds + da, ds + da);
  Eigen::MatrixXd term = taylor;
  for (int p = 1; p <= 4; ++p) {
    term = (term * m / p).eval();
    taylor += term;
  }
  DiscreteSystem sys;
  sys.A = taylor.topLeftCorner(ds, ds);
  sys.B = taylor.topRightCorner(ds, da);
  return sys;
}

Eigen::MatrixXd PolicyGain(const Eigen::VectorXd& theta, int state_dim, int action_dim) {
  TADELL_CHECK_EQ(theta.size(), static_cast<Eigen::Index>(state_dim) * action_dim);
  Eigen::MatrixXd gain(action_dim, state_dim);
  for (int j = 0; j < action_dim; ++j)
    for (int i = 0; i < state_dim; ++i) gain(j, i) = theta[j * state_dim + i];
  return gain;
}

Eigen::MatrixXd ClosedLoop(const DiscreteSystem& system, const Eigen::VectorXd& theta) {
  const Eigen::Index ds = system.A.rows(), da = system.B.cols();
  TADELL_CHECK_EQ(system.A.cols(), ds);
  TADELL_CHECK_EQ(system.B.rows(), ds);
  return system.A + system.B * PolicyGain(theta, static_cast<int>(ds), static_cast<int>(da));
}

double ClosedLoopSpectralRadius(const DiscreteSystem& system, const Eigen::VectorXd& theta) {
  const Eigen::MatrixXd m = ClosedLoop(system, theta);
  if (!m.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  const double largest = m.size() ? m.cwiseAbs().maxCoeff() : 0.0;
  if (largest == 0) return 0.0;
  // largest = f 2^e with f in [0.5, 1): dividing by 2^e is exact.
  int exponent = 0;
  std::frexp(largest, &exponent);
  const Eigen::MatrixXd scaled =
      m.unaryExpr([exponent](double v) { return std::ldexp(v, -exponent); });
  return std::ldexp(SpectralRadius(scaled), exponent);
}

}  // namespace tadell
