// The driver of `tadell tune` for any problem family (docs/tuning.md): a
// tune is a sweep (runs/sweep.h) with a score. The family makes the plan (a
// TunePlanner: the RL protocol's is rl/tune.h, every point a `tuning: true`
// run on the tuning tasks only) and scores each point's summary.json
// (RunConfig::Score); this ranks the points and writes tune.csv and
// best.yaml.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "runs/family.h"
#include "runs/sweep.h"

namespace tadell {

struct RunOptions;  // runs/runner.h

// What every family's tune plan sets itself, so that no axis may: the keys
// tune, tuning, experiments, trials and any key below them.
bool TuneSetsKey(const std::string& key);

// summary[path[0]][path[1]]...; throws InputError "summary.json has no
// 'a.b.c'" naming the first missing step (a family's Score).
const nlohmann::json& SummaryEntry(const nlohmann::json& summary,
                                   const std::vector<std::string>& path);

struct TuneRow {
  SweepPoint point;
  // The columns naming the point before its score (RunConfig::TuneColumns).
  std::vector<std::pair<std::string, std::string>> columns;
  TuneScore score;
};

// Rows sorted by score, best first; NaN scores last; ties keep grid order.
void SortRows(std::vector<TuneRow>* rows);

// tune.csv: the point's columns (e.g. `k,mu,lambda,` and every other axis),
// then `score,<parts>`; one row per point in the given order.
std::string TuneCsv(const std::vector<TuneRow>& rows);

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
                   const RunOptions& options, const ConfigLoader& load);

}  // namespace tadell
