#include "experiment/sweep.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "config/loader.h"
#include "core/check.h"
#include "core/files.h"
#include "core/format.h"
#include "core/version.h"
#include "experiment/run_dir.h"
#include "experiment/runner.h"
#include "experiment/units.h"
#include "learners/learner.h"

namespace tadell {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSweepFormat = "tadell-sweep-1";
constexpr const char* kSweepLock = ".tadell.lock";
constexpr std::size_t kMaxLabel = 200;  // bytes; a file name may have 255

std::string Trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// Splits `text` at `sep` where it stands outside brackets, braces and
// quotes; `found` says whether it did anywhere.
std::vector<std::string> SplitTopLevel(const std::string& text, char sep, bool* found) {
  std::vector<std::string> parts(1);
  std::vector<char> open;
  char quote = 0;
  *found = false;
  for (char c : text) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '[' || c == '{' || c == '(') {
      open.push_back(c);
    } else if (c == ']' || c == '}' || c == ')') {
      const char want = c == ']' ? '[' : c == '}' ? '{' : '(';
      if (open.empty() || open.back() != want)
        throw InputError("'" + text + "': unbalanced '" + std::string(1, c) + "'");
      open.pop_back();
    } else if (c == sep && open.empty()) {
      *found = true;
      parts.emplace_back();
      continue;
    }
    parts.back() += c;
  }
  if (quote) throw InputError("'" + text + "': unclosed quote");
  if (!open.empty()) throw InputError("'" + text + "': unclosed '" + std::string(1, open.back()) + "'");
  return parts;
}

// The keys of `key1,key2`: dotted names of letters, digits and '_'.
std::vector<std::string> ParseKeys(const std::string& text, const std::string& where) {
  bool several = false;
  std::vector<std::string> keys = SplitTopLevel(text, ',', &several);
  std::set<std::string> seen;
  for (std::string& key : keys) {
    key = Trim(key);
    bool ok = !key.empty() && key.front() != '.' && key.back() != '.' &&
              key.find("..") == std::string::npos;
    for (char c : key)
      ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.');
    if (!ok)
      throw InputError(where + ": '" + key +
                       "' is not a config key (dotted names such as pg.sigma; several keys set "
                       "together are written key1,key2=...)");
    if (!seen.insert(key).second) throw InputError(where + ": the key '" + key + "' is repeated");
  }
  return keys;
}

// A tied axis is named by its keys' common last part ("k" of tadell.k and
// pg_ella.k), else by its keys joined with '+'.
std::string AxisName(const std::vector<std::string>& keys) {
  if (keys.size() == 1) return keys[0];
  auto last = [](const std::string& k) { return k.substr(k.find_last_of('.') + 1); };
  const std::string common = last(keys[0]);
  bool same = true;
  for (const auto& k : keys) same = same && last(k) == common;
  if (same) return common;
  std::string name;
  for (const auto& k : keys) name += (name.empty() ? "" : "+") + k;
  return name;
}

// A value as part of a directory name: letters, digits and ._+- kept,
// brackets, braces and quotes dropped, anything else '_'.
std::string LabelValue(const std::string& value) {
  std::string out;
  for (char c : value) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '.' || c == '_' || c == '+' || c == '-')
      out += c;
    else if (c == '[' || c == ']' || c == '{' || c == '}' || c == '\'' || c == '"')
      continue;
    else if (out.empty() || out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  while (!out.empty() && out.front() == '_') out.erase(out.begin());
  return out.empty() ? "_" : out;
}

std::string OverrideKey(const std::string& override_text) {
  return override_text.substr(0, override_text.find('='));
}

// `a` is `b` or a mapping above it (pg and pg.sigma).
bool Covers(const std::string& a, const std::string& b) {
  return a == b || (b.size() > a.size() && b.compare(0, a.size(), a) == 0 && b[a.size()] == '.');
}

std::string Fixed4(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.4f", v);
  return buf;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

double AsNumberOrNaN(const json& j) {
  return j.is_number() ? j.get<double>() : std::numeric_limits<double>::quiet_NaN();
}

const json* Find(const json& j, const std::vector<std::string>& path) {
  const json* cur = &j;
  for (const auto& key : path) {
    if (!cur->is_object() || !cur->contains(key)) return nullptr;
    cur = &(*cur)[key];
  }
  return cur;
}

json PlanJson(const SweepPlan& plan, const std::vector<ExperimentConfig>& configs, SweepKind kind,
              const std::string& config_file) {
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
                           {"config_hash", ConfigHash(configs[i])},
                           {"units", CountUnits(configs[i])}});
  }
  return j;
}

// The kind of a plan JSON; nullopt when it names none or an unknown one.
std::optional<SweepKind> KindOf(const json& plan) {
  return plan.is_object() ? ParseEnum<SweepKind>(plan.value("kind", "")) : std::nullopt;
}

// The points of a plan JSON as (label, config hash), for comparing sweeps.
std::vector<std::pair<std::string, std::string>> PointIds(const json& plan) {
  std::vector<std::pair<std::string, std::string>> ids;
  if (!plan.is_object() || !plan.contains("points") || !plan["points"].is_array()) return ids;
  for (const auto& p : plan["points"])
    if (p.is_object())
      ids.emplace_back(p.value("label", std::string()), p.value("config_hash", std::string()));
  return ids;
}

// What differs between two sweeps' points, for the refusal.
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

// What a point's directory holds.
enum class PointState { kAbsent, kComplete, kUnfinished, kOther };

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

std::string List(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size() && i < 6; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > 6) out += ", and " + std::to_string(items.size() - 6) + " more";
  return out;
}

// The sweep directory, locked: created when missing, or holding this plan's
// sweep, or moved aside with --force; anything else is refused before a
// file is written. Writes sweep.json and base.yaml when it starts afresh.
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
      const fs::path aside = AsidePath(dir);
      fs::rename(dir, aside);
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

// One row per completed point.
SweepRow MakeRow(const SweepPoint& p, const fs::path& dir, const json& summary,
                 const ExperimentConfig& config) {
  SweepRow row;
  row.point = p;
  row.dir = dir.string();
  row.summary = summary;
  row.numbers = HeadlineNumbers(summary, config);
  return row;
}

void WriteSweepCsv(const fs::path& dir, const SweepResult& result) {
  WriteFileAtomic(dir / "sweep.csv", SweepCsv(result));
}

}  // namespace

std::vector<std::string> SplitSweepValues(const std::string& text) {
  if (Trim(text).empty()) return {text};
  bool bars = false, commas = false;
  std::vector<std::string> values = SplitTopLevel(text, '|', &bars);
  if (!bars) values = SplitTopLevel(text, ',', &commas);
  for (std::string& v : values) {
    v = Trim(v);
    if (v.empty())
      throw InputError("'" + text + "': an empty value (values are separated by ',' or '|')");
  }
  return values;
}

SweepAxis ParseSweepArgument(const std::string& text) {
  const std::string where = "sweep argument '" + text + "'";
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(where + ": must look like key=value or key=v1,v2,...");
  SweepAxis axis;
  axis.keys = ParseKeys(text.substr(0, eq), where);
  try {
    axis.values = SplitSweepValues(text.substr(eq + 1));
  } catch (const InputError& e) {
    throw InputError(where + ": " + e.what());
  }
  if (std::set<std::string>(axis.values.begin(), axis.values.end()).size() != axis.values.size())
    throw InputError(where + ": a value is repeated");
  axis.name = AxisName(axis.keys);
  return axis;
}

std::vector<SweepAxis> ReadSweepFile(const std::string& file) {
  const YAML::Node root = config::LoadStrictYamlFile(file);
  auto where = [&file](const YAML::Mark& m) {
    return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
  };
  if (!root.IsMap() || root.size() == 0)
    throw InputError(file + ": a grid file is a mapping of config keys to lists of values, e.g. "
                            "'pg.sigma: [0.1, 0.5]'");
  std::vector<SweepAxis> axes;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: the iterator's pair is a temporary
    const YAML::Node value = it->second;
    const std::string at = where(key.Mark());
    SweepAxis axis;
    if (key.Scalar() == "variants") {
      if (!value.IsMap() || value.size() == 0)
        throw InputError(at + ": 'variants' must map names to mappings of key: value, e.g. "
                              "'variants: {literal: {descriptor.constant: 0}, shipped: {}}'");
      axis.name = "variant";
      std::set<std::string> all_keys;
      for (auto v = value.begin(); v != value.end(); ++v) {
        const YAML::Node name = v->first;
        const YAML::Node sets = v->second;
        const std::string vat = where(name.Mark());
        const std::string label = LabelValue(name.Scalar());
        if (!name.IsScalar() || label != name.Scalar())
          throw InputError(vat + ": a variant's name is letters, digits and ._+- (got '" +
                           name.Scalar() + "')");
        if (!sets.IsMap() && !sets.IsNull())
          throw InputError(vat + ": variant '" + name.Scalar() +
                           "' must be a mapping of key: value ({} for none)");
        std::vector<std::string> overrides;
        if (sets.IsMap())
          for (auto kv = sets.begin(); kv != sets.end(); ++kv) {
            const YAML::Node k = kv->first;
            const YAML::Node val = kv->second;
            for (const std::string& one : ParseKeys(k.Scalar(), where(k.Mark()))) {
              YAML::Emitter out;
              out << YAML::Flow << val;
              overrides.push_back(one + "=" + out.c_str());
              all_keys.insert(one);
            }
          }
        axis.values.push_back(name.Scalar());
        axis.variant_overrides.push_back(std::move(overrides));
      }
      axis.keys.assign(all_keys.begin(), all_keys.end());
      if (axis.keys.empty()) axis.keys.push_back("variant");  // none sets anything
      axes.push_back(std::move(axis));
      continue;
    }
    axis.keys = ParseKeys(key.Scalar(), at);
    if (!value.IsSequence() || value.size() == 0)
      throw InputError(at + ": '" + key.Scalar() +
                       "' must be a non-empty list of the values to try, e.g. [0.1, 0.5] (one "
                       "fixed value is a list of one; a list value is a list of lists)");
    for (std::size_t i = 0; i < value.size(); ++i) {
      YAML::Emitter out;
      out << YAML::Flow << value[i];
      axis.values.push_back(out.c_str());
    }
    if (std::set<std::string>(axis.values.begin(), axis.values.end()).size() !=
        axis.values.size())
      throw InputError(at + ": '" + key.Scalar() + "' repeats a value");
    axis.name = AxisName(axis.keys);
    axes.push_back(std::move(axis));
  }
  return axes;
}

SweepPlan MakeSweepPlan(std::vector<std::string> fixed, const std::vector<SweepAxis>& axes,
                        bool keep_single_axes) {
  SweepPlan plan;
  plan.fixed = std::move(fixed);
  for (const SweepAxis& a : axes) {
    if (a.values.empty() || a.keys.empty()) throw InputError("the axis " + a.name + " is empty");
    if (a.values.size() == 1 && !keep_single_axes) {
      if (!a.variant_overrides.empty())
        for (const auto& o : a.variant_overrides[0]) plan.fixed.push_back(o);
      else
        for (const auto& k : a.keys) plan.fixed.push_back(k + "=" + a.values[0]);
    } else {
      plan.axes.push_back(a);
    }
  }
  // An axis key may be set by no other axis or fixed override: which one
  // won would depend on their order.
  std::vector<std::pair<std::string, std::string>> keys;  // key, who sets it
  for (const auto& a : plan.axes)
    for (const auto& k : a.keys) keys.emplace_back(k, "the axis " + a.name);
  std::set<std::string> names;
  for (const auto& a : plan.axes)
    if (!names.insert(a.name).second)
      throw InputError("two axes are named '" + a.name + "'; give one of them its keys in another way");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    for (std::size_t j = i + 1; j < keys.size(); ++j)
      if (Covers(keys[i].first, keys[j].first) || Covers(keys[j].first, keys[i].first))
        throw InputError("'" + keys[i].first + "' and '" + keys[j].first + "' are both swept (" +
                         keys[i].second + ", " + keys[j].second + ")");
    for (const auto& f : plan.fixed) {
      const std::string fk = OverrideKey(f);
      if (Covers(fk, keys[i].first) || Covers(keys[i].first, fk))
        throw InputError("'" + keys[i].first + "' is swept (" + keys[i].second +
                         ") and also set by '" + f + "'");
    }
  }
  std::size_t n = 1;
  for (const auto& a : plan.axes) {
    if (n > 100000 / a.values.size())
      throw InputError("the sweep has over 100000 points; split it into several sweeps");
    n *= a.values.size();
  }
  std::set<std::string> labels;
  bool clash = false;
  for (std::size_t i = 0; i < n; ++i) {
    SweepPoint p;
    p.index = i;
    p.overrides = plan.fixed;
    // Mixed radix, the last axis fastest (itertools.product order).
    std::vector<std::size_t> at(plan.axes.size());
    std::size_t rest = i;
    for (std::size_t a = plan.axes.size(); a-- > 0;) {
      at[a] = rest % plan.axes[a].values.size();
      rest /= plan.axes[a].values.size();
    }
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      const std::string& v = plan.axes[a].values[at[a]];
      p.values.push_back(v);
      if (!plan.axes[a].variant_overrides.empty())
        for (const auto& o : plan.axes[a].variant_overrides[at[a]]) p.overrides.push_back(o);
      else
        for (const auto& k : plan.axes[a].keys) p.overrides.push_back(k + "=" + v);
      p.label += (a ? "," : "") + plan.axes[a].name + "=" + LabelValue(v);
    }
    if (p.label.empty()) p.label = "config";
    clash = clash || p.label.size() > kMaxLabel || !labels.insert(p.label).second;
    plan.points.push_back(std::move(p));
  }
  // Labels that two values share once made directory-safe, or too long: the
  // point's number first keeps them apart.
  if (clash) {
    const int width = static_cast<int>(std::to_string(n - 1).size());
    for (SweepPoint& p : plan.points) {
      char prefix[32];
      std::snprintf(prefix, sizeof(prefix), "p%0*zu-", width, p.index);
      p.label = prefix + p.label.substr(0, kMaxLabel - 32);
    }
  }
  return plan;
}

SweepPlan PlanFromArguments(const std::vector<std::string>& args, const std::string& grid_file) {
  std::vector<std::string> fixed;
  std::vector<SweepAxis> axes;
  for (const std::string& a : args) {
    SweepAxis axis = ParseSweepArgument(a);
    if (axis.values.size() == 1 && axis.keys.size() == 1)
      fixed.push_back(a);  // as typed, like any override
    else
      axes.push_back(std::move(axis));
  }
  if (!grid_file.empty())
    for (auto& axis : ReadSweepFile(grid_file)) axes.push_back(std::move(axis));
  return MakeSweepPlan(std::move(fixed), axes);
}

std::vector<ExperimentConfig> LoadPointConfigs(const std::string& config_file,
                                               const SweepPlan& plan) {
  std::vector<ExperimentConfig> configs;
  for (const SweepPoint& p : plan.points) {
    try {
      configs.push_back(LoadExperimentConfig(config_file, p.overrides));
    } catch (const InputError& e) {
      throw InputError("sweep point " + p.label + ": " + e.what());
    }
    CheckRunName(configs.back().name);
  }
  return configs;
}

std::vector<std::pair<std::string, double>> HeadlineNumbers(const json& summary,
                                                            const ExperimentConfig& config) {
  std::vector<std::pair<std::string, double>> out;
  auto curve = [&](const std::string& phase, const std::string& m) -> const json* {
    const json* c = Find(summary, {"phases", phase, m, "curve", "mean"});
    return c && c->is_array() && !c->empty() ? c : nullptr;
  };
  for (const std::string& m : config.methods) {
    if (!Methods().Get(m).learning_curve) continue;
    const json* c = curve("learning", m);
    if (!c) continue;
    double sum = 0;
    for (const auto& v : *c) sum += AsNumberOrNaN(v);
    out.emplace_back(m + "_learning", sum / static_cast<double>(c->size()));
    out.emplace_back(m + "_final", AsNumberOrNaN(c->back()));
  }
  for (const std::string& m : config.methods) {
    if (!Methods().Get(m).zero_shot) continue;
    if (const json* z = Find(summary, {"zero_shot", m, "reward", "mean"}))
      out.emplace_back(m + "_zero_shot", AsNumberOrNaN(*z));
    if (const json* c = curve("warm_start", m)) {
      double sum = 0;
      for (const auto& v : *c) sum += AsNumberOrNaN(v);
      out.emplace_back(m + "_warm_start", sum / static_cast<double>(c->size()));
    }
  }
  return out;
}

namespace {

// The headline names of all rows, in order of first appearance (a sweep
// over `methods` gives points different columns).
std::vector<std::string> NumberNames(const SweepResult& r) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const auto& row : r.rows)
    for (const auto& [name, v] : row.numbers)
      if (seen.insert(name).second) names.push_back(name);
  return names;
}

double NumberOf(const SweepRow& row, const std::string& name) {
  for (const auto& [n, v] : row.numbers)
    if (n == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

bool HasNumber(const SweepRow& row, const std::string& name) {
  return std::any_of(row.numbers.begin(), row.numbers.end(),
                     [&](const auto& nv) { return nv.first == name; });
}

}  // namespace

std::string SweepCsv(const SweepResult& result) {
  const std::vector<std::string> names = NumberNames(result);
  std::string out = "point,label";
  // (Appended piece by piece: GCC 12 warns of a bogus memcpy bound for
  // "," + CsvField(...).)
  for (const auto& a : result.plan.axes) {
    out += ',';
    out += CsvField(a.name);
  }
  for (const auto& n : names) {
    out += ',';
    out += n;
  }
  out += "\n";
  for (const SweepRow& row : result.rows) {
    out += std::to_string(row.point.index);
    out += ',';
    out += CsvField(row.point.label);
    for (const auto& v : row.point.values) {
      out += ',';
      out += CsvField(v);
    }
    for (const auto& n : names) {
      out += ",";
      if (HasNumber(row, n)) AppendDouble(out, NumberOf(row, n));
    }
    out += "\n";
  }
  return out;
}

std::string SweepTable(const SweepResult& result) {
  // The text table shows the learning curves' means and the zero-shot
  // rewards; sweep.csv has every headline number.
  std::vector<std::string> names;
  for (const auto& n : NumberNames(result)) {
    const bool shown = (n.size() > 9 && n.compare(n.size() - 9, 9, "_learning") == 0) ||
                       (n.size() > 10 && n.compare(n.size() - 10, 10, "_zero_shot") == 0);
    if (shown) names.push_back(n);
  }
  std::vector<std::vector<std::string>> table;
  std::vector<std::string> header = {"point"};
  for (const auto& a : result.plan.axes) header.push_back(a.name);
  for (const auto& n : names) header.push_back(n);
  table.push_back(header);
  for (const SweepRow& row : result.rows) {
    std::vector<std::string> line = {std::to_string(row.point.index)};
    for (const auto& v : row.point.values) line.push_back(v);
    for (const auto& n : names) line.push_back(HasNumber(row, n) ? Fixed4(NumberOf(row, n)) : "-");
    table.push_back(line);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& line : table)
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  std::string out;
  for (const auto& line : table) {
    for (std::size_t c = 0; c < line.size(); ++c)
      out += (c ? "  " : "") + std::string(width[c] - line[c].size(), ' ') + line[c];
    out += "\n";
  }
  out += "\n" + std::to_string(result.rows.size()) +
         " points; per-step rewards, means over tasks and trials (_learning: over iterations "
         "0..N). Every headline number: " +
         (fs::path(result.out_dir) / "sweep.csv").string() + "; one run: tadell report " +
         (fs::path(result.out_dir) / "points" / "<label>").string() + "\n";
  return out;
}

int CountSweepUnits(const std::vector<ExperimentConfig>& configs) {
  int n = 0;
  for (const auto& c : configs) n += CountUnits(c);
  return n;
}

SweepResult RunSweep(const std::string& config_file, const SweepPlan& plan,
                     const RunOptions& options, SweepKind kind) {
  if (plan.points.empty()) throw InputError("the sweep has no points");
  SweepResult result;
  result.out_dir = options.out_dir;
  result.kind = kind;
  result.plan = plan;
  result.configs = LoadPointConfigs(config_file, plan);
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
          InspectPoint(PointDir(dir, plan.points[i]), ConfigHash(result.configs[i]));
      if (s == PointState::kOther) other.push_back(plan.points[i].label);
      if (s == PointState::kUnfinished && !options.resume && !sharded)
        unfinished.push_back(plan.points[i].label);
    }
    if (!other.empty())
      throw InputError(options.out_dir + ": the directories of points " + List(other) +
                       " hold something other than their run: use another --out, or --force "
                       "to move the sweep aside");
    if (!unfinished.empty())
      throw InputError(options.out_dir + ": points " + List(unfinished) +
                       " hold unfinished runs: continue the sweep with --resume " +
                       options.out_dir + " (shards that finished: tadell merge " +
                       options.out_dir + "), or --force to move it aside and start over");
  }

  int offset = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < plan.points.size(); ++i) {
    const SweepPoint& p = plan.points[i];
    const ExperimentConfig& config = result.configs[i];
    const int n_units = CountUnits(config);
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
    const RunSummary run = RunExperiment(config, o);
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

SweepResult MergeSweep(const std::string& dir_arg, const RunOptions& options) {
  const fs::path dir(dir_arg);
  const StoredSweep stored = ReadStoredSweep(dir_arg);
  SweepResult result;
  result.out_dir = dir_arg;
  result.kind = stored.kind;
  result.plan = stored.plan;
  result.configs = LoadPointConfigs(stored.config_file, stored.plan);
  const json plan = json::parse(ReadFile(dir / "sweep.json"));
  const auto ids = PointIds(plan);
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i].second != ConfigHash(result.configs[i]))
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
    for (int u = 0; u < CountUnits(result.configs[i]); ++u)
      if (!fs::exists(UnitPath(pdir, u), ec)) units.push_back(std::to_string(u));
    if (!units.empty()) missing.push_back(p.label + " (units " + List(units) + ")");
  }
  if (!missing.empty())
    throw InputError("merge: " + std::to_string(missing.size()) + " of " +
                     std::to_string(stored.plan.points.size()) + " points of the sweep " +
                     dir_arg + " lack units: " + List(missing) +
                     "; run them with the missing --shard, or tadell sweep --resume " + dir_arg);
  for (std::size_t i = 0; i < stored.plan.points.size(); ++i) {
    const SweepPoint& p = stored.plan.points[i];
    const fs::path pdir = PointDir(dir, p);
    json summary;
    if (states[i] == PointState::kComplete) {
      summary = json::parse(ReadFile(pdir / "summary.json"));
    } else {
      RunOptions o = options;
      o.force = false;
      summary = MergeRuns({pdir.string()}, "", o).summary;
    }
    result.rows.push_back(MakeRow(p, pdir, summary, result.configs[i]));
  }
  result.complete = true;
  WriteSweepCsv(dir, result);
  return result;
}

}  // namespace tadell
