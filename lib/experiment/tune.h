// `tadell tune CONFIG`: choosing k, mu, lambda on the tuning tasks by a grid
// that the config names (SPEC section 5, step 9; docs/tuning.md).
//
// Every grid point is a whole `tuning: true` run (the protocol on the tuning
// tasks only, so the test tasks are never touched) with the point's values
// set on every method of `tune.methods`; a point's score is the combined
// performance of all the config's methods (ScoreSummary).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "experiment/config.h"
#include "experiment/tune_options.h"
#include "learners/dictionary.h"
#include "learners/method_options.h"

namespace tadell {

struct RunOptions;  // runner.h

// The dictionary options (k, mu, lambda) of a tunable method (its registry
// entry's tuned_options); nullptr for any other name.
DictionaryOptions* TunedOptions(MethodOptions& options, const std::string& method);
const DictionaryOptions* TunedOptions(const MethodOptions& options, const std::string& method);

// One point of the grid. An absent value is not tuned: each method keeps
// its own.
struct GridPoint {
  std::size_t index = 0;  // position in grid order (k outermost, then mu, then lambda)
  std::optional<int> k;
  std::optional<double> mu;
  std::optional<double> lambda;

  // A directory-safe name, e.g. "k1_mu0.1_lambda0.001" ("config" if nothing is tuned).
  std::string Label() const;
};

// The grid in order: the product of the non-empty lists, k outermost and
// lambda innermost (itertools.product order).
std::vector<GridPoint> ExpandGrid(const TuneOptions& tune);

// The config of one grid point: `tuning: true`, experiments [learning,
// zero_shot, warm_start], tune.trials if set, and the point's values on
// every method of tune.methods.
ExperimentConfig PointConfig(const ExperimentConfig& config, const GridPoint& point);

// A point's score and the parts it averages, in order.
struct TuneScore {
  double score = 0.0;
  std::vector<std::pair<std::string, double>> parts;  // e.g. {"tadell_learning", -0.51}
};

// The combined performance of all methods (docs/tuning.md): the mean of
//   <m>_learning   = mean over iterations 0..N of the mean learning curve,
//                    for every method m of config.methods with learning curves;
//   <m>_zero_shot  = the mean zero-shot reward, and
//   <m>_warm_start = the mean over iterations of the mean warm-start curve,
//                    for every zero-shot method m of config.methods,
// each a per-step reward averaged over trials, read from a run's summary.json.
// Throws InputError naming a missing entry; a null (non-finite) value makes
// the score NaN.
TuneScore ScoreSummary(const nlohmann::json& summary, const ExperimentConfig& config);

struct TuneRow {
  GridPoint point;
  TuneScore score;
};

// Rows sorted by score, best first; NaN scores last; ties keep grid order.
void SortRows(std::vector<TuneRow>* rows);

// tune.csv: `k,mu,lambda,score,<parts>`, one row per point in the given
// order. An untuned column holds the value the tune methods share, or is
// empty when they differ.
std::string TuneCsv(const std::vector<TuneRow>& rows, const ExperimentConfig& config);

// The best point as dotted overrides, e.g. {"tadell.k=3", "tadell.mu=100", ...},
// for every method of tune.methods and every tuned value.
std::vector<std::string> BestOverrides(const GridPoint& best, const TuneOptions& tune);
// best.yaml: the same as a YAML snippet, `tadell: {k: 3, mu: 100, lambda: 100}`,
// with the score and the command-line overrides as comments.
std::string BestYaml(const TuneRow& best, const TuneOptions& tune);

// The rows as an aligned text table (best first), then the best point.
std::string TuneReport(const std::vector<TuneRow>& rows, const ExperimentConfig& config);

struct TuneResult {
  std::vector<TuneRow> rows;  // sorted, best first
  std::string out_dir;
};

// Runs every grid point into <out_dir>/points/<label>/ (RunExperiment with
// options.threads), scores it, and writes <out_dir>/tune.csv and
// <out_dir>/best.yaml. Logs one line per point. Throws InputError when
// config.tune is not valid.
TuneResult RunTune(const ExperimentConfig& config, const RunOptions& options);

}  // namespace tadell
