// The units of a run (docs/results.md, "Units"): a problem family's config
// (runs/family.h) splits its run into independent units (the RL protocol:
// one per trial, drawing its own tasks and schedule from streams that start
// with its index), so any process may compute any subset of them (--shard),
// in any order, and the merge of all of them is exactly the run.
//
// A finished unit is one JSON file, units/trial<r>.json, written atomically
// (temporary file, fsync, rename): it either exists complete or not at all.
// It records its format, the tadell version that wrote it, the hash of the
// resolved config and its unit index, so --resume and merge never mix units
// of different configs, versions or units. Its `result` is the family's
// body of the unit (the RL protocol: the trial's rows of every table, each
// as columns and rows (results/table.h), its models, coherence and timings). Doubles are stored as the shortest text that reads back as the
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

#include "runs/family.h"

namespace tadell {

// The unit file format version; a unit of another format is never reused.
// The file's `format` field is "tadell-unit-<kUnitFormat>". Format 3 added
// that name and `tadell_version`; format 4 the spectral_radius column of
// zero_shot.csv and policies.csv.
inline constexpr int kUnitFormat = 4;

// FNV-1a (64-bit, hex) of a resolved config YAML: equal hashes, same run.
std::string ConfigHash(const std::string& resolved_yaml);
std::string ConfigHash(const RunConfig& config);

std::filesystem::path UnitPath(const std::filesystem::path& dir, int unit);

// The saved models of a unit (its body's `models`, a list of {file, model})
// hold numbers where numbers belong: "" when every scalar is a number, or a
// string or boolean at one of `text_keys`, or null inside `null_keys`;
// else the first one that is not, by its key path ("models[1].model.L[0][2]
// is \"x\", where a number belongs"). The key of a scalar in a list is the
// list's. A family's RunConfig::CheckUnit calls it with its models' keys,
// so that --resume recomputes such a unit and a merge refuses it instead of
// copying the value into models/*.json.
std::string ModelNumbersProblem(const nlohmann::json& models,
                                const std::vector<std::string>& text_keys,
                                const std::vector<std::string>& null_keys);

// Writes the body of unit `unit` atomically.
void WriteUnit(const std::filesystem::path& dir, int unit, const nlohmann::json& body,
               const std::string& config_hash);

// Reads unit `unit` of `dir` if it exists, is complete and belongs to the
// config with `config_hash`; nullopt when absent. The whole file is checked
// first: a JSON object of this format, written by this tadell version, of
// this config, its `unit` equal to `unit` (the index in its file name), and
// a body that `config` accepts (RunConfig::CheckUnit). Any other file (not
// JSON, `[]`, another program's, a unit copied under another name) is not
// returned, never throws, and is reported through `mismatch` (when given)
// as "<path>: <why>".
std::optional<nlohmann::json> ReadUnit(const std::filesystem::path& dir, int unit,
                                       const std::string& config_hash, const RunConfig& config,
                                       std::string* mismatch = nullptr);

}  // namespace tadell
