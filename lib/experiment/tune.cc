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

std::string GridPoint::Label() const {
  std::string label;
  auto add = [&label](const std::string& part) { label += (label.empty() ? "" : "_") + part; };
  if (k) add("k" + std::to_string(*k));
  if (mu) add("mu" + FormatDouble(*mu));
  if (lambda) add("lambda" + FormatDouble(*lambda));
  return label.empty() ? "config" : label;
}

std::vector<GridPoint> ExpandGrid(const TuneOptions& tune) {
  // An empty list is one "keep the config's value" entry.
  auto axis = [](const std::vector<double>& values) {
    std::vector<std::optional<double>> out(values.begin(), values.end());
    if (out.empty()) out.push_back(std::nullopt);
    return out;
  };
  const auto ks = axis(tune.k), mus = axis(tune.mu), lambdas = axis(tune.lambda);
  std::vector<GridPoint> grid;
  for (const auto& k : ks)
    for (const auto& mu : mus)
      for (const auto& lambda : lambdas) {
        GridPoint p;
        p.index = grid.size();
        if (k) p.k = static_cast<int>(*k);
        p.mu = mu;
        p.lambda = lambda;
        grid.push_back(p);
      }
  return grid;
}

ExperimentConfig PointConfig(const ExperimentConfig& config, const GridPoint& point) {
  ExperimentConfig c = config;
  // SPEC 5, step 9: on the tuning tasks only (EffectiveConfig splits them).
  c.tuning = true;
  c.experiments = {"learning", "zero_shot", "warm_start"};
  if (config.tune.trials > 0) c.trials = config.tune.trials;
  for (const std::string& m : config.tune.methods) {
    DictionaryOptions* o = TunedOptions(c.method_options, m);
    TADELL_CHECK(o != nullptr);
    if (point.k) o->k = *point.k;
    if (point.mu) o->mu = *point.mu;
    if (point.lambda) o->lambda = *point.lambda;
  }
  return c;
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

// A tuned value, or else the value every tune method shares ("" if they differ).
template <class T, class Get>
std::string Column(const std::optional<T>& v, const ExperimentConfig& config, Get get) {
  auto text = [](double x) { return FormatDouble(x); };
  if (v) return text(static_cast<double>(*v));
  std::optional<double> shared;
  for (const std::string& m : config.tune.methods) {
    const double x = static_cast<double>(get(*TunedOptions(config.method_options, m)));
    if (shared && *shared != x) return "";
    shared = x;
  }
  return shared ? text(*shared) : "";
}

std::vector<std::string> PointColumns(const GridPoint& p, const ExperimentConfig& config) {
  return {Column(p.k, config, [](const DictionaryOptions& o) { return o.k; }),
          Column(p.mu, config, [](const DictionaryOptions& o) { return o.mu; }),
          Column(p.lambda, config, [](const DictionaryOptions& o) { return o.lambda; })};
}

std::string Fixed(double v, int digits) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

}  // namespace

std::string TuneCsv(const std::vector<TuneRow>& rows, const ExperimentConfig& config) {
  std::string out = "k,mu,lambda,score";
  if (!rows.empty())
    for (const auto& part : rows.front().score.parts) out += "," + part.first;
  out += "\n";
  for (const TuneRow& row : rows) {
    const auto cols = PointColumns(row.point, config);
    out += cols[0] + "," + cols[1] + "," + cols[2] + ",";
    AppendDouble(out, row.score.score);
    for (const auto& part : row.score.parts) {
      out += ",";
      AppendDouble(out, part.second);
    }
    out += "\n";
  }
  return out;
}

std::vector<std::string> BestOverrides(const GridPoint& best, const TuneOptions& tune) {
  std::vector<std::string> out;
  for (const std::string& m : tune.methods) {
    if (best.k) out.push_back(m + ".k=" + std::to_string(*best.k));
    if (best.mu) out.push_back(m + ".mu=" + FormatDouble(*best.mu));
    if (best.lambda) out.push_back(m + ".lambda=" + FormatDouble(*best.lambda));
  }
  return out;
}

std::string BestYaml(const TuneRow& best, const TuneOptions& tune) {
  const GridPoint& p = best.point;
  std::string values;
  auto add = [&values](const std::string& kv) { values += (values.empty() ? "" : ", ") + kv; };
  if (p.k) add("k: " + std::to_string(*p.k));
  if (p.mu) add("mu: " + FormatDouble(*p.mu));
  if (p.lambda) add("lambda: " + FormatDouble(*p.lambda));
  std::string out = "# tadell tune: the best grid point (" + p.Label() + "), score " +
                    FormatDouble(best.score.score) + " on the tuning tasks (docs/tuning.md).\n";
  out += "# As command-line overrides:";
  for (const std::string& o : BestOverrides(p, tune)) out += " " + o;
  out += "\n";
  for (const std::string& m : tune.methods) out += m + ": {" + values + "}\n";
  return out;
}

std::string TuneReport(const std::vector<TuneRow>& rows, const ExperimentConfig& config) {
  std::vector<std::string> header = {"rank", "k", "mu", "lambda", "score"};
  if (!rows.empty())
    for (const auto& part : rows.front().score.parts) header.push_back(part.first);
  std::vector<std::vector<std::string>> table = {header};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> line = {std::to_string(i + 1)};
    for (const auto& c : PointColumns(rows[i].point, config)) line.push_back(c.empty() ? "-" : c);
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
  if (!rows.empty()) {
    const auto cols = PointColumns(rows.front().point, config);
    out += "\nbest: k=" + cols[0] + " mu=" + cols[1] + " lambda=" + cols[2] + "  score " +
           Fixed(rows.front().score.score, 4) + "\n";
    out += "overrides:";
    for (const std::string& o : BestOverrides(rows.front().point, config.tune)) out += " " + o;
    out += "\n";
  }
  return out;
}

TuneResult RunTune(const ExperimentConfig& config, const RunOptions& options) {
  std::string error;
  if (!config.tune.IsValid(&error)) throw InputError(error);
  if (config.tasks.tune < 2)
    throw InputError("'tadell tune' needs at least 2 tuning tasks ('tasks.tune'), got " +
                     std::to_string(config.tasks.tune));
  const fs::path dir(options.out_dir);
  const std::vector<GridPoint> grid = ExpandGrid(config.tune);
  TuneResult result;
  result.out_dir = options.out_dir;
  for (const GridPoint& point : grid) {
    const auto start = std::chrono::steady_clock::now();
    const ExperimentConfig c = PointConfig(config, point);
    RunOptions o = options;
    o.out_dir = (dir / "points" / point.Label()).string();
    o.progress = false;  // one log line per point instead
    const RunSummary run = RunExperiment(c, o);
    TuneRow row{point, ScoreSummary(run.summary, c)};
    spdlog::info("point {}/{} {}: score {} ({:.1f} s)", point.index + 1, grid.size(), point.Label(),
                 Fixed(row.score.score, 4),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    result.rows.push_back(std::move(row));
  }
  SortRows(&result.rows);
  WriteFileAtomic(dir / "tune.csv", TuneCsv(result.rows, config));
  WriteFileAtomic(dir / "best.yaml", BestYaml(result.rows.front(), config.tune));
  return result;
}

}  // namespace tadell
