#include "supervised/trial.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include "core/rng.h"
#include "supervised/metrics.h"
#include "supervised/methods.h"
#include "supervised/models.h"
#include "supervised/protocol.h"

namespace tadell {

namespace {

using json = nlohmann::json;
constexpr int kAllSamples = -1;

bool Selected(const SupervisedConfig& c, const std::string& experiment) {
  return std::find(c.experiments.begin(), c.experiments.end(), experiment) != c.experiments.end();
}

// A task's training part: its first n training rows in draw order (all of
// them for kAllSamples or when it has fewer).
SupervisedTask TrainingPart(const SupervisedTask& task, const std::vector<int>& rows, int n) {
  if (n == kAllSamples || n >= static_cast<int>(rows.size())) return SubsetRows(task, rows);
  return SubsetRows(task, std::vector<int>(rows.begin(), rows.begin() + n));
}

BaseFit Fit(const SupervisedConfig& c, Problem problem, const SupervisedTask& part) {
  return FitBase(problem, part, c.base);
}

// Everything one trial computes once: the split, the evaluation parts and
// the descriptor features of the training and test tasks.
struct TrialData {
  const SupervisedConfig& config;
  const SupervisedData& data;
  const SyntheticTruth* truth;
  int trial;
  TrialSplit split;
  std::vector<SupervisedTask> eval;  // per task of the data
  std::vector<Eigen::VectorXd> train_phi, test_phi;
  std::vector<std::string> train_names, test_names;
  std::vector<SupervisedRow> rows;
};

// The inputs of the methods from the training tasks at positions `seen`
// (into split.train; their stream order is kept) with n samples per task:
// the preprocessing (Eqs. P1-P3) fitted on those tasks' training parts,
// then every part (the test tasks' own training parts too) transformed by
// it before its base fit.
MethodInputs Inputs(const TrialData& td, const std::vector<int>& seen, int n) {
  const SupervisedConfig& c = td.config;
  MethodInputs in;
  in.problem = td.data.problem;
  in.options = &c.method_options;
  in.base = &c.base;
  const auto part = [&](int task) {
    return TrainingPart(td.data.tasks[static_cast<std::size_t>(task)],
                        td.split.train_rows[static_cast<std::size_t>(task)], n);
  };
  std::vector<SupervisedTask> raw;
  for (int pos : seen) raw.push_back(part(td.split.train[static_cast<std::size_t>(pos)]));
  in.preprocess = FitPreprocess(c.preprocess, in.problem, raw);
  in.coupling_scale = in.preprocess.coupling_scale;
  std::vector<int> index(td.split.train.size(), -1);  // position in split.train -> in seen
  for (std::size_t i = 0; i < seen.size(); ++i) {
    in.train_parts.push_back(ApplyPreprocess(in.preprocess, raw[i]));
    in.train_fits.push_back(Fit(c, in.problem, in.train_parts.back()));
    in.train_phi.push_back(td.train_phi[static_cast<std::size_t>(seen[i])]);
    index[static_cast<std::size_t>(seen[i])] = static_cast<int>(i);
  }
  for (int pos : td.split.stream)
    if (index[static_cast<std::size_t>(pos)] >= 0)
      in.stream.push_back(index[static_cast<std::size_t>(pos)]);
  for (int task : td.split.test)
    in.test_fits.push_back(Fit(c, in.problem, ApplyPreprocess(in.preprocess, part(task))));
  in.test_phi = td.test_phi;
  in.descriptor_constant_features = c.descriptor.constant != 0.0 ? 1 : 0;
  in.seed = Rng::ForStream(c.seed, {static_cast<std::uint64_t>(td.trial), StreamLabel("learners"),
                                    static_cast<std::uint64_t>(n + 1),
                                    static_cast<std::uint64_t>(seen.size())})
                .NextU64();
  return in;
}

// The scores of `theta` (a model of the raw data, Eq. P4) on `task`'s
// evaluation part, and with synthetic data its relative error against the
// true theta(t).
void Score(TrialData& td, const SupervisedRow& base, int task, const Eigen::VectorXd& theta) {
  const SupervisedTask& e = td.eval[static_cast<std::size_t>(task)];
  for (const auto& [metric, value] : Evaluate(td.data.problem, e.x, e.y, theta)) {
    SupervisedRow r = base;
    r.metric = ToString(metric);
    r.value = value;
    td.rows.push_back(std::move(r));
  }
  if (td.truth) {
    const Eigen::VectorXd& truth = td.truth->thetas[static_cast<std::size_t>(task)];
    SupervisedRow r = base;
    r.metric = "theta_error";
    r.value = (theta - truth).norm() / std::max(truth.norm(), 1e-300);
    td.rows.push_back(std::move(r));
  }
}

// The rows of one fit of every method: learning rows (training tasks
// `seen`) when `learning`, zero-shot rows when `zero_shot`.
void ScoreMethods(TrialData& td, const std::string& experiment, const std::vector<int>& seen,
                  int n, bool learning, bool zero_shot, const Tick& tick,
                  std::vector<std::pair<std::string, json>>* models) {
  const MethodInputs in = Inputs(td, seen, n);
  const std::string n_text = n == kAllSamples ? "all" : std::to_string(n);
  for (const std::string& method : td.config.methods) {
    const SupervisedMethodInfo& info = SupervisedMethods().Get(method);
    const bool wants_train = learning && info.learning;
    const bool wants_test = zero_shot && info.zero_shot && !td.split.test.empty();
    if (!wants_train && !wants_test) continue;
    const MethodModels m = FitMethod(method, in);
    SupervisedRow base{experiment, td.trial, "", "", method, n_text,
                       static_cast<int>(seen.size()), "", 0.0};
    if (wants_train)
      for (std::size_t i = 0; i < seen.size(); ++i) {
        const int task = td.split.train[static_cast<std::size_t>(seen[i])];
        base.split = "train";
        base.task = td.data.tasks[static_cast<std::size_t>(task)].name;
        Score(td, base, task, RawModel(in.preprocess, m.train[i]));
      }
    if (wants_test)
      for (std::size_t i = 0; i < td.split.test.size(); ++i) {
        const int task = td.split.test[i];
        base.split = "test";
        base.task = td.data.tasks[static_cast<std::size_t>(task)].name;
        Score(td, base, task, RawModel(in.preprocess, m.test[i]));
      }
    if (models && (m.model || !m.report.is_null()))
      models->emplace_back(method + "_trial" + std::to_string(td.trial) + ".json",
                           SupervisedModelJson(method, td.trial, td.config, in, m,
                                               td.train_names, td.test_names));
    tick(1);
  }
}

std::vector<int> AllPositions(std::size_t n) {
  std::vector<int> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<int>(i);
  return v;
}

// The first `count` distinct training tasks of the stream (positions).
std::vector<int> FirstSeen(const std::vector<int>& stream, int count) {
  std::vector<int> seen;
  std::set<int> in;
  for (int pos : stream) {
    if (static_cast<int>(seen.size()) == count) break;
    if (in.insert(pos).second) seen.push_back(pos);
  }
  std::sort(seen.begin(), seen.end());
  return seen;
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

int FitsPerPass(const SupervisedConfig& c) { return static_cast<int>(c.methods.size()); }

}  // namespace

std::uint64_t SupervisedTrialWork(const SupervisedConfig& config, const SupervisedData&) {
  std::uint64_t passes = 0;
  if (Selected(config, "learning") || Selected(config, "zero_shot")) ++passes;
  if (Selected(config, "sample_efficiency")) passes += config.sample_efficiency.n.size();
  if (Selected(config, "tasks_seen")) passes += config.tasks_seen.fractions.size();
  return std::max<std::uint64_t>(1, passes * static_cast<std::uint64_t>(FitsPerPass(config)));
}

SupervisedTrialResult RunSupervisedTrial(const SupervisedConfig& config,
                                         const SupervisedData& data,
                                         const SyntheticTruth* truth, int trial,
                                         const Tick& tick) {
  const auto start = std::chrono::steady_clock::now();
  TrialData td{config, data, truth, trial, SplitTrial(config, data, trial), {}, {}, {}, {}, {}, {}};
  for (std::size_t t = 0; t < data.tasks.size(); ++t)
    td.eval.push_back(SubsetRows(data.tasks[t], td.split.eval_rows[t]));
  td.train_phi = DescriptorFeatures(config.descriptor, data, td.split.train, td.split.train);
  td.test_phi = DescriptorFeatures(config.descriptor, data, td.split.train, td.split.test);
  for (int t : td.split.train) td.train_names.push_back(data.tasks[static_cast<std::size_t>(t)].name);
  for (int t : td.split.test) td.test_names.push_back(data.tasks[static_cast<std::size_t>(t)].name);
  SupervisedTrialResult out;
  out.trial = trial;
  out.models.emplace_back("split_trial" + std::to_string(trial) + ".json",
                          SplitJson(trial, data, td.split));
  const std::vector<int> all = AllPositions(td.split.train.size());
  const bool learning = Selected(config, "learning"), zero_shot = Selected(config, "zero_shot");
  if (learning || zero_shot)
    ScoreMethods(td, "learning_zero_shot", all, kAllSamples, learning, zero_shot, tick,
                 &out.models);
  out.timings["learning_zero_shot"] = Seconds(start);
  auto stage = std::chrono::steady_clock::now();
  if (Selected(config, "sample_efficiency"))
    for (double n : config.sample_efficiency.n)
      ScoreMethods(td, "sample_efficiency", all, static_cast<int>(n), true, true, tick, nullptr);
  out.timings["sample_efficiency"] = Seconds(stage);
  stage = std::chrono::steady_clock::now();
  if (Selected(config, "tasks_seen"))
    for (int count : TasksSeenCounts(config.tasks_seen, static_cast<int>(all.size())))
      ScoreMethods(td, "tasks_seen", FirstSeen(td.split.stream, count), kAllSamples, false, true,
                   tick, nullptr);
  out.timings["tasks_seen"] = Seconds(stage);
  // The one fit of learning and zero_shot writes rows of both experiments.
  for (SupervisedRow& r : td.rows)
    if (r.experiment == "learning_zero_shot") r.experiment = r.split == "train" ? "learning" : "zero_shot";
  out.rows = std::move(td.rows);
  return out;
}

json SupervisedTrialToJson(const SupervisedTrialResult& r) {
  json models = json::array();
  for (const auto& [file, model] : r.models) models.push_back({{"file", file}, {"model", model}});
  return {{"trial", r.trial},
          {"tables", {{SupervisedRow::kFile, TableToJson(r.rows)}}},
          {"models", models},
          {"timings", r.timings}};
}

SupervisedTrialResult SupervisedTrialFromJson(const json& j) {
  SupervisedTrialResult r;
  r.trial = j.at("trial").get<int>();
  r.rows = TableFromJson<SupervisedRow>(j.at("tables").at(SupervisedRow::kFile));
  if (!j.at("models").is_array()) throw std::runtime_error("'models' is not a list");
  for (const auto& m : j.at("models"))
    r.models.emplace_back(m.at("file").get<std::string>(), m.at("model"));
  r.timings = j.at("timings");
  if (!r.timings.is_object()) throw std::runtime_error("'timings' is not an object");
  for (const auto& [stage, seconds] : r.timings.items())
    if (!seconds.is_number()) throw std::runtime_error("'timings' of " + stage + " is not a number");
  return r;
}

}  // namespace tadell
