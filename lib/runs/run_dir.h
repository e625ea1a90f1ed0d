// The output directory of `tadell run` and `tadell merge` (docs/results.md,
// "The results directory"): what it may already hold, the lock that keeps
// two processes from writing one run, and moving an old run aside. Nothing a
// run did not write is ever deleted: a new run starts in a new or empty
// directory; a directory holding a run is continued only for the same
// config (its meta.json's config_hash), and anything else is refused with
// the way to go on, or moved aside (never deleted) with --force.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/dir_lock.h"
#include "core/enum_names.h"

namespace tadell {

// The "status" of a run's meta.json, and of a shard's record
// shards/<I>-of-<N>.json (runner.h): running while it works, then
// completed, interrupted or failed.
enum class RunStatus { kRunning, kCompleted, kInterrupted, kFailed };
template <>
struct EnumNames<RunStatus> {
  static constexpr NameTable<RunStatus, 4> kNames = {{
      {RunStatus::kRunning, "running"},
      {RunStatus::kCompleted, "completed"},
      {RunStatus::kInterrupted, "interrupted"},
      {RunStatus::kFailed, "failed"},
  }};
};

// Checks a config's `name`, which names results/<name>/: not empty, no '/',
// not "." or "..", no control character, at most 255 bytes. Throws
// InputError.
void CheckRunName(const std::string& name);

// Checks a directory argument (`flag` is "--out" or "--resume" for the
// message): not empty, no "." or ".." component, no control character, no
// component over 255 bytes. Throws InputError.
void CheckDirArgument(const std::string& flag, const std::string& path);

// A config (YAML text) flattened into one "key.path: value" line per value,
// in key order, with -0 written 0: two configs of equal values give the same
// text. Throws YAML::Exception if it does not parse.
std::string NormalizedConfig(const std::string& yaml);

// The keys in which two resolved configs (YAML text) differ, as
// "trials (<old_label>: 7, <new_label>: 2)", in key order: both documents
// flattened into dotted key paths ("pg.sigma", "tasks.train"; a list of
// scalars is one value, "[1, 2]"; a missing key is "absent"). Throws
// YAML::Exception if either does not parse.
std::vector<std::string> DifferingKeys(const std::string& old_yaml, const std::string& new_yaml,
                                       const std::string& old_label, const std::string& new_label);

// What a process asks of its output directory.
struct OutputDirRequest {
  enum class Kind { kRun, kShard, kMerge };
  Kind kind = Kind::kRun;
  bool resume = false;  // --resume: continue the run the directory holds
  bool force = false;   // --force: move what the directory holds aside first
  std::string shard;    // "I-of-N" of a shard (kShard)
  // A merge whose run directories include the output directory: --force
  // would move its own units away.
  bool merge_reads_dir = false;
  // The files the run reads (config, data): --force refuses a directory
  // holding one (RefuseForceOn).
  std::vector<std::string> inputs;
};

// --force moves the directory `dir` (named `d` in messages) aside: refused
// for the working directory or one of its ancestors, a directory holding
// .git (a checkout), and one holding any of `inputs` (the run's own config
// or data, which a later --resume needs). Throws InputError; moves nothing.
void RefuseForceOn(const std::filesystem::path& dir, const std::string& d,
                   const std::vector<std::string>& inputs);

// What the process then does in the directory.
enum class DirAction {
  kFresh,     // new or empty (or its contents were moved aside): nothing to remove
  kContinue,  // holds a run of this config to go on with: --resume, a merge,
              // another shard of a shared directory
  kComplete,  // holds this config's completed run: nothing to run or write
};

struct PreparedDir {
  DirAction action = DirAction::kFresh;
  std::string moved_aside;  // where --force moved the old contents, or ""
  std::string end_time;     // kComplete: when the completed run (or shard) finished
  bool created = false;     // the directory did not exist and was created
  DirLock lock;             // DIR/.tadell.lock: exclusive for a run or merge, shared for a shard
  DirLock shard_lock;       // DIR/shards/I-of-N.lock of a shard
};

// Applies the rules above to `dir` for the config whose resolved YAML is
// `yaml` (hash `hash`): creates it when missing (not with --resume), takes
// its locks, and returns what to do. Throws InputError naming the
// directory, what it holds (the keys that differ, for another config) and
// how to go on, before anything in the directory is changed.
PreparedDir PrepareOutputDir(const std::filesystem::path& dir, const std::string& yaml,
                             const std::string& hash, const OutputDirRequest& request);

// "DIR.old-<UTC time>" (with "-2", "-3", ... if taken): where --force moves DIR.
std::filesystem::path AsidePath(const std::filesystem::path& dir);

// Renames DIR (a trailing separator ignored; a symbolic link is moved as
// the link) to AsidePath(DIR) and returns it; throws std::runtime_error.
std::filesystem::path MoveAside(const std::filesystem::path& dir);

}  // namespace tadell
