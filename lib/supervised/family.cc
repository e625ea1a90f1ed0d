#include "supervised/family.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "config/loader.h"
#include "core/files.h"
#include "core/host.h"
#include "core/interrupt.h"
#include "core/format.h"
#include "core/rng.h"
#include "core/text.h"
#include "learners/model_json.h"
#include "results/summary.h"
#include "supervised/methods.h"
#include "supervised/protocol.h"
#include "supervised/rows.h"
#include "supervised/summary.h"
#include "supervised/trial.h"
#include "supervised/validate.h"
#include "runs/units.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

bool Has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::vector<std::string> SupervisedMethodNames() { return SupervisedMethods().Names(); }

std::vector<std::string> SupervisedExperimentNames() {
  return {"learning", "zero_shot", "sample_efficiency", "tasks_seen"};
}

namespace {

void ValidateConfig(const SupervisedConfig& c, config::Context& ctx) {
  if (c.split.train + c.split.tune > 1.0)
    ctx.Error("split.tune", "'split.train' + 'split.tune' must be at most 1, got " +
                                std::to_string(c.split.train + c.split.tune));
  const auto& n = c.sample_efficiency.n;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n[i] != std::floor(n[i]) || n[i] > 1e9)
      ctx.Error("sample_efficiency.n", "'sample_efficiency.n' entries must be whole numbers");
    if (i > 0 && !(n[i] > n[i - 1]))
      ctx.Error("sample_efficiency.n", "'sample_efficiency.n' must be increasing");
  }
  const auto& f = c.tasks_seen.fractions;
  for (std::size_t i = 1; i < f.size(); ++i)
    if (!(f[i] > f[i - 1]))
      ctx.Error("tasks_seen.fractions", "'tasks_seen.fractions' must be increasing");
  if (c.methods.empty()) ctx.Error("methods", "'methods' must name at least one method");
  std::string error;
  if (c.data.source == DataSource::kCsv && !c.data.csv.IsValid("data.csv", &error))
    ctx.Error("data.csv", error);
  if (c.data.source == DataSource::kSynthetic &&
      !c.data.synthetic.IsValid("data.synthetic", &error)) {
    // The message opens with the quoted key it refuses: blame that key.
    const std::size_t end = error.find('\'', 1);
    ctx.Error(error.front() == '\'' && end != std::string::npos ? error.substr(1, end - 1)
                                                                 : "data.synthetic",
              error);
  }
}

// What the data allow, once loaded: enough tasks for every split.
void ValidateAgainstData(const SupervisedConfig& c, const SupervisedData& data) {
  const TaskCounts3 counts = CountTasks(c.split, static_cast<int>(data.tasks.size()));
  const std::string where = "data '" + c.data.name + "' (" + data.source + ") has " +
                            std::to_string(data.tasks.size()) + " tasks: ";
  if (c.tuning && counts.tune < 2)
    throw InputError(where + "'tuning: true' needs at least 2 tuning tasks (split.tune), got " +
                     std::to_string(counts.tune));
  const bool zero_shot = Has(c.experiments, "zero_shot") || Has(c.experiments, "tasks_seen");
  if (!c.tuning && zero_shot && counts.test < 1)
    throw InputError(where + "the zero-shot experiments need at least 1 test task; lower "
                             "split.train or split.tune");
}

}  // namespace

SupervisedConfig LoadSupervisedConfig(const std::string& file,
                                      const std::vector<std::string>& overrides) {
  SupervisedConfig c;
  config::Load(file, overrides, c, [](const SupervisedConfig& cfg, config::Context& ctx) {
    ValidateConfig(cfg, ctx);
    if (!ctx.HasErrors()) ValidateSupervisedSizes(cfg, PhysicalMemoryBytes(), ctx);
  });
  return c;
}

std::string ResolvedYaml(const SupervisedConfig& config) {
  SupervisedConfig copy = config;
  return config::ToYaml(copy, /*comments=*/true);
}

namespace {

// The data a config names: the CSV file's, or the generator's with its truth.
SupervisedData LoadData(const SupervisedConfig& c, SyntheticTruth* truth) {
  if (c.data.source == DataSource::kCsv) return LoadCsvData(c.data.csv);
  return GenerateSynthetic(c.data.synthetic,
                           Rng::ForStream(c.seed, {StreamLabel("data")}).NextU64(), truth);
}

}  // namespace

SupervisedRunConfig::SupervisedRunConfig(SupervisedConfig config) : config_(std::move(config)) {
  config::Context ctx(config_.name);
  ValidateSupervisedSizes(config_, PhysicalMemoryBytes(), ctx);
  ctx.ThrowIfErrors();
  data_ = LoadData(config_, &truth_);
  ValidateAgainstData(config_, data_);
  ValidateSupervisedData(config_, data_, PhysicalMemoryBytes(), ctx);
  ctx.ThrowIfErrors();
}

SupervisedRunConfig::SupervisedRunConfig(SupervisedConfig config, SupervisedData data,
                                         SyntheticTruth truth)
    : config_(std::move(config)), data_(std::move(data)), truth_(std::move(truth)) {}

std::string SupervisedRunConfig::ResolvedYaml() const { return tadell::ResolvedYaml(config_); }

std::string SupervisedRunConfig::CanonicalYaml() const {
  SupervisedConfig c = config_;
  CsvDataOptions& csv = c.data.csv;
  try {
    csv.features = ExpandColumnRanges(csv.features, "data.csv.features");
    csv.descriptor_columns = ExpandColumnRanges(csv.descriptor_columns, "data.csv.descriptor_columns");
  } catch (const InputError&) {
    // refused when the config was loaded
  }
  return tadell::ResolvedYaml(c);
}

std::string SupervisedRunConfig::Describe() const {
  return std::to_string(config_.trials) + " trials, " + ToString(data_.problem) + " data '" +
         config_.data.name + "' (" + std::to_string(data_.tasks.size()) + " tasks)";
}

std::vector<std::string> SupervisedRunConfig::Warnings() const {
  std::vector<std::string> w;
  bool any_zero_shot = false, any_learning = false;
  for (const auto& m : config_.methods) {
    any_zero_shot = any_zero_shot || SupervisedMethods().Get(m).zero_shot;
    any_learning = any_learning || SupervisedMethods().Get(m).learning;
  }
  if (Has(config_.experiments, "zero_shot") && !any_zero_shot)
    w.push_back("experiment zero_shot records nothing: no method of 'methods' is zero-shot");
  if (Has(config_.experiments, "learning") && !any_learning)
    w.push_back("experiment learning records nothing: no method of 'methods' learns the "
                "training tasks");
  return w;
}

std::uint64_t SupervisedRunConfig::UnitWork(int) const {
  return SupervisedTrialWork(config_, data_);
}

json SupervisedRunConfig::RunUnit(int unit, int, const Tick& tick, Progress&) const {
  const SyntheticTruth* truth = config_.data.source == DataSource::kSynthetic ? &truth_ : nullptr;
  const std::string where = "trial " + std::to_string(unit) + " on data '" + config_.data.name +
                            "' (" + data_.source + "): ";
  SupervisedTrialResult r;
  try {
    r = RunSupervisedTrial(config_, data_, truth, unit, tick);
  } catch (const Interrupted&) {
    throw;
  } catch (const InputError& e) {
    throw InputError(where + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(where + e.what());
  }
  // docs/results.md: a completed run holds no NaN. The checks before the
  // run refuse what is known to make one; anything else fails the run here,
  // naming where, rather than completing with a hole in its tables.
  for (const SupervisedRow& row : r.rows)
    if (!std::isfinite(row.value))
      throw std::runtime_error(where + "experiment " + row.experiment + ", method " + row.method +
                               ", " + row.split + " task '" + PrintableCut(row.task) + "', n " +
                               row.n + ": its " + row.metric + " is " + FormatDouble(row.value) +
                               " (the data or settings are too extreme for this method)");
  return SupervisedTrialToJson(r);
}

void SupervisedRunConfig::CheckUnit(const json& body, int unit) const {
  SupervisedTrialResult r;
  try {
    r = SupervisedTrialFromJson(body);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("not a complete unit of this format: ") + e.what());
  }
  if (r.trial != unit)
    throw std::runtime_error("holds the result of trial " + std::to_string(r.trial) +
                             ", not of trial " + std::to_string(unit));
  // The keys of the saved models (supervised/models.h) whose values are
  // text or flags: the split's task names, the method and its settings.
  static const std::vector<std::string> kText = {"file",  "method",    "problem",
                                                 "regressors", "task_name", "zero_shot_guard",
                                                 "gamma_weighted", "rho_auto", "train",
                                                 "test",  "tune",      "gamma_weight",
                                                 "features"};
  if (const std::string p = ModelNumbersProblem(body.value("models", json::array()), kText, {});
      !p.empty())
    throw std::runtime_error(p);
  for (const SupervisedRow& row : r.rows)
    if (!std::isfinite(row.value))
      throw std::runtime_error("its " + row.metric + " of method " + row.method + " on task '" +
                               PrintableCut(row.task) + "' is not a finite number");
}

std::vector<std::string> SupervisedRunConfig::InputFiles() const {
  if (config_.data.source != DataSource::kCsv) return {};
  std::vector<std::string> files = {config_.data.csv.file};
  if (!config_.data.csv.descriptor_file.empty()) files.push_back(config_.data.csv.descriptor_file);
  return files;
}

std::vector<std::string> SupervisedRunConfig::ResultFiles() const {
  return {SupervisedRow::kFile, "summary.json"};
}

WrittenResults SupervisedRunConfig::WriteResults(const fs::path& dir,
                                                 const std::vector<json>& units) const {
  std::vector<SupervisedTrialResult> trials;
  for (const json& u : units) trials.push_back(SupervisedTrialFromJson(u));
  std::vector<const std::vector<SupervisedRow>*> parts;
  for (const auto& t : trials) parts.push_back(&t.rows);
  const std::vector<SupervisedRow> rows = MergeRows(parts);
  const ColumnNamer no_vectors = [](const std::string&) { return std::vector<std::string>{}; };
  WriteFileAtomic(dir / SupervisedRow::kFile, WriteCsv(rows, no_vectors));
  WrittenResults out;
  json timings = json::object();
  bool any_model = false;
  for (const auto& t : trials) {
    for (const auto& [file, model] : t.models) {
      if (!any_model) fs::create_directories(dir / "models");
      any_model = true;
      WriteFileAtomic(dir / "models" / file, DumpJson(model));
    }
    for (const auto& [k, v] : t.timings.items())
      timings[k] = timings.value(k, 0.0) + v.get<double>();
  }
  json summary = SupervisedSummary(config_, data_.problem, rows);
  std::size_t samples = 0;
  for (const auto& task : data_.tasks) samples += static_cast<std::size_t>(task.y.size());
  summary["data"] = {{"name", config_.data.name},
                     {"source", data_.source},
                     {"hash", data_.source_hash},
                     {"tasks", data_.tasks.size()},
                     {"samples", samples},
                     {"features", data_.feature_names.size()},
                     {"descriptor", data_.descriptor_names}};
  if (config_.data.source == DataSource::kSynthetic) {
    // The generator's truth (docs/supervised_data.md): what theta_error is
    // measured against, for any later check.
    fs::create_directories(dir / "models");
    json codes = json::object(), thetas = json::object();
    for (std::size_t t = 0; t < data_.tasks.size(); ++t) {
      codes[data_.tasks[t].name] = VectorJson(truth_.codes[t]);
      thetas[data_.tasks[t].name] = VectorJson(truth_.thetas[t]);
    }
    WriteFileAtomic(dir / "models" / "truth.json",
                    DumpJson({{"L", MatrixJson(truth_.l)},
                              {"D", MatrixJson(truth_.d)},
                              {"codes", codes},
                              {"thetas", thetas}}));
  }
  WriteFileAtomic(dir / "summary.json", DumpJson(summary));
  out.meta["timings"] = timings;
  out.summary = std::move(summary);
  return out;
}

std::string SupervisedRunConfig::Headline(const fs::path& dir) const {
  return SupervisedHeadline(json::parse(ReadFile(dir / "summary.json")), dir.string());
}

std::unique_ptr<RunConfig> LoadSupervisedRunConfig(const std::string& file,
                                                   const std::vector<std::string>& overrides) {
  // The data are read while the config is validated, so that a bad data
  // file is a config error located at the data section (file, line, key).
  SupervisedConfig c;
  SupervisedData data;
  SyntheticTruth truth;
  config::Load(file, overrides, c, [&](const SupervisedConfig& cfg, config::Context& ctx) {
    ValidateConfig(cfg, ctx);
    if (ctx.HasErrors()) return;
    ValidateSupervisedSizes(cfg, PhysicalMemoryBytes(), ctx);
    if (ctx.HasErrors()) return;
    const std::string section = cfg.data.source == DataSource::kCsv ? "data.csv" : "data.synthetic";
    try {
      data = LoadData(cfg, &truth);
    } catch (const InputError& e) {
      return ctx.Error(section, "'" + section + "': " + e.what());
    }
    try {
      ValidateAgainstData(cfg, data);
    } catch (const InputError& e) {
      ctx.Error("split", "'split': " + std::string(e.what()));
    }
    if (!ctx.HasErrors()) ValidateSupervisedData(cfg, data, PhysicalMemoryBytes(), ctx);
  });
  return std::make_unique<SupervisedRunConfig>(std::move(c), std::move(data), std::move(truth));
}

}  // namespace tadell
