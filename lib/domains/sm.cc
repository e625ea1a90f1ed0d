#include "domains/sm.h"

#include "core/check.h"

namespace tadell {

DomainSpec SpringMassDamper::Spec() {
  DomainSpec s;
  s.name = "sm";
  s.summary = "spring-mass-damper: pdot = v, vdot = (F - k p - d v) / m";
  s.state_names = {"p", "v"};
  s.action_names = {"F"};
  s.params = {
      {"m", 0.5, 5.0, "mass"}, {"d", 0.01, 0.2, "damping"}, {"k", 1.0, 10.0, "spring constant"}};
  s.start_box = {{0.0, 2.0}, {0.0, 2.0}};
  s.dt = kDt;
  s.failure = "|p| > 20";
  s.base_learner = "enac";
  return s;
}

SpringMassDamper::Params SpringMassDamper::FromVector(const std::vector<double>& v) {
  TADELL_CHECK_EQ(v.size(), 3u);
  return {v[0], v[1], v[2]};
}

Linearization SpringMassDamper::Linearize(const Params& p) {
  // The system is linear: A = [0 1; -k/m -d/m], B = [0; 1/m].
  Linearization lin;
  lin.A.resize(2, 2);
  lin.A << 0.0, 1.0, -p.k / p.m, -p.d / p.m;
  lin.B.resize(2, 1);
  lin.B << 0.0, 1.0 / p.m;
  return lin;
}

}  // namespace tadell
