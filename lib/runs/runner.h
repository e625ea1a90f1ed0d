// `tadell run` and `tadell merge` for any problem family: the whole run of
// a config (runs/family.h), as a set of units (runs/units.h) that any
// number of processes can share, merged into the result files
// (docs/results.md). What the output directory may hold beforehand, and its
// lock, are runs/run_dir.h; meta.json is runs/meta.h.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runs/family.h"
#include "runs/run_dir.h"

namespace tadell {

struct RunOptions {
  std::string out_dir;       // results directory (created; run_dir.h says what it may hold)
  int threads = 1;           // worker threads; results do not depend on it
  std::string command_line;  // recorded in meta.json
  bool progress = true;      // progress display / log lines on stderr
  // --shard I/N: compute only the units whose index modulo N is I, and leave
  // the merge to `tadell merge`. N = 1 is a whole run.
  int shard_index = 0;
  int shard_count = 1;
  // The shard takes unit u when (unit_offset + u) modulo N is I: a sweep
  // numbers the units of all its points in a row (runs/sweep.h), so
  // its shards share out every point's units evenly.
  int unit_offset = 0;
  // --resume: keep the units of `out_dir` that are complete and belong to
  // this config; compute only the others. `out_dir` must hold a run of this
  // config.
  bool resume = false;
  // --force: move whatever `out_dir` holds aside to `out_dir`.old-<UTC time>
  // (rename, never delete) and start afresh.
  bool force = false;
  // The files the run reads (its config file; the runner adds the config's
  // InputFiles): --force refuses a directory holding one of them.
  std::vector<std::string> inputs;
};

// What a run returns (Ceres' Summary): how it ended, where its files are,
// and what it measured.
struct RunSummary {
  RunStatus status = RunStatus::kCompleted;  // a failed or interrupted run throws
  std::string out_dir;
  // out_dir already held this config's completed run (finished at
  // `completed_at`): nothing was run or written, `summary` is its summary.json.
  bool unchanged = false;
  std::string completed_at;
  std::vector<int> units_computed;  // the units this process computed
  nlohmann::json summary;           // what summary.json holds (null for a shard)
};

// Runs the units of `config` that `options` selects, each written to
// out_dir/units/ as soon as it is done. A whole run (no shard) then merges
// them into the result files; meta.json says `running` while it works, then
// `completed`, `interrupted` (SIGINT/SIGTERM; Interrupted is rethrown) or
// `failed` with the error (rethrown; written in place if the disk is too
// full for a temporary file). A shard records its state in
// out_dir/shards/<I>-of-<N>.json instead. Throws InputError, before changing
// anything, when out_dir holds something the rules of run_dir.h refuse.
RunSummary Run(const RunConfig& config, const RunOptions& options);

// Merges the units found in `dirs` (each a run directory holding the same
// config.yaml, read by `load`) into the result files of `out_dir` (default:
// dirs[0]); throws InputError naming what is missing or inconsistent,
// before writing anything. `options.force` moves what out_dir holds aside
// first (not when out_dir is one of `dirs`).
RunSummary MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir,
                     const RunOptions& options, const ConfigLoader& load);

// Every check of MergeRuns (the configs, the output directory's rules, every
// unit present and whole), writing nothing: throws what MergeRuns would.
void CheckMerge(const std::vector<std::string>& dirs, const std::string& out_dir,
                const RunOptions& options, const ConfigLoader& load);

}  // namespace tadell
