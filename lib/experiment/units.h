// The units of a run (docs/results.md, "Units"): one unit per trial. A trial
// draws its own tasks and schedule and runs every method and experiment on
// them, from streams that start with its index, so units are independent:
// any process may compute any subset of them (--shard), in any order, and
// the merge of all of them is exactly the run.
//
// A finished unit is one JSON file, units/trial<r>.json, written atomically
// (temporary file, fsync, rename): it either exists complete or not at all.
// It records its format, the tadell version that wrote it, the hash of the
// resolved config and its unit index, so --resume and merge never mix units
// of different configs, versions or trials. It holds the trial's rows of every table
// (rows.h: each table as columns and rows), its models, coherence and
// timings. Doubles are stored as the shortest text that reads back as the
// same double (core/json_number.h), so the merged files are byte-identical
// to an unsharded run's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/config.h"
#include "experiment/trial.h"

namespace tadell {

// The unit file format version; a unit of another format is never reused.
// The file's `format` field is "tadell-unit-<kUnitFormat>". Format 3 added
// that name and `tadell_version`; format 4 the spectral_radius column of
// zero_shot.csv and policies.csv.
inline constexpr int kUnitFormat = 4;

// FNV-1a (64-bit, hex) of the resolved config YAML: equal hashes, same run.
std::string ConfigHash(const ExperimentConfig& config);

nlohmann::json TrialResultToJson(const TrialResult& result);
TrialResult TrialResultFromJson(const nlohmann::json& j);

std::filesystem::path UnitPath(const std::filesystem::path& dir, int unit);

// Writes a unit atomically.
void WriteUnit(const std::filesystem::path& dir, const TrialResult& result,
               const std::string& config_hash);

// Reads unit `unit` of `dir` if it exists, is complete and belongs to the
// config with `config_hash`; nullopt when absent. The whole file is checked
// first: a JSON object of this format, written by this tadell version, of
// this config, its `unit` and its result's trial equal to `unit` (the index
// in its file name). Any other file (not JSON, `[]`, another program's, a
// unit copied under another name) is not returned, never throws, and is
// reported through `mismatch` (when given) as "<path>: <why>".
std::optional<TrialResult> ReadUnit(const std::filesystem::path& dir, int unit,
                                    const std::string& config_hash,
                                    std::string* mismatch = nullptr);

}  // namespace tadell
