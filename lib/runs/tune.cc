#include "runs/tune.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include "core/check.h"
#include "core/files.h"
#include "core/format.h"
#include "core/text.h"
#include "runs/runner.h"

namespace tadell {

namespace fs = std::filesystem;

bool TuneSetsKey(const std::string& key) {
  for (const char* k : {"tune", "tuning", "experiments", "trials"}) {
    const std::string t = k;
    if (key == t || key.rfind(t + ".", 0) == 0) return true;
  }
  return false;
}

const nlohmann::json& SummaryEntry(const nlohmann::json& summary,
                                   const std::vector<std::string>& path) {
  const nlohmann::json* cur = &summary;
  std::string where;
  for (const std::string& key : path) {
    where += (where.empty() ? "" : ".") + key;
    if (!cur->is_object() || !cur->contains(key))
      throw InputError("summary.json has no '" + where + "'");
    cur = &(*cur)[key];
  }
  return *cur;
}

void SortRows(std::vector<TuneRow>* rows) {
  std::stable_sort(rows->begin(), rows->end(), [](const TuneRow& a, const TuneRow& b) {
    const double x = a.score.score, y = b.score.score;
    if (std::isnan(x)) return false;
    return std::isnan(y) || x > y;
  });
}

std::string TuneCsv(const std::vector<TuneRow>& rows) {
  std::string out;
  if (rows.empty()) return "score\n";
  for (const auto& [name, value] : rows.front().columns) out += CsvQuote(name) + ",";
  out += "score";
  for (const auto& part : rows.front().score.parts) out += "," + part.first;
  out += "\n";
  for (const TuneRow& row : rows) {
    for (const auto& [name, value] : row.columns) out += CsvQuote(value) + ",";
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
  for (const auto& [name, value] : rows.front().columns) header.push_back(name);
  header.push_back("score");
  for (const auto& part : rows.front().score.parts) header.push_back(part.first);
  std::vector<std::vector<std::string>> table = {header};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::string> line = {std::to_string(i + 1)};
    for (const auto& [name, value] : rows[i].columns) line.push_back(value.empty() ? "-" : value);
    line.push_back(FormatFixed(rows[i].score.score, 4));
    for (const auto& part : rows[i].score.parts) line.push_back(FormatFixed(part.second, 4));
    table.push_back(line);
  }
  std::string out = RightAligned(table);
  out += "\nbest:";
  for (const auto& [name, value] : rows.front().columns) out += " " + name + "=" + value;
  out += "  score " + FormatFixed(rows.front().score.score, 4) + "\n";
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
    const RunConfig& config = *sweep.configs[i];
    TuneRow row{sweep.rows[i].point, config.TuneColumns(sweep.plan, sweep.rows[i].point),
                config.Score(sweep.rows[i].summary)};
    spdlog::info("point {}/{} {}: score {}", i + 1, sweep.rows.size(), row.point.label,
                 FormatFixed(row.score.score, 4));
    result.rows.push_back(std::move(row));
  }
  SortRows(&result.rows);
  const fs::path dir(sweep.out_dir);
  WriteFileAtomic(dir / "tune.csv", TuneCsv(result.rows));
  WriteFileAtomic(dir / "best.yaml", BestYaml(result.rows.front(), result.plan));
  return result;
}

TuneResult RunTune(const std::string& config_file, const SweepPlan& plan,
                   const RunOptions& options, const ConfigLoader& load) {
  RunOptions o = options;
  o.progress = false;  // one log line per point instead
  const SweepResult sweep = RunSweep(config_file, plan, o, load, SweepKind::kTune);
  if (!sweep.complete) {
    TuneResult shard;
    shard.out_dir = sweep.out_dir;
    shard.plan = plan;
    return shard;
  }
  return FinishTune(sweep);
}

}  // namespace tadell
