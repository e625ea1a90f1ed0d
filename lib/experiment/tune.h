// `tadell tune CONFIG`: choosing k, mu, lambda on the tuning tasks by a grid
// that the config names (SPEC section 5, step 9; docs/tuning.md).
//
// A tune is a sweep (experiment/sweep.h) with a score: every grid point is
// a whole `tuning: true` run (the protocol on the tuning tasks only, so the
// test tasks are never touched) with the point's values set on every method
// of `tune.methods`, and any other keys swept beside them; a point's score
// is the combined performance of all the config's methods, or single-task
// PG's (ScoreSummary).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "experiment/config.h"
#include "experiment/sweep.h"
#include "experiment/tune_options.h"
#include "learners/dictionary.h"
#include "learners/method_options.h"

namespace tadell {

struct RunOptions;  // runner.h

// The dictionary options (k, mu, lambda) of a tunable method (its registry
// entry's tuned_options); nullptr for any other name.
DictionaryOptions* TunedOptions(MethodOptions& options, const std::string& method);
const DictionaryOptions* TunedOptions(const MethodOptions& options, const std::string& method);

// The sweep of `tadell tune` (experiment/sweep.h): the config (with the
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

// A point's score and the parts it averages, in order.
struct TuneScore {
  double score = 0.0;
  std::vector<std::pair<std::string, double>> parts;  // e.g. {"tadell_learning", -0.51}
};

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

struct TuneRow {
  SweepPoint point;
  ExperimentConfig config;  // the point's
  TuneScore score;
};

// Rows sorted by score, best first; NaN scores last; ties keep grid order.
void SortRows(std::vector<TuneRow>* rows);

// tune.csv: with score combined `k,mu,lambda,` (the point's value, shared by
// the tune methods, or empty when they differ), then every other axis,
// then `score,<parts>`; one row per point in the given order.
std::string TuneCsv(const std::vector<TuneRow>& rows, const SweepPlan& plan);

// The best point's axes as dotted overrides, e.g. {"pg_ella.k=3", "tadell.k=3", ...}.
std::vector<std::string> BestOverrides(const TuneRow& best, const SweepPlan& plan);
// best.yaml: the same as a YAML snippet, `tadell: {k: 3, mu: 100, lambda: 100}`,
// with the score and the command-line overrides as comments.
std::string BestYaml(const TuneRow& best, const SweepPlan& plan);

// The rows as an aligned text table (best first), then the best point.
std::string TuneReport(const std::vector<TuneRow>& rows, const SweepPlan& plan);

struct TuneResult {
  std::vector<TuneRow> rows;  // sorted, best first; empty for a shard
  std::string out_dir;
  SweepPlan plan;
};

// Scores a complete sweep of `tadell tune` and writes <out_dir>/tune.csv
// and <out_dir>/best.yaml (after RunSweep, or MergeSweep of its shards).
TuneResult FinishTune(const SweepResult& sweep);

// RunSweep of a TunePlan (or the plan a tuning directory stored) into
// options.out_dir (its points/<label>/, sweep.json, sweep.csv; --shard,
// --resume as for any sweep), then FinishTune when it is whole. Logs one
// line per point.
TuneResult RunTune(const std::string& config_file, const SweepPlan& plan,
                   const RunOptions& options);

}  // namespace tadell
