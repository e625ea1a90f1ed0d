#include "rl/warm_start.h"

#include "rl/trial.h"

namespace tadell {

void RegisterWarmStart(ExperimentRegistry& registry) {
  ExperimentInfo e;
  e.step = 6;
  e.stage = "warm starts";
  e.files = {CurveRow::kFile};
  e.work = [](const ExperimentConfig& config, int) -> std::uint64_t {
    return GetMethodSets(config).warm.size() * static_cast<std::uint64_t>(config.tasks.test) *
           (config.warm_start.iterations + 1ull);
  };
  e.run = [](TrialContext& ctx, Tables& out) {
    AppendCurves(
        ctx, CurvePhase::kWarmStart, ctx.Names(ctx.warm_methods), ctx.tasks.test,
        ctx.config.warm_start.iterations,
        [&](std::size_t c, int t) { return ctx.zero_shot[ctx.warm_methods[c]][t].theta; },
        &out.curves);
    if (ctx.config.lqr)
      AppendCurves(
          ctx, CurvePhase::kWarmStart, {"lqr"}, ctx.tasks.test, 0,
          [&](std::size_t, int t) { return ctx.lqr_test[t]; }, &out.curves);
  };
  registry.Add("warm_start", "PG on the test tasks from the zero-shot policies (Figures 3b-d, 4)",
               e);
}

}  // namespace tadell
