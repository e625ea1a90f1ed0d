// `tadell sweep CONFIG key=v1,v2 ... [--grid FILE]`: the grid of every
// combination of any config keys, one ordinary run directory per point
// (docs/configuration.md, "Sweeps"). Hydra's multirun, on tadell's units: a
// point is a set of units like any run, so --shard, --resume and `tadell
// merge` work on a whole sweep, and `tadell tune` is a sweep with a score
// (runs/tune.h).
//
// The sweep directory:
//   sweep.json       the plan: fixed overrides, axes, and each point's label,
//                    overrides, config hash and number of units
//   base.yaml        the config file the sweep was started from, verbatim
//   points/<label>/  the run directory of each point (docs/results.md)
//   sweep.csv        one row per point: its values and headline numbers
//                    (written once every point is complete)
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runs/family.h"
#include "runs/sweep_dir.h"
#include "runs/sweep_plan.h"
#include "runs/sweep_table.h"

namespace tadell {

struct RunOptions;  // runs/runner.h

// Each point's config: `config_file` with the point's overrides, read by
// `load`. Throws config::ConfigError naming the point's label and the
// problem.
std::vector<std::shared_ptr<const RunConfig>> LoadPointConfigs(const std::string& config_file,
                                                               const SweepPlan& plan,
                                                               const ConfigLoader& load);

// The number of units of the whole sweep (what `--shard I/N` shares out).
int CountSweepUnits(const std::vector<std::shared_ptr<const RunConfig>>& configs);

// Runs the points into <options.out_dir>/points/<label>/ (Run,
// with options' threads, shard, resume), in grid order. The directory must
// be new or empty, or hold this plan's sweep (its sweep.json), else it is
// refused before anything is written (--force moves it aside); a point that
// holds an unfinished run needs --resume, also checked before any point
// runs. A whole sweep then writes sweep.csv; a shard leaves that to
// MergeSweep. `kind` is recorded in sweep.json.
SweepResult RunSweep(const std::string& config_file, const SweepPlan& plan,
                     const RunOptions& options, const ConfigLoader& load,
                     SweepKind kind = SweepKind::kSweep);

// `tadell merge DIR` of a sweep: merges every point's units (from its
// shards) into its result files, then writes sweep.csv. Checks that every
// point has all its units before merging any. Completed points are kept.
SweepResult MergeSweep(const std::string& dir, const RunOptions& options,
                       const ConfigLoader& load);

}  // namespace tadell
