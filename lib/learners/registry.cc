// The method registry: one line per method.
#include "learners/learner.h"
#include "learners/single_task_pg.h"

namespace tadell {

const MethodRegistry& Methods() {
  static const MethodRegistry registry = [] {
    MethodRegistry r("method");
    r.Add("pg", "single-task policy gradient from theta_init (no transfer)",
          {[](const LearnerContext& c) { return std::make_unique<SingleTaskPg>(c); }});
    return r;
  }();
  return registry;
}

}  // namespace tadell
