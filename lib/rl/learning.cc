#include "rl/learning.h"

#include "rl/trial.h"

namespace tadell {

void RegisterLearning(ExperimentRegistry& registry) {
  ExperimentInfo e;
  e.step = 4;
  e.stage = "learning curves";
  e.files = {CurveRow::kFile};
  e.work = [](const ExperimentConfig& config, int) -> std::uint64_t {
    return GetMethodSets(config).curve.size() * static_cast<std::uint64_t>(config.tasks.train) *
           (config.evaluation.iterations + 1ull);
  };
  e.run = [](TrialContext& ctx, Tables& out) {
    AppendCurves(
        ctx, CurvePhase::kLearning, ctx.Names(ctx.curve_methods), ctx.tasks.train,
        ctx.config.evaluation.iterations,
        [&](std::size_t c, int t) { return ctx.learners[ctx.curve_methods[c]]->Policy(t); },
        &out.curves);
    if (ctx.config.lqr)
      AppendCurves(
          ctx, CurvePhase::kLearning, {"lqr"}, ctx.tasks.train, 0,
          [&](std::size_t, int t) { return ctx.lqr_train[t]; }, &out.curves);
  };
  registry.Add("learning",
               "learning curves on the training tasks after the lifelong phase (Figure 1)", e);
}

}  // namespace tadell
