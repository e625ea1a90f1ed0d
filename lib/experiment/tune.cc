#include "experiment/tune.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "core/check.h"
#include "core/files.h"
#include "core/format.h"
#include "experiment/config.h"
#include "experiment/runner.h"
#include "learners/learner.h"

namespace tadell {

namespace fs = std::filesystem;

DictionaryOptions* TunedOptions(MethodOptions& options, const std::string& method) {
  if (!Methods().Contains(method)) return nullptr;
  const MethodInfo& info = Methods().Get(method);
  return info.tunable() ? info.tuned_options(options) : nullptr;
}

const DictionaryOptions* TunedOptions(const MethodOptions& options, const std::string& method) {
  return TunedOptions(const_cast<MethodOptions&>(options), method);
}

namespace {

template <class T>
bool HasRepeats(const std::vector<T>& v) {
  return std::set<T>(v.begin(), v.end()).size() != v.size();
}

constexpr double kNoNumber = std::numeric_limits<double>::quiet_NaN();

}  // namespace

bool TuneOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  for (double v : k)
    if (v != std::floor(v) || v > std::numeric_limits<int>::max())
      return fail("'tune.k' entries must be whole numbers, got " + FormatDouble(v));
  if (HasRepeats(k)) return fail("'tune.k' repeats a value");
  if (HasRepeats(mu)) return fail("'tune.mu' repeats a value");
  if (HasRepeats(lambda)) return fail("'tune.lambda' repeats a value");
  if (methods.empty()) return fail("'tune.methods' must name at least one method");
  if (HasRepeats(methods)) return fail("'tune.methods' repeats a method");
  return true;
}

namespace {

// The part of the config that `tadell tune` sets itself: no axis may.
bool TuneSets(const std::string& key) {
  for (const char* k : {"tune", "tuning", "experiments", "trials"}) {
    const std::string t = k;
    if (key == t || key.rfind(t + ".", 0) == 0) return true;
  }
  return false;
}

}  // namespace

SweepPlan TunePlan(const std::string& config_file, const std::vector<std::string>& args,
                   const std::string& grid_file) {
  const SweepPlan user = PlanFromArguments(args, grid_file);
  const ExperimentConfig config = LoadExperimentConfig(config_file, user.fixed);
  const TuneOptions& tune = config.tune;
  std::string error;
  if (!tune.IsValid(&error)) throw InputError(error);
  if (config.tasks.tune < 2)
    throw InputError("'tadell tune' needs at least 2 tuning tasks ('tasks.tune'), got " +
                     std::to_string(config.tasks.tune));
  for (const SweepAxis& a : user.axes)
    for (const std::string& k : a.keys)
      if (TuneSets(k))
        throw InputError("'" + k + "' cannot be swept by tadell tune, which sets it itself (" +
                         "docs/tuning.md); the grid of k, mu, lambda is tune.k, tune.mu, "
                         "tune.lambda");
  const bool pg = tune.score == TuneScoreKind::kPg;
  if (pg && !(tune.k.empty() && tune.mu.empty() && tune.lambda.empty()))
    throw InputError(
        "tune.score pg scores single-task PG, which has no k, mu, lambda: set 'tune.k=[]' "
        "'tune.mu=[]' 'tune.lambda=[]' and sweep the base learner's keys (e.g. "
        "pg.sigma=0.1,0.5)");
  // SPEC 5, step 9: on the tuning tasks only (EffectiveConfig splits them).
  std::vector<std::string> fixed = user.fixed;
  fixed.push_back("tuning=true");
  if (pg) {
    fixed.push_back("experiments=[learning]");
    fixed.push_back("methods=[pg]");
  } else {
    fixed.push_back("experiments=[learning, zero_shot, warm_start]");
  }
  if (tune.trials > 0) fixed.push_back("trials=" + std::to_string(tune.trials));
  std::vector<SweepAxis> axes;
  auto add = [&](const char* name, const std::vector<double>& values, bool whole) {
    if (values.empty()) return;
    SweepAxis a;
    a.name = name;
    for (const std::string& m : tune.methods) a.keys.push_back(m + "." + name);
    for (double v : values)
      a.values.push_back(whole ? std::to_string(static_cast<int>(v)) : FormatDouble(v));
    axes.push_back(std::move(a));
  };
  add("k", tune.k, true);
  add("mu", tune.mu, false);
  add("lambda", tune.lambda, false);
  for (const auto& a : user.axes) axes.push_back(a);
  // A tuned list of one value stays an axis, so that tune.csv and best.yaml
  // name it.
  SweepPlan plan = MakeSweepPlan(fixed, axes, /*keep_single_axes=*/true);
  return plan;
}

namespace {

// summary[k0][k1]...: throws InputError naming the missing path.
const nlohmann::json& At(const nlohmann::json& j, const std::vector<std::string>& path) {
  const nlohmann::json* cur = &j;
  std::string where;
  for (const std::string& key : path) {
    where += (where.empty() ? "" : ".") + key;
    if (!cur->is_object() || !cur->contains(key))
      throw InputError("summary.json has no '" + where + "'");
    cur = &(*cur)[key];
  }
  return *cur;
}

double AsNumber(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : kNoNumber; }

// Mean over iterations 0..N of a phase's mean curve.
double CurveMean(const nlohmann::json& summary, const std::string& phase,
                 const std::string& method) {
  const nlohmann::json& curve = At(summary, {"phases", phase, method, "curve", "mean"});
  if (!curve.is_array() || curve.empty()) return kNoNumber;
  double sum = 0.0;
  for (const auto& v : curve) sum += AsNumber(v);
  return sum / static_cast<double>(curve.size());
}

}  // namespace

TuneScore ScoreSummary(const nlohmann::json& summary, const ExperimentConfig& config) {
  TuneScore s;
  if (config.tune.score == TuneScoreKind::kPg) {
    s.parts.emplace_back("pg_learning", CurveMean(summary, "learning", "pg"));
    s.score = s.parts.front().second;
    return s;
  }
  // docs/tuning.md: the learning curve of every method that has one, then
  // the zero-shot reward and the warm-start curve of every zero-shot method.
  for (const std::string& m : config.methods)
    if (Methods().Get(m).learning_curve)
      s.parts.emplace_back(m + "_learning", CurveMean(summary, "learning", m));
  for (const std::string& m : config.methods) {
    if (!Methods().Get(m).zero_shot) continue;
    s.parts.emplace_back(m + "_zero_shot",
                         AsNumber(At(summary, {"zero_shot", m, "reward", "mean"})));
    s.parts.emplace_back(m + "_warm_start", CurveMean(summary, "warm_start", m));
  }
  TADELL_CHECK(!s.parts.empty());
  double sum = 0.0;
  for (const auto& part : s.parts) sum += part.second;
  s.score = sum / static_cast<double>(s.parts.size());
  return s;
}

void SortRows(std::vector<TuneRow>* rows) {
  std::stable_sort(rows->begin(), rows->end(), [](const TuneRow& a, const TuneRow& b) {
    const double x = a.score.score, y = b.score.score;
    if (std::isnan(x)) return false;
    return std::isnan(y) || x > y;
  });
}

namespace {

// The value the tune methods share in `config` ("" if they differ).
template <class Get>
std::string Shared(const ExperimentConfig& config, Get get) {
  std::optional<double> shared;
  for (const std::string& m : config.tune.methods) {
    const double x = static_cast<double>(get(*TunedOptions(config.method_options, m)));
    if (shared && *shared != x) return "";
    shared = x;
  }
  return shared ? FormatDouble(*shared) : "";
}

bool IsDictionaryAxis(const SweepAxis& a) {
  return a.name == "k" || a.name == "mu" || a.name == "lambda";
}

// The names and values of a row's columns before the score.
std::vector<std::string> PointHeader(const TuneRow& row, const SweepPlan& plan) {
  std::vector<std::string> h;
  if (row.config.tune.score == TuneScoreKind::kCombined) h = {"k", "mu", "lambda"};
  for (const auto& a : plan.axes)
    if (!IsDictionaryAxis(a) || row.config.tune.score != TuneScoreKind::kCombined)
      h.push_back(a.name);
  return h;
}

std::vector<std::string> PointColumns(const TuneRow& row, const SweepPlan& plan) {
  std::vector<std::string> c;
  if (row.config.tune.score == TuneScoreKind::kCombined) {
    c.push_back(Shared(row.config, [](const DictionaryOptions& o) { return o.k; }));
    c.push_back(Shared(row.config, [](const DictionaryOptions& o) { return o.mu; }));
    c.push_back(Shared(row.config, [](const DictionaryOptions& o) { return o.lambda; }));
  }
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    if (!IsDictionaryAxis(plan.axes[a]) || row.config.tune.score != TuneScoreKind::kCombined)
      c.push_back(row.point.values[a]);
  return c;
}

std::string Fixed(double v, int digits) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string Quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string TuneCsv(const std::vector<TuneRow>& rows, const SweepPlan& plan) {
  std::string out;
  if (rows.empty()) return "score\n";
  for (const auto& h : PointHeader(rows.front(), plan)) out += Quoted(h) + ",";
  out += "score";
  for (const auto& part : rows.front().score.parts) out += "," + part.first;
  out += "\n";
  for (const TuneRow& row : rows) {
    for (const auto& c : PointColumns(row, plan)) out += Quoted(c) + ",";
    AppendDouble(out, row.score.score);
    for (const auto& part : row.score.parts) {
      out += ",";
      AppendDouble(out, part.second);
    }
    out += "\n";
  }
  return out;
}

std::vector<std::string> BestOverrides(const TuneRow& best, const SweepPlan& plan) {
  std::vector<std::string> out;
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    for (const std::string& k : plan.axes[a].keys) out.push_back(k + "=" + best.point.values[a]);
  return out;
}

std::string BestYaml(const TuneRow& best, const SweepPlan& plan) {
  // The overrides as nested mappings, in order: `tadell: {k: 3, mu: 100}`.
  YAML::Node root(YAML::NodeType::Map);
  std::vector<std::string> order;
  for (const std::string& o : BestOverrides(best, plan)) {
    const auto eq = o.find('=');
    const std::string key = o.substr(0, eq);
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const auto dot = key.find('.', start);
      parts.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    if (std::find(order.begin(), order.end(), parts[0]) == order.end()) order.push_back(parts[0]);
    YAML::Node cur;
    cur.reset(root);
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!cur[parts[i]]) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next = cur[parts[i]];
      cur.reset(next);
    }
    cur[parts.back()] = YAML::Load(o.substr(eq + 1));
  }
  YAML::Emitter e;
  e << YAML::BeginMap;
  for (const std::string& top : order) {
    e << YAML::Key << top << YAML::Value;
    if (root[top].IsMap())
      e << YAML::Flow << root[top];
    else
      e << root[top];
  }
  e << YAML::EndMap;
  std::string out = "# tadell tune: the best grid point (" + best.point.label + "), score " +
                    FormatDouble(best.score.score) + " on the tuning tasks (docs/tuning.md).\n";
  out += "# As command-line overrides:";
  for (const std::string& o : BestOverrides(best, plan)) out += " " + o;
  out += "\n";
  if (!order.empty()) out += std::string(e.c_str()) + "\n";
  return out;
}

std::string TuneReport(const std::vector<TuneRow>& rows, const SweepPlan& plan) {
  if (rows.empty()) return "no grid points\n";
  std::vector<std::string> header = {"rank"};
  for (const auto& h : PointHeader(rows.front(), plan)) header.push_back(h);
  header.push_back("score");
  for (const auto& part : rows.front().score.parts) header.push_back(part.first);
  std::vector<std::vector<std::string>> table = {header};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> line = {std::to_string(i + 1)};
    for (const auto& c : PointColumns(rows[i], plan)) line.push_back(c.empty() ? "-" : c);
    line.push_back(Fixed(rows[i].score.score, 4));
    for (const auto& part : rows[i].score.parts) line.push_back(Fixed(part.second, 4));
    table.push_back(line);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& line : table)
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  std::string out;
  for (const auto& line : table) {
    for (std::size_t c = 0; c < line.size(); ++c) {
      out += (c ? "  " : "") + std::string(width[c] - line[c].size(), ' ') + line[c];
    }
    out += "\n";
  }
  const std::vector<std::string> names = PointHeader(rows.front(), plan);
  const std::vector<std::string> values = PointColumns(rows.front(), plan);
  out += "\nbest:";
  for (std::size_t i = 0; i < names.size(); ++i) out += " " + names[i] + "=" + values[i];
  out += "  score " + Fixed(rows.front().score.score, 4) + "\n";
  out += "overrides:";
  for (const std::string& o : BestOverrides(rows.front(), plan)) out += " " + o;
  out += "\n";
  return out;
}

TuneResult FinishTune(const SweepResult& sweep) {
  TADELL_CHECK(sweep.complete && sweep.rows.size() == sweep.configs.size());
  TuneResult result;
  result.out_dir = sweep.out_dir;
  result.plan = sweep.plan;
  for (std::size_t i = 0; i < sweep.rows.size(); ++i) {
    TuneRow row{sweep.rows[i].point, sweep.configs[i],
                ScoreSummary(sweep.rows[i].summary, sweep.configs[i])};
    spdlog::info("point {}/{} {}: score {}", i + 1, sweep.rows.size(), row.point.label,
                 Fixed(row.score.score, 4));
    result.rows.push_back(std::move(row));
  }
  SortRows(&result.rows);
  const fs::path dir(sweep.out_dir);
  WriteFileAtomic(dir / "tune.csv", TuneCsv(result.rows, result.plan));
  WriteFileAtomic(dir / "best.yaml", BestYaml(result.rows.front(), result.plan));
  return result;
}

TuneResult RunTune(const std::string& config_file, const SweepPlan& plan,
                   const RunOptions& options) {
  RunOptions o = options;
  o.progress = false;  // one log line per point instead
  const SweepResult sweep = RunSweep(config_file, plan, o, SweepKind::kTune);
  if (!sweep.complete) {
    TuneResult shard;
    shard.out_dir = sweep.out_dir;
    shard.plan = plan;
    return shard;
  }
  return FinishTune(sweep);
}

}  // namespace tadell
