// `tadell sweep CONFIG key=v1,v2 ... [--grid FILE]`: the grid of every
// combination of any config keys, one ordinary run directory per point
// (docs/configuration.md, "Sweeps"). Hydra's multirun, on tadell's units: a
// point is a set of units like any run, so --shard, --resume and `tadell
// merge` work on a whole sweep, and `tadell tune` is a sweep with a score
// (experiment/tune.h).
//
// The sweep directory:
//   sweep.json       the plan: fixed overrides, axes, and each point's label,
//                    overrides, config hash and number of units
//   base.yaml        the config file the sweep was started from, verbatim
//   points/<label>/  the run directory of each point (docs/results.md)
//   sweep.csv        one row per point: its values and headline numbers
//                    (written once every point is complete)
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/enum_names.h"
#include "experiment/config.h"

namespace tadell {

struct RunOptions;  // runner.h

// Who made a sweep directory (sweep.json's "kind"): `tadell sweep` or
// `tadell tune`; each continues only its own.
enum class SweepKind { kSweep, kTune };
template <>
struct EnumNames<SweepKind> {
  static constexpr NameTable<SweepKind, 2> kNames = {{
      {SweepKind::kSweep, "sweep"},
      {SweepKind::kTune, "tune"},
  }};
};

// One dimension of the grid: the config keys it sets (several keys are set
// together, e.g. tadell.k and pg_ella.k) and the values it takes, each a
// YAML text as in an override.
struct SweepAxis {
  std::string name;  // its column in sweep.csv and its part of a point's label
  std::vector<std::string> keys;
  std::vector<std::string> values;
  // A variants axis (a grid file's `variants:`): value i is a name and sets
  // the overrides variant_overrides[i] ("key=value" each); `keys` is then
  // every key some variant sets.
  std::vector<std::vector<std::string>> variant_overrides;
};

struct SweepPoint {
  std::size_t index = 0;               // position in grid order
  std::string label;                   // directory-safe name, e.g. "pg.sigma=0.5,trials=2"
  std::vector<std::string> values;     // one per axis
  std::vector<std::string> overrides;  // the plan's fixed overrides, then key=value per axis key
};

struct SweepPlan {
  std::vector<std::string> fixed;  // overrides every point gets, in order
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;  // the product of the axes, the first outermost
};

// The values of a sweep argument's right-hand side: split at each `|` if it
// holds one outside brackets, braces and quotes, else at each such `,`;
// each value trimmed. "0.1,1" -> {"0.1", "1"}; "[0,0,30,6]|[0,0,10,2]" ->
// two lists; "[1,2]" -> one. Throws InputError for an empty value or
// unbalanced brackets.
std::vector<std::string> SplitSweepValues(const std::string& text);

// `key=v1,v2,...` or `key1,key2=v1,v2` (keys set together) as an axis; one
// value makes an axis of one value (a fixed override). Throws InputError
// naming the argument.
SweepAxis ParseSweepArgument(const std::string& text);

// A grid file: a YAML mapping of `key: [values to try]` (or `key1,key2:`),
// in order; a value that is not a list is an error naming its line. The
// key `variants` is a mapping of names to mappings of `key: value`: one
// axis, named `variant`, whose points set those keys (an ablation: the
// named combinations rather than a product). Throws config::ConfigError /
// InputError.
std::vector<SweepAxis> ReadSweepFile(const std::string& file);

// The plan of `fixed` overrides and `axes` (axes of one value become fixed
// overrides unless `keep_single_axes`): every combination, the first axis
// outermost. Throws InputError when an axis's key is set by anything else.
SweepPlan MakeSweepPlan(std::vector<std::string> fixed, const std::vector<SweepAxis>& axes,
                        bool keep_single_axes = false);

// The plan of command-line arguments (key=value, single values fixed, more
// values an axis) and an optional grid file's axes after them.
SweepPlan PlanFromArguments(const std::vector<std::string>& args, const std::string& grid_file);

// Each point's config: `config_file` with the point's overrides. Throws
// config::ConfigError naming the point's label and the problem.
std::vector<ExperimentConfig> LoadPointConfigs(const std::string& config_file,
                                               const SweepPlan& plan);

// The headline numbers of a run, per-step rewards averaged over tasks and
// trials, read from its summary.json, for every phase it has:
//   <m>_learning    mean over iterations 0..N of method m's mean learning
//                   curve (every method of config.methods with curves),
//   <m>_final       the curve's last iteration,
//   <m>_zero_shot   the mean zero-shot reward (zero-shot methods),
//   <m>_warm_start  mean over iterations of the mean warm-start curve.
// A null (non-finite) entry is NaN.
std::vector<std::pair<std::string, double>> HeadlineNumbers(const nlohmann::json& summary,
                                                            const ExperimentConfig& config);

struct SweepRow {
  SweepPoint point;
  std::string dir;  // the point's run directory
  nlohmann::json summary;
  std::vector<std::pair<std::string, double>> numbers;  // HeadlineNumbers
};

struct SweepResult {
  std::string out_dir;
  SweepKind kind = SweepKind::kSweep;  // who made the directory
  SweepPlan plan;
  std::vector<ExperimentConfig> configs;  // per point
  bool complete = false;                  // every point completed (rows filled)
  std::vector<SweepRow> rows;             // grid order; empty for a shard
  int units_computed = 0;
};

// sweep.csv: `point,label,<axis names>,<headline names>`, one row per point
// in grid order (values as YAML text, quoted when they hold a comma).
std::string SweepCsv(const SweepResult& result);
// The same as an aligned text table, then where the files are.
std::string SweepTable(const SweepResult& result);

// The number of units of the whole sweep (what `--shard I/N` shares out).
int CountSweepUnits(const std::vector<ExperimentConfig>& configs);

// Runs the points into <options.out_dir>/points/<label>/ (RunExperiment,
// with options' threads, shard, resume), in grid order. The directory must
// be new or empty, or hold this plan's sweep (its sweep.json), else it is
// refused before anything is written (--force moves it aside); a point that
// holds an unfinished run needs --resume, also checked before any point
// runs. A whole sweep then writes sweep.csv; a shard leaves that to
// MergeSweep. `kind` is recorded in sweep.json.
SweepResult RunSweep(const std::string& config_file, const SweepPlan& plan,
                     const RunOptions& options, SweepKind kind = SweepKind::kSweep);

// True when `dir` holds a sweep (its sweep.json).
bool IsSweepDir(const std::string& dir);

// The plan and base config of the sweep in `dir`, for `--resume DIR`
// without CONFIG: the plan from sweep.json, the config DIR/base.yaml.
struct StoredSweep {
  std::string config_file;  // DIR/base.yaml
  SweepKind kind = SweepKind::kSweep;
  SweepPlan plan;
};
StoredSweep ReadStoredSweep(const std::string& dir);

// `tadell merge DIR` of a sweep: merges every point's units (from its
// shards) into its result files, then writes sweep.csv. Checks that every
// point has all its units before merging any. Completed points are kept.
SweepResult MergeSweep(const std::string& dir, const RunOptions& options);

}  // namespace tadell
