#include "runs/runner.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "core/check.h"
#include "core/files.h"
#include "core/interrupt.h"
#include "core/progress.h"
#include "runs/meta.h"
#include "runs/run_dir.h"
#include "runs/units.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Removes the result files (RunConfig::ResultFiles and ResultDirs) of the run of this
// config that `dir` holds (PrepareOutputDir said so: a resume, a merge), and
// nothing else: every one it can, then reports the first it could not, so a
// failed run leaves as little of the older state as possible and the error
// lands in meta.json.
void RemoveStaleResults(const fs::path& dir, const RunConfig& config) {
  std::error_code first;
  fs::path first_path;
  auto remove = [&](const fs::path& p, bool all) {
    std::error_code ec;
    if (all)
      fs::remove_all(p, ec);
    else
      fs::remove(p, ec);
    if (ec && !first) {
      first = ec;
      first_path = p;
    }
  };
  for (const std::string& f : config.ResultFiles()) remove(dir / f, false);
  for (const std::string& d : config.ResultDirs()) remove(dir / d, true);
  if (first) throw fs::filesystem_error("cannot remove a stale result file", first_path, first);
}

// Leftover temporary files of the atomic writes of a killed process
// (`<file>.tmp.<pid>`), which are never read as results or units. Only the
// files this process may write are cleaned: with `shard` set, its own units
// and shard record and the result files (which no shard writes), so
// concurrent shards of a shared directory keep their in-flight files.
void RemoveTemporaries(const fs::path& dir, const RunConfig& config, const std::set<int>& mine,
                       bool sharded, const std::string& shard_record) {
  auto is_tmp_of = [](const std::string& name, const std::string& file) {
    return name.rfind(file + ".tmp.", 0) == 0;
  };
  auto clean = [&](const fs::path& d, const std::function<bool(const std::string&)>& ours) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) return;
    std::vector<fs::path> doomed;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (ours(e.path().filename().string())) doomed.push_back(e.path());
    for (const auto& p : doomed) fs::remove(p, ec);
  };
  clean(dir, [&](const std::string& name) {
    for (const std::string& f : config.ResultFiles())
      if (is_tmp_of(name, f)) return true;
    return is_tmp_of(name, "meta.json") || (!sharded && is_tmp_of(name, "config.yaml"));
  });
  for (const std::string& d : config.ResultDirs())
    clean(dir / d, [](const std::string& name) { return name.find(".tmp.") != std::string::npos; });
  clean(dir / "units", [&](const std::string& name) {
    for (int u : mine)
      if (is_tmp_of(name, "trial" + std::to_string(u) + ".json")) return true;
    return false;
  });
  if (sharded)
    clean(dir / "shards", [&](const std::string& name) { return is_tmp_of(name, shard_record); });
}

// The units this process computes: those whose index, offset by
// options.unit_offset, is options.shard_index modulo options.shard_count.
std::vector<int> MyUnits(int n_units, const RunOptions& options) {
  std::vector<int> mine;
  for (int u = 0; u < n_units; ++u)
    if ((options.unit_offset + u) % options.shard_count == options.shard_index) mine.push_back(u);
  return mine;
}

std::string ShardName(const RunOptions& options) {
  return std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count);
}

// The summary of a run that `dir` already holds complete (nothing is run).
RunSummary CompletedRun(const RunOptions& options, const PreparedDir& prepared, bool sharded) {
  RunSummary run;
  run.out_dir = options.out_dir;
  run.status = RunStatus::kCompleted;
  run.unchanged = true;
  run.completed_at = prepared.end_time;
  if (sharded) return run;
  const fs::path summary = fs::path(options.out_dir) / "summary.json";
  try {
    run.summary = json::parse(ReadFile(summary));
  } catch (const std::exception& e) {
    throw InputError(options.out_dir + " holds this config's completed run, but " +
                     summary.string() + " cannot be read (" + ErrorText(e) +
                     "): --resume rewrites the result files from its units");
  }
  return run;
}

// The units of `mine` to compute: with --resume, those without a complete
// unit file of this config (the others are recorded as reused). Every unit
// is checked whole before anything is removed, so a resume that finds a bad
// unit has deleted nothing when it says so.
std::vector<int> UnitsToRun(const RunConfig& config, const std::vector<int>& mine,
                            const RunOptions& options, const std::string& hash, Meta& meta) {
  std::vector<int> todo;
  for (int u : mine) {
    std::string mismatch;
    if (options.resume && ReadUnit(options.out_dir, u, hash, config, &mismatch)) {
      meta.j["units_reused"].push_back(u);
      continue;
    }
    if (!mismatch.empty()) spdlog::warn("recomputing unit {}: {}", u, mismatch);
    todo.push_back(u);
  }
  return todo;
}

// Computes `todo`, writing each unit as soon as it is done.
void ComputeUnits(const RunConfig& config, const std::vector<int>& todo, const RunOptions& options,
                  const std::string& hash, Meta& meta, RunSummary& run) {
  std::uint64_t total = 0;
  for (int u : todo) total += config.UnitWork(u);
  Progress progress(config.Name(), total, options.progress);
  auto tick = [&progress](std::uint64_t n) {
    progress.Add(n);
    ThrowIfInterrupted();
  };
  for (int u : todo) {
    ThrowIfInterrupted();
    const json body = config.RunUnit(u, std::max(1, options.threads), tick, progress);
    WriteUnit(options.out_dir, u, body, hash);
    meta.j["units_computed"].push_back(u);
    run.units_computed.push_back(u);
    meta.Write(RunStatus::kRunning);
  }
  progress.Finish();
}

// Every unit of `config` read back from `dir`, exactly as `tadell merge`
// reads them, so every way of running gives the same bytes.
std::vector<json> ReadBackUnits(const RunConfig& config, const fs::path& dir,
                                const std::string& hash) {
  std::vector<json> units;
  for (int u = 0; u < config.CountUnits(); ++u) {
    std::string mismatch;
    std::optional<json> body = ReadUnit(dir, u, hash, config, &mismatch);
    // The directory's lock keeps other tadell processes out, so only
    // something else can have removed or changed the unit.
    if (!body)
      throw std::runtime_error(
          "unit " + std::to_string(u) + " of " + dir.string() +
          " could not be read back after it was written (" +
          (mismatch.empty() ? UnitPath(dir, u).string() + " is missing" : mismatch) +
          "): was the directory changed meanwhile? --resume " + dir.string() + " recomputes it");
    units.push_back(std::move(*body));
  }
  return units;
}

// Writes the result files of `units` into `dir`, recording what they add to
// meta.json.
json WriteRunResults(const RunConfig& config, const fs::path& dir, const std::vector<json>& units,
                     Meta& meta) {
  WrittenResults written = config.WriteResults(dir, units);
  for (const auto& [key, value] : written.meta.items()) meta.j[key] = value;
  return std::move(written.summary);
}

void CheckShard(const RunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count)
    throw InputError("--shard I/N needs 0 <= I < N, got " + std::to_string(options.shard_index) +
                     "/" + std::to_string(options.shard_count));
  if (options.unit_offset < 0) throw InputError("unit offset must be >= 0");
}

// The directory request of a run or shard.
OutputDirRequest RunRequest(const RunOptions& options) {
  OutputDirRequest request;
  request.kind = options.shard_count > 1 ? OutputDirRequest::Kind::kShard
                                         : OutputDirRequest::Kind::kRun;
  request.resume = options.resume;
  request.force = options.force;
  request.shard = ShardName(options);
  request.inputs = options.inputs;
  return request;
}

void LogStart(const RunConfig& config, const RunOptions& options) {
  if (!options.progress) return;
  const bool sharded = options.shard_count > 1;
  spdlog::info("{} {} ({}{}) into {}", options.resume ? "resuming" : "running", config.Name(),
               config.Describe(),
               sharded ? ", shard " + std::to_string(options.shard_index) + "/" +
                             std::to_string(options.shard_count)
                       : std::string(),
               options.out_dir);
}

// meta.json of a run (or DIR/shards/I-of-N.json of a shard).
Meta RunMeta(const RunConfig& config, const RunOptions& options) {
  const bool sharded = options.shard_count > 1;
  const fs::path dir(options.out_dir);
  Meta meta;
  meta.path = sharded ? dir / "shards" / (ShardName(options) + ".json") : dir / "meta.json";
  meta.j = NewMeta(config, options);
  meta.j["shard"] = sharded ? json(std::to_string(options.shard_index) + "/" +
                                   std::to_string(options.shard_count))
                            : json();
  meta.j["resume"] = options.resume;
  meta.j["units_computed"] = json::array();
  meta.j["units_reused"] = json::array();
  return meta;
}

}  // namespace

RunSummary Run(const RunConfig& config, const RunOptions& options) {
  CheckShard(options);
  CheckRunName(config.Name());
  const fs::path dir(options.out_dir);
  const bool sharded = options.shard_count > 1;
  const std::string hash = ConfigHash(config);
  const std::string yaml = config.ResolvedYaml();
  const std::vector<int> mine = MyUnits(config.CountUnits(), options);
  // Held until the run returns: no other process writes this run meanwhile.
  OutputDirRequest request = RunRequest(options);
  for (const std::string& f : config.InputFiles()) request.inputs.push_back(f);
  PreparedDir prepared = PrepareOutputDir(dir, yaml, hash, request);
  if (prepared.action == DirAction::kComplete) return CompletedRun(options, prepared, sharded);

  RunSummary run;
  run.out_dir = options.out_dir;
  LogStart(config, options);
  Meta meta = RunMeta(config, options);
  // Written first, so an older state's `completed` never outlives this run.
  WithMeta(meta, [&] {
    const std::vector<int> todo = UnitsToRun(config, mine, options, hash, meta);
    if (prepared.action == DirAction::kContinue) {
      // The directory holds this config's run (PrepareOutputDir): a resume
      // drops its result files, which the units rewrite, and a resumed
      // shard the merged meta.json they came with. Another shard of a shared
      // directory adds its units and removes nothing.
      if (options.resume) {
        RemoveStaleResults(dir, config);
        if (sharded) {
          std::error_code ec;
          fs::remove(dir / "meta.json", ec);
        }
      }
      RemoveTemporaries(dir, config, std::set<int>(mine.begin(), mine.end()), sharded,
                        ShardName(options) + ".json");
    }
    WriteFileAtomic(dir / "config.yaml", yaml);
    if (options.resume)
      spdlog::info("resume: {} of {} units complete, {} to run", mine.size() - todo.size(),
                   mine.size(), todo.size());
    ComputeUnits(config, todo, options, hash, meta, run);
    if (sharded) return;
    run.summary = WriteRunResults(config, dir, ReadBackUnits(config, dir, hash), meta);
  });
  run.status = meta.recorded;
  return run;
}

namespace {

// The configs of the run directories `dirs`, which must all be of one
// config (that of dirs[0], returned).
std::unique_ptr<RunConfig> MergedConfig(const std::vector<std::string>& dirs,
                                        const ConfigLoader& load) {
  auto load_dir = [&load](const fs::path& d) {
    const fs::path file = d / "config.yaml";
    std::error_code ec;
    if (!fs::exists(file, ec))
      throw InputError(d.string() + " is not a run directory: it has no config.yaml");
    return load(file.string(), {});
  };
  std::unique_ptr<RunConfig> config = load_dir(dirs[0]);
  const std::string hash = ConfigHash(*config);
  const std::string yaml = config->ResolvedYaml();
  for (std::size_t i = 1; i < dirs.size(); ++i) {
    const std::unique_ptr<RunConfig> other = load_dir(dirs[i]);
    if (ConfigHash(*other) == hash) continue;
    std::string keys;
    for (const std::string& k : DifferingKeys(other->ResolvedYaml(), yaml, dirs[i], dirs[0]))
      keys += (keys.empty() ? "" : ", ") + k;
    throw InputError(dirs[i] + "/config.yaml differs from " + dirs[0] + "/config.yaml (" +
                     (keys.empty() ? "hash " + ConfigHash(*other) + " vs " + hash
                                   : "keys that differ: " + keys) +
                     "): units of different configs cannot be merged");
  }
  return config;
}

// Every unit of `config`, each from the first of `dirs` holding it complete;
// throws InputError listing the missing ones (after `cleanup`).
std::vector<json> CollectUnits(const RunConfig& config, const std::vector<std::string>& dirs,
                               json* sources, const std::function<void()>& cleanup) {
  const std::string hash = ConfigHash(config);
  const int n_units = config.CountUnits();
  std::vector<json> units;
  std::vector<std::string> missing, notes;
  for (int u = 0; u < n_units; ++u) {
    std::optional<json> found;
    for (const auto& d : dirs) {
      std::string mismatch;
      found = ReadUnit(d, u, hash, config, &mismatch);
      if (!mismatch.empty()) notes.push_back(mismatch);
      if (found) {
        sources->push_back(d);
        break;
      }
    }
    if (found)
      units.push_back(std::move(*found));
    else
      missing.push_back(std::to_string(u));
  }
  if (missing.empty()) return units;
  std::string list;
  for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
  std::string msg = "merge: " + std::to_string(missing.size()) + " of " + std::to_string(n_units) +
                    " units are missing" + (notes.empty() ? "" : " or unusable") + " (" + list +
                    "); run them with `tadell run CONFIG --resume DIR` or the missing --shard";
  for (const auto& n : notes) msg += "\n  " + n;
  cleanup();
  throw InputError(msg);
}

}  // namespace

namespace {

// MergeRuns, or with `write` false only its checks: everything a merge
// refuses is refused before anything is written, and nothing is written.
RunSummary Merge(const std::vector<std::string>& dirs, const std::string& out_dir,
                 const RunOptions& options, const ConfigLoader& load, bool write) {
  if (dirs.empty()) throw InputError("merge: name at least one run directory");
  const std::unique_ptr<RunConfig> config = MergedConfig(dirs, load);
  CheckRunName(config->Name());
  const fs::path out = out_dir.empty() ? fs::path(dirs[0]) : fs::path(out_dir);
  OutputDirRequest request;
  request.kind = OutputDirRequest::Kind::kMerge;
  request.force = options.force;
  request.inputs = config->InputFiles();
  for (const auto& d : dirs) {
    std::error_code ec;
    request.merge_reads_dir = request.merge_reads_dir || fs::equivalent(d, out, ec);
  }
  // First, so a merge of shards that still run says so rather than that
  // their units are missing; it changes nothing in `out` yet.
  PreparedDir prepared = PrepareOutputDir(out, config->ResolvedYaml(), ConfigHash(*config), request);
  RunSummary run;
  run.out_dir = out.string();
  if (prepared.action == DirAction::kComplete) {
    run.status = RunStatus::kCompleted;
    run.unchanged = true;
    run.completed_at = prepared.end_time;
    return run;
  }
  json sources = json::array();
  auto leave_no_trace = [&] {
    // Nothing was written: leave no trace, not even a new empty `out`.
    if (!prepared.created) return;
    prepared = PreparedDir();
    std::error_code ec;
    fs::remove(out, ec);
  };
  const std::vector<json> units = CollectUnits(*config, dirs, &sources, leave_no_trace);
  if (!write) {
    leave_no_trace();
    return run;
  }
  RunOptions o = options;
  o.out_dir = out.string();
  Meta meta;
  meta.path = out / "meta.json";
  meta.j = NewMeta(*config, o);
  meta.j["merged_from"] = dirs;
  meta.j["unit_sources"] = sources;
  WithMeta(meta, [&] {
    if (prepared.action == DirAction::kContinue) {
      RemoveStaleResults(out, *config);
      RemoveTemporaries(out, *config, {}, /*sharded=*/false, "");
    }
    WriteFileAtomic(out / "config.yaml", config->ResolvedYaml());
    run.summary = WriteRunResults(*config, out, units, meta);
  });
  run.status = meta.recorded;
  return run;
}

}  // namespace

RunSummary MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir,
                     const RunOptions& options, const ConfigLoader& load) {
  return Merge(dirs, out_dir, options, load, /*write=*/true);
}

void CheckMerge(const std::vector<std::string>& dirs, const std::string& out_dir,
                const RunOptions& options, const ConfigLoader& load) {
  Merge(dirs, out_dir, options, load, /*write=*/false);
}

}  // namespace tadell
