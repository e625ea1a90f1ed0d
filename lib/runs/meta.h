// meta.json of a run directory (docs/results.md, "meta.json"): who ran what,
// where, with which version, and how it ended. Its `status` says `running`
// while a process works in the directory, then `completed`, `interrupted`
// (SIGINT/SIGTERM) or `failed` with the error.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "runs/family.h"
#include "runs/run_dir.h"

namespace tadell {

struct RunOptions;  // runs/runner.h

// meta.json being written: the object and its file.
struct Meta {
  nlohmann::json j;
  std::filesystem::path path;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  RunStatus recorded = RunStatus::kRunning;  // the status last written

  // Writes `status`, in place if a temporary file cannot be written (a full
  // disk), so the status is recorded whenever the disk allows.
  void Write(RunStatus status);
  // Records the end time and wall seconds, then writes `status`.
  void Finish(RunStatus status);
};

// The fields every meta.json starts with: version, revision, build, host,
// command line, the config's name, seed and hash, the number of units, the
// start time, and null end_time, wall_seconds and error.
nlohmann::json NewMeta(const RunConfig& config, const RunOptions& options);

// Writes `running`, runs `body`, then records `completed`, or `interrupted`
// or `failed` with the error (rethrown).
void WithMeta(Meta& meta, const std::function<void()>& body);

}  // namespace tadell
