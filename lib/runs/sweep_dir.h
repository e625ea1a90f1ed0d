// The state of a sweep directory (docs/configuration.md, "Sweeps"):
//   sweep.json       the plan: fixed overrides, axes, and each point's label,
//                    overrides, config hash and number of units
//   base.yaml        the config file the sweep was started from, verbatim
//   points/<label>/  the run directory of each point (docs/results.md)
//   sweep.csv        one row per point (runs/sweep_table.h)
// and what each point's directory holds.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/dir_lock.h"
#include "runs/family.h"
#include "runs/sweep_plan.h"

namespace tadell {

struct RunOptions;  // runs/runner.h

inline constexpr const char* kSweepFormat = "tadell-sweep-1";
inline constexpr const char* kSweepLock = ".tadell.lock";

// sweep.json of `plan` with the points' configs (their hashes and units).
// No command line or time: every shard writes the same plan.
nlohmann::json PlanJson(const SweepPlan& plan,
                        const std::vector<std::shared_ptr<const RunConfig>>& configs,
                        SweepKind kind, const std::string& config_file);

// The points of a plan JSON as (label, config hash), for comparing sweeps.
std::vector<std::pair<std::string, std::string>> PointIds(const nlohmann::json& plan);

// What differs between two sweeps' points, for the refusal.
std::string PlanDifference(const nlohmann::json& old_plan, const nlohmann::json& new_plan);

// What a point's directory holds: nothing, this config's completed run, an
// unfinished run of it, or something else.
enum class PointState { kAbsent, kComplete, kUnfinished, kOther };
PointState InspectPoint(const std::filesystem::path& dir, const std::string& hash);

// DIR/points/<label>/.
std::filesystem::path PointDir(const std::filesystem::path& dir, const SweepPoint& p);

// The sweep directory, locked: created when missing, or holding this plan's
// sweep, or moved aside with --force; anything else is refused before a
// file is written. Writes sweep.json and base.yaml when it starts afresh.
DirLock PrepareSweepDir(const std::filesystem::path& dir, const nlohmann::json& plan,
                        const std::string& config_file, const RunOptions& options);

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

}  // namespace tadell
