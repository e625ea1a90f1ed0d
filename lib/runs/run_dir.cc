#include "runs/run_dir.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <utility>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "config/loader.h"
#include "core/check.h"
#include "core/files.h"
#include "core/host.h"
#include "core/text.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr std::size_t kMaxNameBytes = 255;  // NAME_MAX of Linux file systems
constexpr const char* kLockFile = ".tadell.lock";

// Flattens a YAML node into "a.b.c" -> scalar text; a sequence of scalars is
// one value "[x, y]", other sequences are indexed ("a[0].b").
void FlattenYaml(const YAML::Node& node, const std::string& key,
                 std::map<std::string, std::string>* out, bool unsigned_zero = false) {
  // -0 and 0 are one value (a sweep of tadell.mu=0,-0 is one config twice).
  const auto text = [unsigned_zero](const YAML::Node& n) {
    const std::string& v = n.Scalar();
    return unsigned_zero && (v == "-0" || v == "-0.0" || v == "-.0") ? std::string("0") : v;
  };
  switch (node.Type()) {
    case YAML::NodeType::Map:
      for (const auto& kv : node) {
        const std::string k = kv.first.as<std::string>();
        FlattenYaml(kv.second, key.empty() ? k : key + "." + k, out, unsigned_zero);
      }
      if (node.size() == 0) (*out)[key] = "{}";
      break;
    case YAML::NodeType::Sequence: {
      bool scalars = true;
      for (const auto& e : node) scalars = scalars && (e.IsScalar() || e.IsNull());
      if (scalars) {
        std::string v = "[";
        for (std::size_t i = 0; i < node.size(); ++i)
          v += (i ? ", " : "") + (node[i].IsNull() ? std::string("null") : text(node[i]));
        (*out)[key] = v + "]";
      } else {
        for (std::size_t i = 0; i < node.size(); ++i)
          FlattenYaml(node[i], key + "[" + std::to_string(i) + "]", out, unsigned_zero);
      }
      break;
    }
    case YAML::NodeType::Scalar:
      (*out)[key] = text(node);
      break;
    default:
      (*out)[key] = "null";
  }
}

// What a directory holds, as far as the rules care.
struct DirContents {
  std::vector<std::string> entries;  // all but tadell's lock file and slurm/
  bool has_meta = false;
  json meta;                                  // null if meta.json does not parse
  std::map<std::string, json> shard_records;  // "0-of-2" -> shards/0-of-2.json (null if unreadable)
  bool has_config = false;
  bool has_units = false;
  std::string config_yaml;

  bool empty() const { return entries.empty(); }
  // meta.json, a shard's record, or config.yaml beside units/ (a unit
  // records its config's hash): files only tadell writes.
  bool holds_run() const { return has_meta || !shard_records.empty() || (has_config && has_units); }
  std::string status() const {
    return meta.is_object() && meta.value("status", json()).is_string()
               ? meta["status"].get<std::string>()
               : std::string();
  }
};

json ReadJsonOrNull(const fs::path& path) {
  try {
    return json::parse(ReadFile(path));
  } catch (const std::exception&) {
    return json();
  }
}

DirContents InspectDir(const fs::path& dir) {
  DirContents c;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    // The lock file, and slurm/ (scripts/slurm/submit.sh writes its batch
    // scripts there before the shards start), are not a run's contents.
    if (name == kLockFile || (name == "slurm" && e.is_directory(ec))) continue;
    c.entries.push_back(name);
  }
  if (ec) throw std::runtime_error("cannot list " + dir.string() + ": " + ec.message());
  c.has_meta = fs::exists(dir / "meta.json", ec);
  if (c.has_meta) c.meta = ReadJsonOrNull(dir / "meta.json");
  c.has_units = fs::is_directory(dir / "units", ec);
  c.has_config = fs::is_regular_file(dir / "config.yaml", ec);
  if (c.has_config) {
    try {
      c.config_yaml = ReadFile(dir / "config.yaml");
    } catch (const std::exception&) {
      c.has_config = false;
    }
  }
  if (fs::is_directory(dir / "shards", ec))
    for (const auto& e : fs::directory_iterator(dir / "shards", ec)) {
      const std::string name = e.path().filename().string();
      const std::string suffix = ".json";
      if (name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        c.shard_records[name.substr(0, name.size() - suffix.size())] = ReadJsonOrNull(e.path());
    }
  // shards/ without a record yet is a shard starting beside us: it takes its
  // lock (shards/I-of-N.lock) after its own check and writes its record
  // next, so a second shard that looks in between must not take the
  // directory for someone else's (the slurm array test hit that window
  // under ASan). A plain run still cannot enter: the starting shard holds
  // the directory's lock shared.
  if (c.shard_records.empty())
    c.entries.erase(std::remove(c.entries.begin(), c.entries.end(), "shards"), c.entries.end());
  return c;
}

// Whether the run `c` holds is of the config with `hash` / `yaml`: every
// hash recorded (meta.json, shard records) is `hash`, or, if none can be
// read, config.yaml is `yaml`.
bool SameConfig(const DirContents& c, const std::string& yaml, const std::string& hash) {
  std::set<std::string> hashes;
  auto add = [&](const json& record) {
    if (record.is_object() && record.value("config_hash", json()).is_string())
      hashes.insert(record["config_hash"].get<std::string>());
  };
  add(c.meta);
  for (const auto& [_, record] : c.shard_records) add(record);
  if (!hashes.empty()) return hashes.size() == 1 && *hashes.begin() == hash;
  return c.has_config && c.config_yaml == yaml;
}

// "keys that differ: trials (DIR: 7, this run: 2), seed (DIR: 1, this run: 8)".
std::string ConfigDifference(const DirContents& c, const std::string& yaml,
                             const std::string& dir) {
  if (!c.has_config) return "its config.yaml is missing, so the keys that differ are unknown";
  std::vector<std::string> keys;
  try {
    keys = DifferingKeys(c.config_yaml, yaml, dir, "this run");
  } catch (const std::exception& e) {
    return std::string("its config.yaml does not parse (") + e.what() +
           "), so the keys that differ are unknown";
  }
  if (keys.empty()) return "its config hash differs, though no key does";
  constexpr std::size_t kShown = 8;
  std::string out = "keys that differ: ";
  for (std::size_t i = 0; i < keys.size() && i < kShown; ++i) out += (i ? ", " : "") + keys[i];
  if (keys.size() > kShown) out += " and " + std::to_string(keys.size() - kShown) + " more";
  return out;
}

// Renames `dir` to AsidePath(dir); returns the new name.
// The directory without a trailing separator, so that "out/" moves aside to
// "out.old-...", not "out/.old-...".
fs::path Normalized(const fs::path& dir) {
  fs::path p = dir.lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

}  // namespace

void CheckRunName(const std::string& name) {
  if (const std::string why = config::RunNameProblem(name); !why.empty())
    throw InputError("name '" + PrintableCut(name) + "' " + why +
                     " (it names the results directory results/<name>/)");
}

void CheckDirArgument(const std::string& flag, const std::string& path) {
  auto bad = [&](const std::string& why) {
    throw InputError(flag + " '" + Printable(path) + "': " + why);
  };
  if (path.empty()) bad("is empty");
  if (HasControlCharacter(path)) bad("contains a control character");
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string part = path.substr(start, end - start);
    if (part == "." || part == "..")
      bad("'" + part + "' components are not allowed; name the directory without them");
    if (part.size() > kMaxNameBytes)
      bad("a component is " + std::to_string(part.size()) + " bytes long, more than " +
          std::to_string(kMaxNameBytes));
    start = end + 1;
  }
}

std::string NormalizedConfig(const std::string& yaml) {
  std::map<std::string, std::string> flat;
  FlattenYaml(YAML::Load(yaml), "", &flat, /*unsigned_zero=*/true);
  std::string out;
  for (const auto& [k, v] : flat) out += k + ": " + v + "\n";
  return out;
}

std::vector<std::string> DifferingKeys(const std::string& old_yaml, const std::string& new_yaml,
                                       const std::string& old_label, const std::string& new_label) {
  std::map<std::string, std::string> a, b;
  FlattenYaml(YAML::Load(old_yaml), "", &a);
  FlattenYaml(YAML::Load(new_yaml), "", &b);
  std::set<std::string> keys;
  for (const auto& [k, _] : a) keys.insert(k);
  for (const auto& [k, _] : b) keys.insert(k);
  std::vector<std::string> out;
  for (const std::string& k : keys) {
    const auto ia = a.find(k), ib = b.find(k);
    const std::string va = ia == a.end() ? "absent" : ia->second;
    const std::string vb = ib == b.end() ? "absent" : ib->second;
    if (va != vb)
      out.push_back(k + " (" + old_label + ": " + va + ", " + new_label + ": " + vb + ")");
  }
  return out;
}

fs::path MoveAside(const fs::path& dir_arg) {
  const fs::path dir = Normalized(dir_arg);
  const fs::path aside = AsidePath(dir);
  if (::rename(dir.c_str(), aside.c_str()) != 0)
    throw std::runtime_error("cannot move " + dir.string() + " aside to " + aside.string() + ": " +
                             std::strerror(errno));
  return aside;
}

fs::path AsidePath(const fs::path& dir) {
  const fs::path d = Normalized(dir);
  const std::string base =
      d.string() + ".old-" + UtcTime(std::chrono::system_clock::now(), "%Y%m%dT%H%M%SZ");
  fs::path aside = base;
  std::error_code ec;
  for (int i = 2; fs::exists(fs::symlink_status(aside, ec)); ++i)
    aside = base + "-" + std::to_string(i);
  return aside;
}

namespace {

// The directory of `request`: refused when it cannot hold a run, created
// when missing (not with --resume).
bool OpenOutputDir(const fs::path& dir, const std::string& d, const OutputDirRequest& request) {
  if (request.resume && request.force)
    throw InputError("--resume and --force exclude each other: --resume continues the run in " + d +
                     ", --force moves it aside and starts over");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(d + " exists and is not a directory");
  if (fs::exists(st)) return false;
  if (request.resume)
    throw InputError("--resume " + d + ": no such directory, so there is no run to resume");
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + d + ": " + ec.message());
  return true;
}

// --force: the directory's contents moved aside, the lock taken on the new
// empty directory.
void MoveContentsAside(const fs::path& dir, const std::string& d, const OutputDirRequest& request,
                       PreparedDir& p) {
  if (request.merge_reads_dir)
    throw InputError("merge --force: " + d +
                     " is also one of the directories merged from; give another --out");
  const fs::path aside = MoveAside(dir);
  // The lock file moved with the directory (removed there if it is ours).
  p.lock.Moved(aside / kLockFile);
  p.lock = DirLock();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + d + ": " + ec.message());
  p.lock = DirLock::Take(dir / kLockFile, request.kind != OutputDirRequest::Kind::kShard, d);
  p.moved_aside = aside.string();
  spdlog::info("--force: moved the old contents of {} aside to {}", d, p.moved_aside);
}

// Refuses a directory that holds no run, or a run of another config.
void RefuseOtherContents(const DirContents& c, const std::string& yaml, const std::string& hash,
                         const std::string& d, const OutputDirRequest& request,
                         const std::string& force_hint) {
  if (!c.holds_run()) {
    if (request.resume)
      throw InputError("--resume " + d +
                       ": it holds no tadell run (no meta.json), nothing to resume");
    throw InputError(d +
                     " is not empty and holds no tadell run (no meta.json): use another --out, or "
                     "--force to move its contents aside to " +
                     d + ".old-<UTC time> (nothing is deleted)");
  }
  if (!SameConfig(c, yaml, hash))
    throw InputError(d + " holds a run of another config (" + ConfigDifference(c, yaml, d) + "): " +
                     (request.resume ? "--resume is not possible; use another --out, or "
                                       "--force instead of --resume to move the old run aside "
                                       "to " +
                                           d + ".old-<UTC time> (nothing is deleted)"
                                     : "use another --out, or " + force_hint));
}

// What a directory holding this config's run says to a process.
struct RunState {
  std::string status;  // as recorded, for the messages
  std::optional<RunStatus> state;
  std::string what;  // the status in words
};

RunState StateOf(const DirContents& c) {
  RunState r;
  r.status = c.status();
  r.state = ParseEnum<RunStatus>(r.status);
  // `running` in a directory whose lock nobody held: the process was killed.
  r.what = r.state == RunStatus::kRunning ? "running, but no process holds it: it was killed"
           : !r.status.empty()            ? r.status
           : c.has_meta                   ? std::string("unknown: meta.json does not parse")
                                          : std::string("no meta.json");
  return r;
}

// A shard's action in a directory holding this config's run or shards.
DirAction ShardAction(const DirContents& c, const RunState& run, const std::string& d,
                      const OutputDirRequest& request, const std::string& force_hint,
                      std::string* end_time) {
  if (request.resume) return DirAction::kContinue;
  const auto mine = c.shard_records.find(request.shard);
  if (mine != c.shard_records.end()) {
    const std::string s = mine->second.is_object() && mine->second.value("status", json()).is_string()
                              ? mine->second["status"].get<std::string>()
                              : "unreadable";
    const std::optional<RunStatus> shard_state = ParseEnum<RunStatus>(s);
    if (shard_state == RunStatus::kCompleted) {
      if (mine->second.value("end_time", json()).is_string())
        *end_time = mine->second["end_time"].get<std::string>();
      return DirAction::kComplete;
    }
    throw InputError("shard " + request.shard + " of " + d + " is unfinished (status " +
                     (shard_state == RunStatus::kRunning
                          ? "running, but no process holds it: it was killed"
                          : s) +
                     "): continue it with --resume " + d + ", or " + force_hint);
  }
  if (run.state == RunStatus::kCompleted) return DirAction::kComplete;
  if (c.has_meta)
    throw InputError(d + " holds an unfinished run of this config (status " + run.what +
                     "): continue this shard of it with --resume " + d + ", or " + force_hint);
  // Another shard's directory: this shard adds its units.
  return DirAction::kContinue;
}

// The action of `request` in a directory holding this config's run.
DirAction ActionOnRun(const DirContents& c, const std::string& d, const OutputDirRequest& request,
                      const std::string& force_hint, std::string* end_time) {
  using Kind = OutputDirRequest::Kind;
  const RunState run = StateOf(c);
  if (run.state == RunStatus::kCompleted && c.meta.value("end_time", json()).is_string())
    *end_time = c.meta["end_time"].get<std::string>();
  switch (request.kind) {
    case Kind::kMerge:
      if (run.state == RunStatus::kCompleted) return DirAction::kComplete;
      // A run that `tadell run` started and did not finish (killed,
      // interrupted, failed) is the resume's, not the merge's: a merge would
      // overwrite its meta.json and leave its units beside the merged ones.
      if (c.has_meta && !c.meta.contains("merged_from"))
        throw InputError(d + " holds an unfinished run of this config (status " + run.what +
                         "), which is not the merge's to finish: continue it with `tadell run "
                         "CONFIG --resume " +
                         d + "`, merge into another --out, or " + force_hint);
      // A merge writes only what the units say: merging again is continuing.
      return DirAction::kContinue;
    case Kind::kRun:
      if (request.resume) return DirAction::kContinue;
      if (run.state == RunStatus::kCompleted) return DirAction::kComplete;
      if (!c.has_meta)
        throw InputError(d + " holds shards of this config that were never merged: `tadell merge " +
                         d + "` merges them, --resume " + d +
                         " computes what is missing and merges, or " + force_hint);
      throw InputError(d + " holds an unfinished run of this config (status " + run.what +
                       "): continue it with --resume " + d + ", or " + force_hint);
    case Kind::kShard:
      return ShardAction(c, run, d, request, force_hint, end_time);
  }
  return DirAction::kContinue;
}

// The directory holds this config's completed run, and `request` (a run or
// a merge, neither --resume nor --force) would write nothing there.
bool CompletedWithoutLock(const fs::path& dir, const std::string& yaml, const std::string& hash,
                          const OutputDirRequest& request, std::string* end_time) {
  if (request.resume || request.force || request.kind == OutputDirRequest::Kind::kShard)
    return false;
  const DirContents c = InspectDir(dir);
  if (!c.holds_run() || !SameConfig(c, yaml, hash) || StateOf(c).state != RunStatus::kCompleted)
    return false;
  if (c.meta.value("end_time", json()).is_string()) *end_time = c.meta["end_time"].get<std::string>();
  return true;
}

}  // namespace

PreparedDir PrepareOutputDir(const fs::path& dir_arg, const std::string& yaml,
                             const std::string& hash, const OutputDirRequest& request) {
  const fs::path dir = Normalized(dir_arg);
  const std::string d = dir_arg.string();
  const bool shard = request.kind == OutputDirRequest::Kind::kShard;
  PreparedDir p;
  p.created = OpenOutputDir(dir, d, request);
  if (request.force && !p.created) RefuseForceOn(dir, d, request.inputs);
  // Runs and merges own the directory; shards share it (each owns its own
  // record, below). Moving it aside needs it whole.
  try {
    p.lock = DirLock::Take(dir / kLockFile, !shard || request.force, d);
  } catch (const InputError&) {
    throw;  // another process holds it
  } catch (const std::runtime_error&) {
    // No lock file can be made (a read-only filesystem): a completed run of
    // this config is still reported complete, as nothing would be written.
    if (!CompletedWithoutLock(dir, yaml, hash, request, &p.end_time)) throw;
    p.action = DirAction::kComplete;
    return p;
  }
  const DirContents c = InspectDir(dir);
  const std::string force_hint =
      "--force to move the old run aside to " + d + ".old-<UTC time> (nothing is deleted)";

  auto go = [&](DirAction action) {
    p.action = action;
    if (action == DirAction::kComplete) return std::move(p);
    p.lock.Used();
    if (shard) {
      std::error_code ec;
      fs::create_directories(dir / "shards", ec);
      if (ec)
        throw std::runtime_error("cannot create " + (dir / "shards").string() + ": " +
                                 ec.message());
      p.shard_lock = DirLock::Take(dir / "shards" / (request.shard + ".lock"), true,
                                   "shard " + request.shard + " of " + d);
      p.shard_lock.Used();
    }
    return std::move(p);
  };

  if (c.empty()) {
    if (request.resume)
      throw InputError("--resume " + d + ": the directory is empty, no run to resume");
    return go(DirAction::kFresh);
  }
  if (request.force) {
    MoveContentsAside(dir, d, request, p);
    return go(DirAction::kFresh);
  }
  RefuseOtherContents(c, yaml, hash, d, request, force_hint);
  return go(ActionOnRun(c, d, request, force_hint, &p.end_time));
}

}  // namespace tadell
