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
#include "experiment/runtime.h"
#include "experiment/studies.h"
#include "experiment/trial.h"
#include "experiment/units.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The result files a merge writes (besides config.yaml and meta.json);
// stale copies are removed first, so a result directory never mixes runs.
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

// Removes every stale result file it can, then reports the first it could
// not: a failed run then leaves as little of an older run as possible, and
// the error lands in meta.json rather than before it is written.
void RemoveStaleResults(const fs::path& dir, bool with_config = false) {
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
  if (with_config) remove(dir / "config.yaml", false);
  if (first) throw fs::filesystem_error("cannot remove a stale result file", first_path, first);
}

struct Meta {
  json j;
  fs::path path;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  void Write(const std::string& status) {
    j["status"] = status;
    WriteFileAtomic(path, DumpJson(j));
  }
  void Finish(const std::string& status) {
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
  meta.Write("running");
  auto record = [&](const std::string& status, const std::string& what) {
    meta.j["error"] = what;
    try {
      meta.Finish(status);
    } catch (const std::exception& e2) {
      spdlog::error("could not record the {} run in {}: {}", status, meta.path.string(), e2.what());
    }
  };
  try {
    body();
    meta.Finish("completed");
  } catch (const Interrupted& e) {
    record("interrupted", e.what());
    throw;
  } catch (const std::exception& e) {
    record("failed", e.what());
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
  RemoveStaleResults(dir);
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
  TADELL_CHECK_MSG(options.shard_count >= 1 && options.shard_index >= 0 &&
                       options.shard_index < options.shard_count,
                   "--shard I/N needs 0 <= I < N");
  const fs::path dir(options.out_dir);
  fs::create_directories(dir);
  const bool sharded = options.shard_count > 1;
  const std::string hash = ConfigHash(config);
  const int n_units = CountUnits(config);
  std::vector<int> mine;
  for (int u = options.shard_index; u < n_units; u += options.shard_count) mine.push_back(u);

  Meta meta;
  const std::string shard_name =
      std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count);
  if (sharded) {
    fs::create_directories(dir / "shards");
    meta.path = dir / "shards" / (shard_name + ".json");
  } else {
    meta.path = dir / "meta.json";
  }
  meta.j = NewMeta(config, options);
  meta.j["shard"] =
      sharded
          ? json(std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count))
          : json();
  meta.j["resume"] = options.resume;
  meta.j["units_computed"] = json::array();
  meta.j["units_reused"] = json::array();
  RunSummary run;
  run.out_dir = options.out_dir;
  // Written first, so an older run's `completed` never outlives this run.
  WithMeta(meta, [&] {
    // A new run of this directory: no result file of an older run survives,
    // nor (without --resume) any of this process's units.
    // (A fresh whole run also drops the old config.yaml; shards and resumes
    // rewrite the same one.)
    RemoveStaleResults(dir, /*with_config=*/!sharded && !options.resume);
    if (sharded) {
      std::error_code ec;
      fs::remove(dir / "meta.json", ec);
    }
    RemoveTemporaries(dir, std::set<int>(mine.begin(), mine.end()), sharded, shard_name + ".json");
    if (!options.resume) {
      std::error_code ec;
      if (!sharded) {
        fs::remove_all(dir / "units", ec);
      } else {
        for (int u : mine) fs::remove(UnitPath(dir, u), ec);
      }
    }
    WriteFileAtomic(dir / "config.yaml", ResolvedYaml(config));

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
        meta.Write("running");
      }
      progress.Finish();
    }
    if (sharded) return;
    // The merge reads the units back from their files, exactly as `tadell
    // merge` does, so every way of running gives the same bytes.
    std::vector<TrialResult> units;
    for (int u = 0; u < n_units; ++u) {
      std::optional<TrialResult> r = ReadUnit(dir, u, hash);
      TADELL_CHECK_MSG(r.has_value(),
                       "unit " + std::to_string(u) + " vanished from " + dir.string());
      units.push_back(std::move(*r));
    }
    run.summary = WriteResults(dir, effective, units, meta, &run.files);
  });
  run.timings = meta.j.value("timings", json::object());
  run.wall_seconds = meta.j.value("wall_seconds", 0.0);
  run.status = meta.j.value("status", "");
  return run;
}

void MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir,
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
  for (std::size_t i = 1; i < dirs.size(); ++i)
    if (ConfigHash(load(dirs[i])) != hash)
      throw InputError(dirs[i] + "/config.yaml differs from " + dirs[0] +
                       "/config.yaml: units of different configs cannot be merged");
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
    throw InputError(msg);
  }
  const fs::path out = out_dir.empty() ? fs::path(dirs[0]) : fs::path(out_dir);
  fs::create_directories(out);
  Meta meta;
  meta.path = out / "meta.json";
  meta.j = NewMeta(config, options);
  meta.j["merged_from"] = dirs;
  meta.j["unit_sources"] = sources;
  WithMeta(meta, [&] {
    RemoveTemporaries(out, {}, /*sharded=*/false, "");
    WriteFileAtomic(out / "config.yaml", ResolvedYaml(config));
    std::vector<std::string> written;
    WriteResults(out, EffectiveConfig(config), units, meta, &written);
  });
}

}  // namespace tadell
