// `tadell run` and `tadell merge`: the whole experiment of a config, as a
// set of units (one per trial, experiment/units.h) that any number of
// processes can share, merged into the result files (docs/results.md).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/config.h"

namespace tadell {

struct RunOptions {
  std::string out_dir;       // results directory (created)
  int threads = 1;           // worker threads; results do not depend on it
  std::string command_line;  // recorded in meta.json
  bool progress = true;      // progress display / log lines on stderr
  // --shard I/N: compute only the units whose index modulo N is I, and leave
  // the merge to `tadell merge`. N = 1 is a whole run.
  int shard_index = 0;
  int shard_count = 1;
  // --resume: keep the units of `out_dir` that are complete and belong to
  // this config; compute only the others.
  bool resume = false;
};

// What a run returns (Ceres' Summary): how it ended, where its files are,
// and what it measured.
struct RunSummary {
  std::string status;  // completed (a failed or interrupted run throws)
  std::string out_dir;
  double wall_seconds = 0;
  nlohmann::json timings = nlohmann::json::object();  // seconds per stage, summed over units
  std::vector<int> units_computed, units_reused;
  std::vector<std::string> files;  // result files written, relative to out_dir (none for a shard)
  nlohmann::json summary;          // what summary.json holds (null for a shard)
};

// The number of units of a config (its trials).
int CountUnits(const ExperimentConfig& config);

// Runs the units of `config` that `options` selects, each written to
// out_dir/units/ as soon as it is done. A whole run (no shard) then merges
// them into the result files; meta.json says `running` while it works, then
// `completed`, `interrupted` (SIGINT/SIGTERM; Interrupted is rethrown) or
// `failed` with the error (rethrown). A shard records its state in
// out_dir/shards/<I>-of-<N>.json instead.
RunSummary RunExperiment(const ExperimentConfig& config, const RunOptions& options);

// Merges the units found in `dirs` (each a run directory holding the same
// config.yaml) into the result files of `out_dir` (default: dirs[0]); throws
// InputError naming what is missing or inconsistent, before writing anything.
void MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir,
               const RunOptions& options);

}  // namespace tadell
