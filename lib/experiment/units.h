// The units of a run (docs/results.md, "Units"): one unit per trial. A trial
// draws its own tasks and schedule and runs every method and experiment on
// them, from streams that start with its index, so units are independent:
// any process may compute any subset of them (--shard), in any order, and
// the merge of all of them is exactly the run.
//
// A finished unit is one JSON file, units/trial<r>.json, written atomically
// (temporary file, fsync, rename): it either exists complete or not at all.
// It records the hash of the resolved config, so --resume and merge never
// mix units of different configs. Doubles are stored as the shortest text
// that reads back as the same double (NaN and infinities as strings), so the
// merged files are byte-identical to an unsharded run's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/config.h"
#include "experiment/protocol.h"
#include "experiment/results.h"
#include "experiment/runtime.h"

namespace tadell {

// One (phase, method) curve set of one trial: values[task][iteration].
struct TrialCurves {
  std::string phase;
  std::string method;
  std::vector<std::vector<double>> values;
};

// A row of studies.csv (appendix studies, SPEC section 5, step 8): the
// zero-shot reward of `method` on a test task in one variant of a study.
struct StudyRow {
  std::string study;    // feature_subsets | train_tasks
  std::string variant;  // e.g. "m+k" or "20"
  std::string method;
  int trial = 0;
  int task = 0;
  double reward = 0;
  double jumpstart = 0;
};

// A row of policies.csv (Figure 7): one learned policy.
struct PolicyRow {
  int trial = 0;
  std::string split;   // train | test
  int task = 0;
  std::string method;  // alpha (PG after the sessions), a learner, or lqr
  std::vector<double> theta;
};

// Everything one trial computes.
struct TrialResult {
  int trial = 0;
  TrialTasks tasks;
  std::vector<Presentation> stream;
  std::vector<TrialCurves> curves;     // learning sets, then warm-start sets
  std::vector<ZeroShotRow> zero_shot;  // method-major, then task
  std::vector<RuntimeRow> runtime;
  std::vector<StudyRow> studies;
  std::vector<PolicyRow> policies;
  nlohmann::json coherence = nlohmann::json::object();  // method -> this trial's M(L), M(D), M(K)
  std::vector<std::pair<std::string, nlohmann::json>> models;  // file name -> model
  nlohmann::json timings = nlohmann::json::object();           // seconds per stage
};

// The unit file format version; a unit of another version is never reused.
inline constexpr int kUnitFormat = 1;

// FNV-1a (64-bit, hex) of the resolved config YAML: equal hashes, same run.
std::string ConfigHash(const ExperimentConfig& config);

nlohmann::json TrialResultToJson(const TrialResult& result);
TrialResult TrialResultFromJson(const nlohmann::json& j);

std::filesystem::path UnitPath(const std::filesystem::path& dir, int unit);

// Writes a unit atomically.
void WriteUnit(const std::filesystem::path& dir, const TrialResult& result,
               const std::string& config_hash);

// Reads unit `unit` of `dir` if it exists, is complete and belongs to the
// config with `config_hash`; nullopt when absent. A unit of another config
// or format is reported through `mismatch` (when given) and not returned.
std::optional<TrialResult> ReadUnit(const std::filesystem::path& dir, int unit,
                                    const std::string& config_hash,
                                    std::string* mismatch = nullptr);

}  // namespace tadell
