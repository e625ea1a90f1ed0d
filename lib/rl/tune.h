// `tadell tune` for the RL protocol: choosing k, mu, lambda (and any other
// key) on the tuning tasks (docs/tuning.md, docs/method.md section 6). The
// plan and the score; the driver is runs/tune.h.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "learners/dictionary.h"
#include "learners/method_options.h"
#include "rl/config.h"
#include "runs/family.h"
#include "runs/sweep_plan.h"

namespace tadell {

// The dictionary options (k, mu, lambda) of a tunable method (its registry
// entry's tuned_options); nullptr for any other name.
DictionaryOptions* TunedOptions(MethodOptions& options, const std::string& method);
const DictionaryOptions* TunedOptions(const MethodOptions& options, const std::string& method);

// The sweep of `tadell tune` (runs/sweep.h): the config (with the
// fixed overrides among `args`) changed in exactly these ways on every point
// (docs/tuning.md):
//   tuning=true                                   (the tuning tasks only)
//   experiments=[learning, zero_shot, warm_start] (score combined), or
//   experiments=[learning], methods=[pg]          (score pg)
//   trials=<tune.trials>                          (when not 0)
// and the axes k, mu, lambda (each set on every method of tune.methods,
// in that order, k outermost; an empty list is not an axis), then the axes
// of `args` (key=v1,v2) and of `grid_file`. Throws InputError when the tune
// section is not valid or an axis sets what the tune sets.
SweepPlan TunePlan(const std::string& config_file, const std::vector<std::string>& args,
                   const std::string& grid_file);

// The score of a point (docs/tuning.md), from its summary.json.
// tune.score `combined`: the mean of
//   <m>_learning   = mean over iterations 0..N of the mean learning curve,
//                    for every method m of config.methods with learning curves;
//   <m>_zero_shot  = the mean zero-shot reward, and
//   <m>_warm_start = the mean over iterations of the mean warm-start curve,
//                    for every zero-shot method m of config.methods;
// tune.score `pg`: pg_learning alone. Each a per-step reward averaged over
// trials. Throws InputError naming a missing entry; a null (non-finite)
// value makes the score NaN.
TuneScore ScoreSummary(const nlohmann::json& summary, const ExperimentConfig& config);


// The columns of a point in tune.csv: with score combined k, mu, lambda
// (the value the tune methods share in `config`, or "" when they differ),
// then every other axis of `plan` with the point's value.
std::vector<std::pair<std::string, std::string>> TuneColumns(const ExperimentConfig& config,
                                                             const SweepPlan& plan,
                                                             const SweepPoint& point);

}  // namespace tadell
