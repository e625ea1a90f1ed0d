#include "experiment/zero_shot.h"

#include "core/finite.h"
#include "core/parallel.h"
#include "experiment/trial.h"

namespace tadell {

void RegisterZeroShot(ExperimentRegistry& registry) {
  ExperimentInfo e;
  e.step = 5;
  e.stage = "zero-shot";
  e.files = {ZeroShotRow::kFile};
  e.run = [](TrialContext& ctx, Tables& out) {
    const std::vector<double>& baseline = ctx.Baseline();
    std::vector<std::string> methods = ctx.Names(ctx.warm_methods);
    if (ctx.config.lqr) methods.push_back("lqr");
    const std::size_t n = ctx.tasks.test.size();
    std::vector<double> reward(methods.size() * n);
    ParallelFor(reward.size(), ctx.threads, [&](std::size_t item) {
      const std::size_t w = item / n;
      const int t = static_cast<int>(item % n);
      const Eigen::VectorXd& theta = w < ctx.warm_methods.size()
                                         ? ctx.zero_shot[ctx.warm_methods[w]][t].theta
                                         : ctx.lqr_test[t];
      try {
        reward[item] = ZeroShotReward(ctx.config, ctx.trial, t, ctx.tasks.test[t], theta);
      } catch (DivergenceError& e) {
        e.SetSubject("the " + methods[w] + " zero-shot policy");
        throw;
      }
    });
    for (std::size_t w = 0; w < methods.size(); ++w)
      for (std::size_t t = 0; t < n; ++t) {
        const double r = reward[w * n + t];
        out.zero_shot.push_back({ctx.trial, static_cast<int>(t), methods[w], r, r - baseline[t]});
      }
  };
  registry.Add("zero_shot",
               "zero-shot policies on the test tasks from their descriptors (Figure 3a)", e);
}

}  // namespace tadell
