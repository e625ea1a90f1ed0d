#include "experiment/runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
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
#include "core/version.h"
#include "experiment/experiment.h"
#include "experiment/results.h"
#include "experiment/rows.h"
#include "experiment/run_dir.h"
#include "experiment/runtime.h"
#include "experiment/studies.h"
#include "experiment/trial.h"
#include "experiment/units.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The result files a merge writes (besides config.yaml and meta.json); a
// resume or a merge of a directory holding an earlier state of the same run
// removes them first, so a result directory never mixes states.
std::vector<std::string> ResultFiles() {
  std::vector<std::string> files;
  const Tables tables;
  Tables::ForEach(tables, [&](const auto& rows) {
    files.push_back(std::decay_t<decltype(rows)>::value_type::kFile);
  });
  files.push_back("summary.json");
  return files;
}

std::string IsoTime(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string HostName() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

// Removes the result files (ResultFiles(), models/) of the run of this
// config that `dir` holds (PrepareOutputDir said so: a resume, a merge), and
// nothing else: every one it can, then reports the first it could not, so a
// failed run leaves as little of the older state as possible and the error
// lands in meta.json.
void RemoveStaleResults(const fs::path& dir) {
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
  for (const std::string& f : ResultFiles()) remove(dir / f, false);
  remove(dir / "models", true);
  if (first) throw fs::filesystem_error("cannot remove a stale result file", first_path, first);
}

struct Meta {
  json j;
  fs::path path;
  RunStatus recorded = RunStatus::kRunning;  // the status last written
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  // In place if a temporary file cannot be written (a full disk), so the
  // status is recorded whenever the disk allows (WriteStatusFile).
  void Write(RunStatus status) {
    recorded = status;
    j["status"] = ToString(status);
    WriteStatusFile(path, DumpJson(j));
  }
  void Finish(RunStatus status) {
    j["end_time"] = IsoTime(std::chrono::system_clock::now());
    j["wall_seconds"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Write(status);
  }
};

json NewMeta(const ExperimentConfig& config, const RunOptions& options) {
  return {{"tadell_version", Version()},
          {"git_revision", GitRevision()},
          {"build_type", BuildType()},
          {"compiler", Compiler()},
          {"host", HostName()},
          {"command_line", options.command_line},
          {"name", config.name},
          {"seed", config.seed},
          {"threads", options.threads},
          {"config_hash", ConfigHash(config)},
          {"units", CountUnits(config)},
          {"start_time", IsoTime(std::chrono::system_clock::now())},
          {"end_time", nullptr},
          {"wall_seconds", nullptr},
          {"error", nullptr}};
}

// Runs `body`; records completed, interrupted or failed in `meta`.
template <class F>
void WithMeta(Meta& meta, F&& body) {
  meta.Write(RunStatus::kRunning);
  auto record = [&](RunStatus status, const std::string& what) {
    meta.j["error"] = what;
    try {
      meta.Finish(status);
    } catch (const std::exception& e2) {
      spdlog::error("could not record the {} run in {}: {}", ToString(status), meta.path.string(),
                    e2.what());
    }
  };
  try {
    body();
    meta.Finish(RunStatus::kCompleted);
  } catch (const Interrupted& e) {
    record(RunStatus::kInterrupted, e.what());
    throw;
  } catch (const std::exception& e) {
    record(RunStatus::kFailed, ErrorText(e));
    throw;
  }
}

// The result files of `config`: those every run has (tasks, sessions,
// curves) and those of its selected experiments.
std::set<std::string> SelectedFiles(const ExperimentConfig& config) {
  std::set<std::string> files = {TaskRow::kFile, SessionRow::kFile, CurveRow::kFile};
  for (const auto* e : ExperimentsInRunOrder())
    if (std::find(config.experiments.begin(), config.experiments.end(), e->name) !=
        config.experiments.end())
      files.insert(e->value.files.begin(), e->value.files.end());
  return files;
}

// Writes the result files of the units (in trial order) into `dir`; returns
// the summary and records the timings (and the runtime summary) in `meta`.
nlohmann::json WriteResults(const fs::path& dir, const ExperimentConfig& config,
                            const std::vector<TrialResult>& units, Meta& meta,
                            std::vector<std::string>* written) {
  const DomainSpec& spec = GetDomain(config.domain.name).spec();
  std::vector<const Tables*> parts;
  for (const auto& u : units) parts.push_back(&u.tables);
  const Tables data = MergeTables(parts);
  const std::set<std::string> files = SelectedFiles(config);
  Tables::ForEach(data, [&](const auto& rows) {
    using Row = typename std::decay_t<decltype(rows)>::value_type;
    if (!files.count(Row::kFile)) return;
    WriteFileAtomic(dir / Row::kFile, WriteCsv(rows, spec));
    written->push_back(Row::kFile);
  });
  bool any_model = false;
  json timings = json::object();    // summed over units
  json coherence = json::object();  // method -> per-trial M(L), M(D), M(K)
  for (const auto& u : units) {
    for (const auto& [file, model] : u.models) {
      if (!any_model) fs::create_directories(dir / "models");
      any_model = true;
      WriteFileAtomic(dir / "models" / file, DumpJson(model));
      written->push_back("models/" + file);
    }
    for (const auto& [k, v] : u.timings.items())
      timings[k] = timings.value(k, 0.0) + v.get<double>();
  }
  if (!units.empty())
    for (const auto& [method, _] : units[0].coherence.items()) {
      json per_trial = json::array();
      for (const auto& u : units) per_trial.push_back(u.coherence.at(method));
      coherence[method] = per_trial;
    }
  json summary =
      Summary(config.name, config.domain.name, config.trials,
              CurveSets(data.curves, static_cast<int>(units.size())), data.zero_shot, config.seed);
  summary["coherence"] = coherence;
  if (!data.studies.empty()) {
    summary["studies"] = StudiesSummary(data.studies);
    summary["study_comparisons"] = StudyComparisons(data.studies, config.seed);
  }
  WriteFileAtomic(dir / "summary.json", DumpJson(summary));
  written->push_back("summary.json");
  if (!data.runtime.empty()) meta.j["runtime"] = RuntimeSummary(data.runtime);
  meta.j["timings"] = timings;
  return summary;
}

// Leftover temporary files of the atomic writes of a killed process
// (`<file>.tmp.<pid>`), which are never read as results or units. Only the
// files this process may write are cleaned: with `shard` set, its own units
// and shard record and the result files (which no shard writes), so
// concurrent shards of a shared directory keep their in-flight files.
void RemoveTemporaries(const fs::path& dir, const std::set<int>& mine, bool sharded,
                       const std::string& shard_record) {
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
    for (const std::string& f : ResultFiles())
      if (is_tmp_of(name, f)) return true;
    return is_tmp_of(name, "meta.json") || (!sharded && is_tmp_of(name, "config.yaml"));
  });
  clean(dir / "models",
        [](const std::string& name) { return name.find(".tmp.") != std::string::npos; });
  clean(dir / "units", [&](const std::string& name) {
    for (int u : mine)
      if (is_tmp_of(name, "trial" + std::to_string(u) + ".json")) return true;
    return false;
  });
  if (sharded)
    clean(dir / "shards", [&](const std::string& name) { return is_tmp_of(name, shard_record); });
}

}  // namespace

int CountUnits(const ExperimentConfig& config) { return config.trials; }

RunSummary RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count)
    throw InputError("--shard I/N needs 0 <= I < N, got " + std::to_string(options.shard_index) +
                     "/" + std::to_string(options.shard_count));
  CheckRunName(config.name);
  const fs::path dir(options.out_dir);
  const bool sharded = options.shard_count > 1;
  const std::string hash = ConfigHash(config);
  const std::string yaml = ResolvedYaml(config);
  const int n_units = CountUnits(config);
  std::vector<int> mine;
  if (options.unit_offset < 0) throw InputError("unit offset must be >= 0");
  for (int u = 0; u < n_units; ++u)
    if ((options.unit_offset + u) % options.shard_count == options.shard_index) mine.push_back(u);
  const std::string shard_name =
      std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count);

  RunSummary run;
  run.out_dir = options.out_dir;
  OutputDirRequest request;
  request.kind = sharded ? OutputDirRequest::Kind::kShard : OutputDirRequest::Kind::kRun;
  request.resume = options.resume;
  request.force = options.force;
  request.shard = shard_name;
  // Held until the run returns: no other process writes this run meanwhile.
  PreparedDir prepared = PrepareOutputDir(dir, yaml, hash, request);
  run.moved_aside = prepared.moved_aside;
  if (prepared.action == DirAction::kComplete) {
    run.status = RunStatus::kCompleted;
    run.unchanged = true;
    run.completed_at = prepared.end_time;
    if (!sharded) {
      const fs::path summary = dir / "summary.json";
      try {
        run.summary = json::parse(ReadFile(summary));
      } catch (const std::exception& e) {
        throw InputError(options.out_dir + " holds this config's completed run, but " +
                         summary.string() + " cannot be read (" + ErrorText(e) +
                         "): --resume rewrites the result files from its units");
      }
    }
    return run;
  }

  if (options.progress)
    spdlog::info("{} {} ({} trials, domain {}{}) into {}", options.resume ? "resuming" : "running",
                 config.name, config.trials, config.domain.name,
                 sharded ? ", shard " + std::to_string(options.shard_index) + "/" +
                               std::to_string(options.shard_count)
                         : std::string(),
                 options.out_dir);
  Meta meta;
  meta.path = sharded ? dir / "shards" / (shard_name + ".json") : dir / "meta.json";
  meta.j = NewMeta(config, options);
  meta.j["shard"] =
      sharded
          ? json(std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count))
          : json();
  meta.j["resume"] = options.resume;
  meta.j["units_computed"] = json::array();
  meta.j["units_reused"] = json::array();
  // Written first, so an older state's `completed` never outlives this run.
  WithMeta(meta, [&] {
    // Every unit is checked whole (ReadUnit) before anything is removed, so a
    // resume that finds a bad unit has deleted nothing when it says so.
    std::vector<int> todo;
    for (int u : mine) {
      std::string mismatch;
      if (options.resume && ReadUnit(dir, u, hash, &mismatch)) {
        meta.j["units_reused"].push_back(u);
        run.units_reused.push_back(u);
        continue;
      }
      if (!mismatch.empty()) spdlog::warn("recomputing unit {}: {}", u, mismatch);
      todo.push_back(u);
    }
    if (prepared.action == DirAction::kContinue) {
      // The directory holds this config's run (PrepareOutputDir): a resume
      // drops its result files, which the units rewrite, and a resumed
      // shard the merged meta.json they came with. Another shard of a shared
      // directory adds its units and removes nothing.
      if (options.resume) {
        RemoveStaleResults(dir);
        if (sharded) {
          std::error_code ec;
          fs::remove(dir / "meta.json", ec);
        }
      }
      RemoveTemporaries(dir, std::set<int>(mine.begin(), mine.end()), sharded,
                        shard_name + ".json");
    }
    WriteFileAtomic(dir / "config.yaml", yaml);

    if (options.resume)
      spdlog::info("resume: {} of {} units complete, {} to run", mine.size() - todo.size(),
                   mine.size(), todo.size());

    const ExperimentConfig effective = EffectiveConfig(config);
    std::uint64_t total = 0;
    for (int u : todo) total += TrialWork(effective, u);
    {
      Progress progress(config.name, total, options.progress);
      auto tick = [&progress](std::uint64_t n) {
        progress.Add(n);
        ThrowIfInterrupted();
      };
      for (int u : todo) {
        ThrowIfInterrupted();
        const TrialResult result =
            RunTrial(effective, u, std::max(1, options.threads), tick, progress);
        WriteUnit(dir, result, hash);
        meta.j["units_computed"].push_back(u);
        run.units_computed.push_back(u);
        meta.Write(RunStatus::kRunning);
      }
      progress.Finish();
    }
    if (sharded) return;
    // The merge reads the units back from their files, exactly as `tadell
    // merge` does, so every way of running gives the same bytes.
    std::vector<TrialResult> units;
    for (int u = 0; u < n_units; ++u) {
      std::string mismatch;
      std::optional<TrialResult> r = ReadUnit(dir, u, hash, &mismatch);
      // The directory's lock keeps other tadell processes out, so only
      // something else can have removed or changed the unit.
      if (!r)
        throw std::runtime_error(
            "unit " + std::to_string(u) + " of " + options.out_dir +
            " could not be read back after it was written (" +
            (mismatch.empty() ? UnitPath(dir, u).string() + " is missing" : mismatch) +
            "): was the directory changed meanwhile? --resume " + options.out_dir +
            " recomputes it");
      units.push_back(std::move(*r));
    }
    run.summary = WriteResults(dir, effective, units, meta, &run.files);
  });
  run.timings = meta.j.value("timings", json::object());
  run.wall_seconds = meta.j.value("wall_seconds", 0.0);
  run.status = meta.recorded;
  return run;
}

RunSummary MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir,
                     const RunOptions& options) {
  if (dirs.empty()) throw InputError("merge: name at least one run directory");
  auto load = [](const fs::path& d) {
    const fs::path file = d / "config.yaml";
    std::error_code ec;
    if (!fs::exists(file, ec))
      throw InputError(d.string() + " is not a run directory: it has no config.yaml");
    return LoadExperimentConfig(file.string(), {});
  };
  const ExperimentConfig config = load(dirs[0]);
  const std::string hash = ConfigHash(config);
  const std::string yaml = ResolvedYaml(config);
  for (std::size_t i = 1; i < dirs.size(); ++i) {
    const ExperimentConfig other = load(dirs[i]);
    if (ConfigHash(other) == hash) continue;
    std::string keys;
    for (const std::string& k : DifferingKeys(ResolvedYaml(other), yaml, dirs[i], dirs[0]))
      keys += (keys.empty() ? "" : ", ") + k;
    throw InputError(
        dirs[i] + "/config.yaml differs from " + dirs[0] + "/config.yaml (" +
        (keys.empty() ? "hash " + ConfigHash(other) + " vs " + hash : "keys that differ: " + keys) +
        "): units of different configs cannot be merged");
  }
  CheckRunName(config.name);
  const fs::path out = out_dir.empty() ? fs::path(dirs[0]) : fs::path(out_dir);
  OutputDirRequest request;
  request.kind = OutputDirRequest::Kind::kMerge;
  request.force = options.force;
  for (const auto& d : dirs) {
    std::error_code ec;
    request.merge_reads_dir = request.merge_reads_dir || fs::equivalent(d, out, ec);
  }
  // First, so a merge of shards that still run says so rather than that
  // their units are missing; it changes nothing in `out` yet.
  PreparedDir prepared = PrepareOutputDir(out, yaml, hash, request);
  RunSummary run;
  run.out_dir = out.string();
  run.moved_aside = prepared.moved_aside;
  if (prepared.action == DirAction::kComplete) {
    run.status = RunStatus::kCompleted;
    run.unchanged = true;
    run.completed_at = prepared.end_time;
    return run;
  }
  const int n_units = CountUnits(config);
  std::vector<TrialResult> units;
  std::vector<std::string> missing, notes;
  json sources = json::array();
  for (int u = 0; u < n_units; ++u) {
    std::optional<TrialResult> found;
    for (const auto& d : dirs) {
      std::string mismatch;
      found = ReadUnit(d, u, hash, &mismatch);
      if (!mismatch.empty()) notes.push_back(mismatch);
      if (found) {
        sources.push_back(d);
        break;
      }
    }
    if (found)
      units.push_back(std::move(*found));
    else
      missing.push_back(std::to_string(u));
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    std::string msg = "merge: " + std::to_string(missing.size()) + " of " +
                      std::to_string(n_units) + " units are missing (" + list +
                      "); run them with `tadell run CONFIG --resume DIR`"
                      " or the missing --shard";
    for (const auto& n : notes) msg += "\n  " + n;
    // Nothing was written: leave no trace, not even a new empty `out`.
    if (prepared.created) {
      prepared = PreparedDir();
      std::error_code ec;
      fs::remove(out, ec);
    }
    throw InputError(msg);
  }
  Meta meta;
  meta.path = out / "meta.json";
  meta.j = NewMeta(config, options);
  meta.j["merged_from"] = dirs;
  meta.j["unit_sources"] = sources;
  WithMeta(meta, [&] {
    if (prepared.action == DirAction::kContinue) {
      RemoveStaleResults(out);
      RemoveTemporaries(out, {}, /*sharded=*/false, "");
    }
    WriteFileAtomic(out / "config.yaml", yaml);
    run.summary = WriteResults(out, EffectiveConfig(config), units, meta, &run.files);
  });
  run.status = meta.recorded;
  run.wall_seconds = meta.j.value("wall_seconds", 0.0);
  return run;
}

std::string ErrorText(const std::exception& e) {
  if (dynamic_cast<const CheckError*>(&e) == nullptr) return e.what();
  // CheckFailed's "<file>:<line>: check failed: <what>".
  const std::string what = e.what();
  const std::string marker = ": check failed: ";
  const std::size_t at = what.find(marker);
  if (at == std::string::npos) return "internal error: " + what + " (please report)";
  std::string where = what.substr(0, at);
  const std::size_t slash = where.find_last_of('/');
  if (slash != std::string::npos) where = where.substr(slash + 1);
  return "internal error: " + what.substr(at + marker.size()) + " (please report; at " + where +
         ")";
}

}  // namespace tadell
