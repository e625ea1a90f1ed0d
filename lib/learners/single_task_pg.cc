#include "learners/single_task_pg.h"

#include "learners/method_options.h"

namespace tadell {

void RegisterSingleTaskPg(MethodRegistry& registry) {
  MethodInfo info;
  info.make = [](const LearnerContext& c, const MethodOptions&) -> std::unique_ptr<Learner> {
    return std::make_unique<SingleTaskPg>(c);
  };
  info.theta_init_baseline = true;
  registry.Add("pg", "single-task policy gradient from theta_init (no transfer)", info);
}

}  // namespace tadell
