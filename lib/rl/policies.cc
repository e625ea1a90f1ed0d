#include "rl/policies.h"

#include <map>
#include <utility>

#include "control/stability.h"
#include "rl/trial.h"
#include "learners/learner.h"

namespace tadell {

void RegisterPolicies(ExperimentRegistry& registry) {
  ExperimentInfo e;
  e.step = 8.3;
  e.stage = "policies";
  e.files = {PolicyRow::kFile};
  e.run = [](TrialContext& ctx, Tables& out) {
    const ExperimentConfig& config = ctx.config;
    // Each task's sampled linearisation, for the policies' spectral radii.
    std::map<std::pair<std::string, int>, DiscreteSystem> linearised;
    auto add = [&](const std::string& split, int t, const std::string& method,
                   const Eigen::VectorXd& th) {
      auto it = linearised.find({split, t});
      if (it == linearised.end()) {
        const Task& task = split == "train" ? ctx.tasks.train.at(t) : ctx.tasks.test.at(t);
        it = linearised.emplace(std::make_pair(split, t), SampledLinearization(ctx.domain, task))
                 .first;
      }
      out.policies.push_back({ctx.trial, split, t, method,
                              std::vector<double>(th.data(), th.data() + th.size()),
                              ClosedLoopSpectralRadius(it->second, th)});
    };
    std::map<int, const Presentation*> latest;
    for (const Presentation& p : ctx.stream) latest[p.task] = &p;
    for (const auto& [t, p] : latest) add("train", t, "alpha", p->alpha);
    for (std::size_t m : ctx.curve_methods)
      if (!Methods().Get(config.methods[m]).theta_init_baseline)
        for (int t = 0; t < config.tasks.train; ++t)
          add("train", t, config.methods[m], ctx.learners[m]->Policy(t));
    for (std::size_t t = 0; t < ctx.lqr_train.size(); ++t)
      add("train", static_cast<int>(t), "lqr", ctx.lqr_train[t]);
    for (std::size_t m : ctx.zero_shot_methods)
      for (int t = 0; t < config.tasks.test; ++t)
        add("test", t, config.methods[m], ctx.zero_shot[m][t].theta);
    for (std::size_t t = 0; t < ctx.lqr_test.size(); ++t)
      add("test", static_cast<int>(t), "lqr", ctx.lqr_test[t]);
  };
  registry.Add("policies",
               "every learned policy, for the scatter of its first two parameters (Figure 7)", e);
}

}  // namespace tadell
