#include "runs/sweep_dir.h"

#include <map>
#include <optional>

#include <spdlog/spdlog.h>

#include "core/check.h"
#include "core/files.h"
#include "core/text.h"
#include "core/version.h"
#include "runs/run_dir.h"
#include "runs/runner.h"
#include "runs/units.h"

namespace tadell {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The kind of a plan JSON; nullopt when it names none or an unknown one.
std::optional<SweepKind> KindOf(const json& plan) {
  return plan.is_object() ? ParseEnum<SweepKind>(plan.value("kind", "")) : std::nullopt;
}

}  // namespace

json PlanJson(const SweepPlan& plan, const std::vector<std::shared_ptr<const RunConfig>>& configs,
              SweepKind kind, const std::string& config_file) {
  json j;
  j["format"] = kSweepFormat;
  j["kind"] = ToString(kind);
  j["tadell_version"] = Version();
  // No command line or time: every shard writes the same plan (meta.json of
  // each point records how it was run).
  j["config"] = config_file;
  j["fixed"] = plan.fixed;
  j["axes"] = json::array();
  for (const auto& a : plan.axes)
  {
    json axis = {{"name", a.name}, {"keys", a.keys}, {"values", a.values}};
    if (!a.variant_overrides.empty()) axis["variant_overrides"] = a.variant_overrides;
    j["axes"].push_back(axis);
  }
  j["points"] = json::array();
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const SweepPoint& p = plan.points[i];
    j["points"].push_back({{"index", p.index},
                           {"label", p.label},
                           {"overrides", p.overrides},
                           {"config_hash", ConfigHash(*configs[i])},
                           {"units", configs[i]->CountUnits()}});
  }
  return j;
}

std::vector<std::pair<std::string, std::string>> PointIds(const json& plan) {
  std::vector<std::pair<std::string, std::string>> ids;
  if (!plan.is_object() || !plan.contains("points") || !plan["points"].is_array()) return ids;
  for (const auto& p : plan["points"])
    if (p.is_object())
      ids.emplace_back(p.value("label", std::string()), p.value("config_hash", std::string()));
  return ids;
}

std::string PlanDifference(const json& old_plan, const json& new_plan) {
  const auto a = PointIds(old_plan), b = PointIds(new_plan);
  std::map<std::string, std::string> old_hash(a.begin(), a.end()), new_hash(b.begin(), b.end());
  std::vector<std::string> notes;
  for (const auto& [label, hash] : b) {
    const auto it = old_hash.find(label);
    if (it == old_hash.end())
      notes.push_back("point " + label + " is new");
    else if (it->second != hash)
      notes.push_back("point " + label + " has another config");
  }
  for (const auto& [label, hash] : a)
    if (!new_hash.count(label)) notes.push_back("point " + label + " is not in this sweep");
  if (notes.empty() && KindOf(old_plan) != KindOf(new_plan))
    notes.push_back("it was made by `tadell " + old_plan.value("kind", std::string("?")) + "`");
  if (notes.empty()) notes.push_back("the order of its points differs");
  std::string out;
  for (std::size_t i = 0; i < notes.size() && i < 4; ++i) out += (i ? "; " : "") + notes[i];
  if (notes.size() > 4) out += "; and " + std::to_string(notes.size() - 4) + " more";
  return out;
}

PointState InspectPoint(const fs::path& dir, const std::string& hash) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return fs::exists(dir, ec) ? PointState::kOther : PointState::kAbsent;
  bool empty = true;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename() != kSweepLock) empty = false;
  if (empty) return PointState::kAbsent;
  if (fs::exists(dir / "meta.json", ec)) {
    json meta;
    try {
      meta = json::parse(ReadFile(dir / "meta.json"));
    } catch (const std::exception&) {
      return PointState::kUnfinished;
    }
    if (meta.value("config_hash", std::string()) != hash) return PointState::kOther;
    return ParseEnum<RunStatus>(meta.value("status", std::string())) == RunStatus::kCompleted
               ? PointState::kComplete
               : PointState::kUnfinished;
  }
  if (fs::exists(dir / "units", ec) || fs::exists(dir / "shards", ec) ||
      fs::exists(dir / "config.yaml", ec))
    return PointState::kUnfinished;
  return PointState::kOther;
}

fs::path PointDir(const fs::path& dir, const SweepPoint& p) { return dir / "points" / p.label; }


DirLock PrepareSweepDir(const fs::path& dir, const json& plan, const std::string& config_file,
                        const RunOptions& options) {
  const std::string d = dir.string();
  const bool sharded = options.shard_count > 1;
  if (options.resume && options.force)
    throw InputError("--resume and --force exclude each other: --resume continues the sweep in " +
                     d + ", --force moves it aside and starts over");
  if (options.force && sharded)
    throw InputError("--force with --shard: each shard would move the others' work aside; move "
                     "the old sweep aside once (or choose a new --out) before the shards start");
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(d + " exists and is not a directory");
  if (!fs::exists(st)) {
    if (options.resume)
      throw InputError("--resume " + d + ": no such directory, so there is no sweep to resume");
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create " + d + ": " + ec.message());
  }
  DirLock lock = DirLock::Take(dir / kSweepLock, !sharded, d);
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    // The lock, a temporary file of a shard starting beside us, and
    // scripts/slurm/submit.sh's batch scripts are not a sweep's contents.
    if (name == kSweepLock || name.find(".tmp.") != std::string::npos || name == "slurm") continue;
    entries.push_back(name);
  }
  bool fresh = entries.empty();
  if (!fresh) {
    json old;
    const bool has_plan = fs::exists(dir / "sweep.json", ec);
    if (has_plan) {
      try {
        old = json::parse(ReadFile(dir / "sweep.json"));
      } catch (const std::exception& e) {
        old = json();
      }
    }
    const bool same = has_plan && old.is_object() && old.value("format", "") == kSweepFormat &&
                      KindOf(old) == KindOf(plan) && PointIds(old) == PointIds(plan);
    if (options.force) {
      std::vector<std::string> inputs = options.inputs;
      inputs.push_back(config_file);
      RefuseForceOn(dir, d, inputs);
      const fs::path aside = MoveAside(dir);
      lock.Moved(aside / kSweepLock);
      lock.Used();
      lock = DirLock();
      fs::create_directories(dir, ec);
      if (ec) throw std::runtime_error("cannot create " + d + ": " + ec.message());
      lock = DirLock::Take(dir / kSweepLock, true, d);
      spdlog::info("--force: moved the old contents of {} aside to {}", d, aside.string());
      fresh = true;
    } else if (!same) {
      const std::string hint = "use another --out, or --force to move it aside to " + d +
                               ".old-<UTC time> (nothing is deleted)";
      if (!has_plan)
        throw InputError(d + " is not empty and holds no sweep (no sweep.json): " + hint);
      if (!old.is_object() || old.value("format", "") != kSweepFormat)
        throw InputError(d + "/sweep.json cannot be read as a tadell sweep: " + hint);
      throw InputError(d + " holds another sweep (" + PlanDifference(old, plan) + "): " + hint);
    }
  } else if (options.resume) {
    throw InputError("--resume " + d + ": the directory is empty, no sweep to resume");
  }
  lock.Used();
  if (fresh) {
    WriteFileAtomic(dir / "sweep.json", plan.dump(2) + "\n");
    WriteFileAtomic(dir / "base.yaml", ReadFile(config_file));
  }
  return lock;
}

bool IsSweepDir(const std::string& dir) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(dir) / "sweep.json", ec);
}

StoredSweep ReadStoredSweep(const std::string& dir) {
  const fs::path d(dir);
  json j;
  try {
    j = json::parse(ReadFile(d / "sweep.json"));
  } catch (const json::exception& e) {
    throw InputError((d / "sweep.json").string() + " does not parse: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kSweepFormat)
    throw InputError((d / "sweep.json").string() + " is not a tadell sweep (format " +
                     std::string(kSweepFormat) + ")");
  StoredSweep s;
  s.config_file = (d / "base.yaml").string();
  const std::string kind = j.value("kind", std::string("sweep"));
  const std::optional<SweepKind> parsed_kind = ParseEnum<SweepKind>(kind);
  if (!parsed_kind)
    throw InputError((d / "sweep.json").string() + ": unknown kind '" + kind +
                     "' (a sweep or a tune)");
  s.kind = *parsed_kind;
  std::vector<SweepAxis> axes;
  try {
    for (const auto& a : j.at("axes")) {
      SweepAxis axis{a.at("name").get<std::string>(),
                     a.at("keys").get<std::vector<std::string>>(),
                     a.at("values").get<std::vector<std::string>>(),
                     {}};
      if (a.contains("variant_overrides"))
        axis.variant_overrides =
            a.at("variant_overrides").get<std::vector<std::vector<std::string>>>();
      axes.push_back(std::move(axis));
    }
    s.plan = MakeSweepPlan(j.at("fixed").get<std::vector<std::string>>(), axes,
                           /*keep_single_axes=*/true);
  } catch (const json::exception& e) {
    throw InputError((d / "sweep.json").string() + " is incomplete: " + e.what());
  }
  std::vector<std::string> labels;
  for (const auto& p : s.plan.points) labels.push_back(p.label);
  std::vector<std::string> stored;
  for (const auto& [label, hash] : PointIds(j)) stored.push_back(label);
  if (labels != stored)
    throw InputError((d / "sweep.json").string() +
                     ": its points do not follow from its axes (was it edited?)");
  return s;
}

}  // namespace tadell
