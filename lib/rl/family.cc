#include "rl/family.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "core/files.h"
#include "core/host.h"
#include "results/summary.h"
#include "rl/experiment.h"
#include "rl/headline.h"
#include "rl/models.h"
#include "rl/resources.h"
#include "rl/rows.h"
#include "rl/runtime.h"
#include "rl/selection.h"
#include "rl/studies.h"
#include "rl/tune.h"
#include "runs/units.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

json TrialResultToJson(const TrialResult& r) {
  json tables = json::object();
  Tables::ForEach(r.tables, [&](const auto& rows) {
    using Row = typename std::decay_t<decltype(rows)>::value_type;
    tables[Row::kFile] = TableToJson(rows);
  });
  json models = json::array();
  for (const auto& [file, model] : r.models) models.push_back({{"file", file}, {"model", model}});
  return {{"trial", r.trial},
          {"tables", tables},
          {"coherence", r.coherence},
          {"models", models},
          {"timings", r.timings}};
}

TrialResult TrialResultFromJson(const json& j) {
  TrialResult r;
  r.trial = j.at("trial").get<int>();
  const json& tables = j.at("tables");
  Tables::ForEach(r.tables, [&](auto& rows) {
    using Row = typename std::decay_t<decltype(rows)>::value_type;
    rows = TableFromJson<Row>(tables.at(Row::kFile));
  });
  // The merge reads these without further checks (runner.cc: per-method
  // coherence objects, seconds summed as numbers), so their shape is checked
  // here. A null would iterate as empty: a damaged unit, not an empty one.
  r.coherence = j.at("coherence");
  if (!r.coherence.is_object()) throw std::runtime_error("'coherence' is not an object");
  for (const auto& [method, value] : r.coherence.items())
    if (!value.is_object())
      throw std::runtime_error("'coherence' of " + method + " is not an object");
  if (!j.at("models").is_array()) throw std::runtime_error("'models' is not a list");
  for (const auto& m : j.at("models"))
    r.models.emplace_back(m.at("file").get<std::string>(), m.at("model"));
  r.timings = j.at("timings");
  if (!r.timings.is_object()) throw std::runtime_error("'timings' is not an object");
  for (const auto& [stage, seconds] : r.timings.items())
    if (!seconds.is_number())
      throw std::runtime_error("'timings' of " + stage + " is not a number");
  return r;
}

namespace {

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

// The result files of `config`: those every run has (tasks, sessions,
// curves) and those of its selected experiments.
std::set<std::string> SelectedFiles(const ExperimentConfig& config) {
  std::set<std::string> files = {TaskRow::kFile, SessionRow::kFile, CurveRow::kFile};
  for (const auto* e : ExperimentsInRunOrder())
    if (std::find(config.experiments.begin(), config.experiments.end(), e->name) !=
        config.experiments.end())
      files.insert(e->value.files.begin(), e->value.files.end());
  return files;
}

// Writes the result files of the units (in trial order) into `dir`; returns
// the summary, and the timings (and the runtime summary) for meta.json.
WrittenResults WriteTrialResults(const fs::path& dir, const ExperimentConfig& config,
                                 const std::vector<TrialResult>& units) {
  WrittenResults out;
  const DomainSpec& spec = GetDomain(config.domain.name).spec();
  std::vector<const Tables*> parts;
  for (const auto& u : units) parts.push_back(&u.tables);
  const Tables data = MergeTables(parts);
  const std::set<std::string> files = SelectedFiles(config);
  Tables::ForEach(data, [&](const auto& rows) {
    using Row = typename std::decay_t<decltype(rows)>::value_type;
    if (!files.count(Row::kFile)) return;
    WriteFileAtomic(dir / Row::kFile, WriteCsv(rows, spec));
  });
  bool any_model = false;
  json timings = json::object();    // summed over units
  json coherence = json::object();  // method -> per-trial M(L), M(D), M(K)
  for (const auto& u : units) {
    for (const auto& [file, model] : u.models) {
      if (!any_model) fs::create_directories(dir / "models");
      any_model = true;
      WriteFileAtomic(dir / "models" / file, DumpJson(model));
    }
    for (const auto& [k, v] : u.timings.items())
      timings[k] = timings.value(k, 0.0) + v.get<double>();
  }
  if (!units.empty())
    for (const auto& [method, _] : units[0].coherence.items()) {
      json per_trial = json::array();
      for (const auto& u : units) per_trial.push_back(u.coherence.at(method));
      coherence[method] = per_trial;
    }
  json summary =
      Summary(config.name, config.domain.name, config.trials,
              CurveSets(data.curves, static_cast<int>(units.size())),
              ZeroShotScores(data.zero_shot), config.seed);
  summary["coherence"] = coherence;
  if (!data.studies.empty()) {
    summary["studies"] = StudiesSummary(data.studies);
    summary["study_comparisons"] = StudyComparisons(data.studies, config.seed);
  }
  WriteFileAtomic(dir / "summary.json", DumpJson(summary));
  if (!data.runtime.empty()) out.meta["runtime"] = RuntimeSummary(data.runtime);
  out.meta["timings"] = timings;
  out.summary = std::move(summary);
  return out;
}


}  // namespace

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

RlRunConfig::RlRunConfig(ExperimentConfig config)
    : config_(std::move(config)), effective_(EffectiveConfig(config_)) {}

std::string RlRunConfig::ResolvedYaml() const { return tadell::ResolvedYaml(config_); }

std::string RlRunConfig::Describe() const {
  return std::to_string(config_.trials) + " trials, domain " + config_.domain.name;
}

std::vector<std::string> RlRunConfig::Warnings() const { return NothingToComputeWarnings(config_); }

std::uint64_t RlRunConfig::UnitWork(int unit) const { return TrialWork(effective_, unit); }

json RlRunConfig::RunUnit(int unit, int threads, const Tick& tick, Progress& progress) const {
  return TrialResultToJson(RunTrial(effective_, unit, threads, tick, progress));
}

void RlRunConfig::CheckUnit(const json& body, int unit) const {
  TrialResult r;
  try {
    r = TrialResultFromJson(body);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("not a complete unit of this format: ") + e.what());
  }
  if (r.trial != unit)
    throw std::runtime_error("holds the result of trial " + std::to_string(r.trial) +
                             ", not of trial " + std::to_string(unit));
  // The keys of the saved models (rl/models.h) whose values are text or
  // flags; Sinapov's report (learners/sinapov.h) has null where a number is
  // undefined: the transferability table's diagonal, r2_heldout without
  // held-out pairs.
  static const std::vector<std::string> kText = {"file",       "method",         "features",
                                                 "gamma_weight", "regressors",   "zero_shot_guard",
                                                 "gamma_weighted", "rho_auto"};
  if (const std::string p =
          ModelNumbersProblem(body.value("models", json::array()), kText,
                              {"transferability", "scratch_reward", "r2_heldout"});
      !p.empty())
    throw std::runtime_error(p);
}

std::vector<std::string> RlRunConfig::ResultFiles() const {
  std::vector<std::string> files;
  const Tables tables;
  Tables::ForEach(tables, [&](const auto& rows) {
    files.push_back(std::decay_t<decltype(rows)>::value_type::kFile);
  });
  files.push_back("summary.json");
  return files;
}

WrittenResults RlRunConfig::WriteResults(const fs::path& dir,
                                         const std::vector<json>& units) const {
  std::vector<TrialResult> trials;
  trials.reserve(units.size());
  for (const json& u : units) trials.push_back(TrialResultFromJson(u));
  return WriteTrialResults(dir, effective_, trials);
}

std::vector<std::pair<std::string, double>> RlRunConfig::HeadlineNumbers(
    const json& summary) const {
  return tadell::HeadlineNumbers(summary, config_);
}

std::string RlRunConfig::Headline(const fs::path& dir) const {
  return HeadlineReport(dir.string());
}

TuneScore RlRunConfig::Score(const json& summary) const { return ScoreSummary(summary, config_); }

std::vector<std::pair<std::string, std::string>> RlRunConfig::TuneColumns(
    const SweepPlan& plan, const SweepPoint& point) const {
  return tadell::TuneColumns(config_, plan, point);
}

std::unique_ptr<RunConfig> LoadRlConfig(const std::string& file,
                                        const std::vector<std::string>& overrides) {
  ExperimentConfig config = LoadExperimentConfig(file, overrides);
  CheckRunMemory(config, PhysicalMemoryBytes());
  return std::make_unique<RlRunConfig>(std::move(config));
}

int CountUnits(const ExperimentConfig& config) { return config.trials; }

std::string ConfigHash(const ExperimentConfig& config) { return ConfigHash(ResolvedYaml(config)); }

RunSummary RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  return Run(RlRunConfig(config), options);
}

}  // namespace tadell
