#include "runs/sweep.h"

#include <chrono>
#include <filesystem>
#include <map>

#include <spdlog/spdlog.h>

#include "core/check.h"
#include "core/files.h"
#include "core/text.h"
#include "runs/run_dir.h"
#include "runs/runner.h"
#include "runs/units.h"

namespace tadell {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// One row per completed point.
SweepRow MakeRow(const SweepPoint& p, const fs::path& dir, const json& summary,
                 const RunConfig& config) {
  SweepRow row;
  row.point = p;
  row.dir = dir.string();
  row.summary = summary;
  row.numbers = config.HeadlineNumbers(summary);
  return row;
}

void WriteSweepCsv(const fs::path& dir, const SweepResult& result) {
  WriteFileAtomic(dir / "sweep.csv", SweepCsv(result));
}

}  // namespace

std::vector<std::shared_ptr<const RunConfig>> LoadPointConfigs(const std::string& config_file,
                                                               const SweepPlan& plan,
                                                               const ConfigLoader& load) {
  std::vector<std::shared_ptr<const RunConfig>> configs;
  for (const SweepPoint& p : plan.points) {
    try {
      configs.push_back(load(config_file, p.overrides));
    } catch (const InputError& e) {
      throw InputError("sweep point " + p.label + ": " + e.what());
    }
    CheckRunName(configs.back()->Name());
  }
  // Two points of one config (e.g. pg.sigma=0.1,1e-1: different texts, one
  // value; tadell.mu=0,-0; a column range and its columns) would be one run
  // twice under two labels: compared after parsing and normalising.
  std::map<std::string, std::size_t> seen;  // normalised config -> first point
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const auto [it, added] = seen.emplace(NormalizedConfig(configs[i]->CanonicalYaml()), i);
    if (!added)
      throw InputError("sweep points " + plan.points[it->second].label + " and " +
                       plan.points[i].label + " are the same config (hash " +
                       ConfigHash(*configs[it->second]) +
                       "): their values differ only as text; give each value once");
  }
  return configs;
}

int CountSweepUnits(const std::vector<std::shared_ptr<const RunConfig>>& configs) {
  int n = 0;
  for (const auto& c : configs) n += c->CountUnits();
  return n;
}

SweepResult RunSweep(const std::string& config_file, const SweepPlan& plan,
                     const RunOptions& options, const ConfigLoader& load, SweepKind kind) {
  if (plan.points.empty()) throw InputError("the sweep has no points");
  SweepResult result;
  result.out_dir = options.out_dir;
  result.kind = kind;
  result.plan = plan;
  result.configs = LoadPointConfigs(config_file, plan, load);
  const fs::path dir(options.out_dir);
  const bool sharded = options.shard_count > 1;
  const json plan_json = PlanJson(plan, result.configs, kind, config_file);

  // The directory first: it is this plan's sweep from here on (or new).
  DirLock lock = PrepareSweepDir(dir, plan_json, config_file, options);
  // A point's directory that holds something else, or an unfinished run
  // without --resume, stops the sweep before any point runs.
  {
    std::vector<std::string> other, unfinished;
    for (std::size_t i = 0; i < plan.points.size(); ++i) {
      const PointState s =
          InspectPoint(PointDir(dir, plan.points[i]), ConfigHash(*result.configs[i]));
      if (s == PointState::kOther) other.push_back(plan.points[i].label);
      if (s == PointState::kUnfinished && !options.resume && !sharded)
        unfinished.push_back(plan.points[i].label);
    }
    if (!other.empty())
      throw InputError(options.out_dir + ": the directories of points " + JoinList(other) +
                       " hold something other than their run: use another --out, or --force "
                       "to move the sweep aside");
    if (!unfinished.empty())
      throw InputError(options.out_dir + ": points " + JoinList(unfinished) +
                       " hold unfinished runs: continue the sweep with --resume " +
                       options.out_dir + " (shards that finished: tadell merge " +
                       options.out_dir + "), or --force to move it aside and start over");
  }

  int offset = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const SweepPoint& p = plan.points[i];
    const RunConfig& config = *result.configs[i];
    const int n_units = config.CountUnits();
    RunOptions o = options;
    o.out_dir = PointDir(dir, p).string();
    o.unit_offset = offset;
    o.force = false;  // the whole sweep was moved aside, if at all
    offset += n_units;
    bool any = !sharded;
    for (int u = 0; u < n_units && !any; ++u)
      any = (o.unit_offset + u) % options.shard_count == options.shard_index;
    if (!any) continue;  // this shard has none of the point's units
    const PointState state = InspectPoint(o.out_dir, ConfigHash(config));
    o.resume = options.resume && state != PointState::kAbsent && state != PointState::kComplete;
    spdlog::info("point {}/{} {}", i + 1, plan.points.size(), p.label);
    const RunSummary run = Run(config, o);
    result.units_computed += static_cast<int>(run.units_computed.size());
    if (!sharded) result.rows.push_back(MakeRow(p, o.out_dir, run.summary, config));
  }
  if (sharded) return result;
  result.complete = true;
  WriteSweepCsv(dir, result);
  spdlog::info("sweep of {} points done in {:.1f} s: {}", plan.points.size(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
               (dir / "sweep.csv").string());
  return result;
}

SweepResult MergeSweep(const std::string& dir_arg, const RunOptions& options,
                       const ConfigLoader& load) {
  const fs::path dir(dir_arg);
  const StoredSweep stored = ReadStoredSweep(dir_arg);
  SweepResult result;
  result.out_dir = dir_arg;
  result.kind = stored.kind;
  result.plan = stored.plan;
  result.configs = LoadPointConfigs(stored.config_file, stored.plan, load);
  const json plan = json::parse(ReadFile(dir / "sweep.json"));
  const auto ids = PointIds(plan);
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i].second != ConfigHash(*result.configs[i]))
      throw InputError(dir_arg + "/base.yaml no longer gives point " + ids[i].first +
                       "'s config (another tadell version?); rerun the sweep with this version");
  DirLock lock = DirLock::Take(dir / kSweepLock, true, dir_arg);
  lock.Used();
  // Every point has all its units, or nothing is merged.
  std::vector<std::string> missing;
  std::vector<PointState> states;
  for (std::size_t i = 0; i < stored.plan.points.size(); ++i) {
    const SweepPoint& p = stored.plan.points[i];
    const fs::path pdir = PointDir(dir, p);
    states.push_back(InspectPoint(pdir, ids[i].second));
    if (states.back() == PointState::kComplete) continue;
    std::vector<std::string> units;
    std::error_code ec;
    for (int u = 0; u < result.configs[i]->CountUnits(); ++u)
      if (!fs::exists(UnitPath(pdir, u), ec)) units.push_back(std::to_string(u));
    if (!units.empty()) missing.push_back(p.label + " (units " + JoinList(units) + ")");
  }
  if (!missing.empty())
    throw InputError("merge: " + std::to_string(missing.size()) + " of " +
                     std::to_string(stored.plan.points.size()) + " points of the sweep " +
                     dir_arg + " lack units: " + JoinList(missing) +
                     "; run them with the missing --shard, or tadell sweep --resume " + dir_arg);
  // Every point's merge checked whole (its units read, its directory's
  // rules) before any point is written.
  RunOptions check = options;
  check.force = false;
  for (std::size_t i = 0; i < stored.plan.points.size(); ++i) {
    if (states[i] == PointState::kComplete) continue;
    const std::string pdir = PointDir(dir, stored.plan.points[i]).string();
    try {
      CheckMerge({pdir}, "", check, load);
    } catch (const InputError& e) {
      throw InputError("merge: point " + stored.plan.points[i].label + " of the sweep " + dir_arg +
                       " cannot be merged, so no point was: " + e.what());
    }
  }
  for (std::size_t i = 0; i < stored.plan.points.size(); ++i) {
    const SweepPoint& p = stored.plan.points[i];
    const fs::path pdir = PointDir(dir, p);
    json summary;
    if (states[i] == PointState::kComplete) {
      summary = json::parse(ReadFile(pdir / "summary.json"));
    } else {
      RunOptions o = options;
      o.force = false;
      summary = MergeRuns({pdir.string()}, "", o, load).summary;
    }
    result.rows.push_back(MakeRow(p, pdir, summary, *result.configs[i]));
  }
  result.complete = true;
  WriteSweepCsv(dir, result);
  return result;
}

}  // namespace tadell
