// Single-task PG (docs/method.md, section 4.1): each task learns alone from theta_init;
// the lifelong stream teaches it nothing.
#pragma once

#include "learners/learner.h"

namespace tadell {

class SingleTaskPg final : public Learner {
 public:
  explicit SingleTaskPg(const LearnerContext& ctx) : theta_init_(ctx.theta_init) {}
  void Observe(const Observation&) override {}
  Eigen::VectorXd Policy(int) const override { return theta_init_; }

 private:
  Eigen::VectorXd theta_init_;
};

void RegisterSingleTaskPg(MethodRegistry& registry);

}  // namespace tadell
