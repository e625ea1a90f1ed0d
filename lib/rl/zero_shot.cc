#include "rl/zero_shot.h"

#include "control/stability.h"
#include "core/finite.h"
#include "core/parallel.h"
#include "rl/trial.h"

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
    const auto policy = [&](std::size_t w, std::size_t t) -> const Eigen::VectorXd& {
      return w < ctx.warm_methods.size() ? ctx.zero_shot[ctx.warm_methods[w]][t].theta
                                         : ctx.lqr_test[t];
    };
    ParallelFor(reward.size(), ctx.threads, [&](std::size_t item) {
      const std::size_t w = item / n;
      const int t = static_cast<int>(item % n);
      const Eigen::VectorXd& theta = policy(w, static_cast<std::size_t>(t));
      try {
        reward[item] = ZeroShotReward(ctx.config, ctx.trial, t, ctx.tasks.test[t], theta);
      } catch (DivergenceError& e) {
        e.SetSubject("the " + methods[w] + " zero-shot policy");
        throw;
      }
    });
    // Each policy's closed loop on its task's sampled linearisation (one
    // per task, shared by the methods).
    std::vector<DiscreteSystem> linearised;
    for (const Task& task : ctx.tasks.test)
      linearised.push_back(SampledLinearization(ctx.domain, task));
    for (std::size_t w = 0; w < methods.size(); ++w)
      for (std::size_t t = 0; t < n; ++t) {
        const double r = reward[w * n + t];
        const double radius = ClosedLoopSpectralRadius(linearised[t], policy(w, t));
        out.zero_shot.push_back(
            {ctx.trial, static_cast<int>(t), methods[w], r, r - baseline[t], radius});
      }
  };
  registry.Add("zero_shot",
               "zero-shot policies on the test tasks from their descriptors (Figure 3a)", e);
}

}  // namespace tadell
