#include "rl/predict.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/check.h"
#include "core/files.h"
#include "core/format.h"
#include "core/rng.h"
#include "domains/domain.h"
#include "rl/config.h"
#include "rl/descriptors.h"
#include "rl/protocol.h"
#include "rl/simulate.h"
#include "rl/tune.h"
#include "learners/dictionary.h"

namespace tadell {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Eigen::MatrixXd PredictMatrix(const json& j, const std::string& what, const std::string& file) {
  if (!j.is_array() || j.empty() || !j[0].is_array())
    throw InputError(file + ": '" + what + "' is not a matrix (rows of numbers)");
  const auto rows = static_cast<Eigen::Index>(j.size());
  const auto cols = static_cast<Eigen::Index>(j[0].size());
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const json& row = j[static_cast<std::size_t>(r)];
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols)
      throw InputError(file + ": '" + what + "' row " + std::to_string(r) + " has " +
                       std::to_string(row.size()) + " entries, not " + std::to_string(cols));
    for (Eigen::Index c = 0; c < cols; ++c) {
      const json& v = row[static_cast<std::size_t>(c)];
      if (!v.is_number())
        throw InputError(file + ": '" + what + "' has a non-number at (" + std::to_string(r) +
                         ", " + std::to_string(c) + ")");
      m(r, c) = v.get<double>();
    }
  }
  return m;
}

std::string PredictNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

json PredictArray(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

// The run config.yaml of a model file RUN/models/<file>, or InputError when
// the file is missing or lies outside the models/ directory of a run.
fs::path RunConfigOf(const std::string& model_file) {
  const fs::path model_path(model_file);
  std::error_code ec;
  if (!fs::is_regular_file(model_path, ec))
    throw InputError("--model " + model_file + ": no such file");
  const fs::path run_dir = model_path.parent_path().parent_path();
  const fs::path config_path = run_dir / "config.yaml";
  if (model_path.parent_path().filename() != "models" || !fs::is_regular_file(config_path, ec))
    throw InputError("--model " + model_file +
                     ": not in the models/ directory of a tadell run (no " +
                     config_path.string() + ")");
  return config_path;
}

json ReadModelJson(const std::string& model_file) {
  try {
    return json::parse(ReadFile(fs::path(model_file)));
  } catch (const json::exception& e) {
    throw InputError("--model " + model_file + ": not JSON (" + e.what() + ")");
  }
}

// What Alg. 2's zero-shot step needs of a saved model: the bases L and D
// and the LASSO weight mu0.
struct SavedBases {
  std::string method;
  int trial = 0;
  Eigen::MatrixXd l, d;
  double mu0 = 0;
};

// `model`'s bases, or InputError naming what is missing or malformed.
SavedBases ReadSavedBases(const json& model, const std::string& file) {
  if (!model.is_object() || !model.contains("method") || !model.contains("trial") ||
      !model.contains("L"))
    throw InputError(file + ": not a saved model of a dictionary method (no method, trial, L)");
  SavedBases b;
  b.method = model["method"].is_string() ? model["method"].get<std::string>() : "";
  if (!model.contains("D") || !model.contains("zero_shot_mu"))
    throw InputError(file + ": the " + b.method +
                     " model has no descriptor basis D; zero-shot needs tadell or tademtl");
  if (!model["trial"].is_number_integer() || !model["zero_shot_mu"].is_number())
    throw InputError(file + ": 'trial' or 'zero_shot_mu' is not a number");
  b.trial = model["trial"].get<int>();
  b.l = PredictMatrix(model["L"], "L", file);
  b.d = PredictMatrix(model["D"], "D", file);
  b.mu0 = model["zero_shot_mu"].get<double>();
  // The LASSO weight of Alg. 2 (docs/method.md, section 5.1).
  if (!std::isfinite(b.mu0) || b.mu0 < 0)
    throw InputError(file + ": 'zero_shot_mu' is " + FormatDouble(b.mu0) +
                     "; it must be a number >= 0");
  return b;
}

// The training tasks' codes s(t) of a saved model (its `train` entries),
// which the zero-shot guard keeps the code within (zero_shot_guard.h).
std::map<int, Eigen::VectorXd> SavedTrainCodes(const json& model, const std::string& file) {
  if (!model.contains("train") || !model["train"].is_array())
    throw InputError(file + ": no 'train' list of training codes, which the zero-shot guard needs");
  std::map<int, Eigen::VectorXd> codes;
  for (std::size_t i = 0; i < model["train"].size(); ++i) {
    const json& t = model["train"][i];
    const std::string what = "train[" + std::to_string(i) + "].s";
    if (!t.is_object() || !t.contains("s")) throw InputError(file + ": no '" + what + "'");
    codes[static_cast<int>(i)] = PredictMatrix(json::array({t["s"]}), what, file).row(0).transpose();
  }
  return codes;
}

// L must be d x k for the run's domain, D must have L's k columns.
void CheckBasesShape(const SavedBases& b, const DomainSpec& spec, const std::string& file) {
  if (b.l.rows() != spec.policy_dim() || b.l.cols() != b.d.cols())
    throw InputError(file + ": L is " + std::to_string(b.l.rows()) + " x " +
                     std::to_string(b.l.cols()) + ", D has " + std::to_string(b.d.cols()) +
                     " columns; the run's domain " + spec.name + " has d = " +
                     std::to_string(spec.policy_dim()));
}

// The constant feature the model was trained with (models record it since
// version 0.3.0): a config.yaml edited since would give another phi.
void CheckDescriptorConstant(const json& model, const ExperimentConfig& config,
                             const fs::path& config_path, const std::string& file) {
  if (model.contains("descriptor_constant") &&
      (!model["descriptor_constant"].is_number() ||
       model["descriptor_constant"].get<double>() != config.descriptor.constant))
    throw InputError(file + ": the model was trained with descriptor_constant " +
                     model["descriptor_constant"].dump() + ", the run's " + config_path.string() +
                     " has descriptor.constant " + PredictNumber(config.descriptor.constant));
}

// `--task name=value,...` as name -> value: every name a parameter of the
// domain, each given once.
std::map<std::string, double> NamedTaskParams(const std::string& text, const DomainSpec& spec) {
  const auto named = ParseNamedNumbers(text, "--task");
  std::map<std::string, double> given;
  for (const auto& [name, value] : named) {
    bool known = false;
    for (const auto& p : spec.params) known = known || p.name == name;
    if (!known) {
      std::string names;
      for (const auto& p : spec.params) names += (names.empty() ? "" : ", ") + p.name;
      throw InputError("--task: domain '" + spec.name + "' has no parameter '" + name +
                       "'; its parameters are: " + names);
    }
    if (!given.emplace(name, value).second)
      throw InputError("--task: parameter '" + name + "' is given twice");
  }
  return given;
}

// The task: every parameter of the domain, each once, finite and (with a
// warning-free contract) inside its sampling range. `task_json` gets the
// parameters by name.
Task PredictTask(const std::string& text, const DomainSpec& spec, json* task_json) {
  const std::map<std::string, double> given = NamedTaskParams(text, spec);
  Task task;
  std::string missing;
  for (const auto& p : spec.params) {
    const auto it = given.find(p.name);
    if (it == given.end()) {
      missing += (missing.empty() ? "" : ", ") + p.name;
      continue;
    }
    if (!std::isfinite(it->second) || it->second < p.lo || it->second > p.hi)
      throw InputError("--task: " + p.name + " = " + PredictNumber(it->second) +
                       " is outside the domain's range [" + PredictNumber(p.lo) + ", " +
                       PredictNumber(p.hi) + "]");
    task.params.push_back(it->second);
    (*task_json)[p.name] = it->second;
  }
  if (!missing.empty())
    throw InputError("--task: missing parameter(s) of domain '" + spec.name + "': " + missing);
  return task;
}

// --x0 for --simulate: ds finite numbers, or the start box's centre.
Eigen::VectorXd PredictStartState(const std::string& text, const DomainSpec& spec) {
  Eigen::VectorXd x0(spec.state_dim());
  if (text.empty()) {
    for (int i = 0; i < spec.state_dim(); ++i)
      x0[i] = 0.5 * (spec.start_box[static_cast<std::size_t>(i)].lo +
                     spec.start_box[static_cast<std::size_t>(i)].hi);
    return x0;
  }
  const std::vector<double> v = ParseNumbers(text, "--x0");
  if (static_cast<int>(v.size()) != spec.state_dim())
    throw InputError("--x0: " + std::to_string(v.size()) + " numbers, domain '" + spec.name +
                     "' has " + std::to_string(spec.state_dim()) + " state coordinates");
  for (int i = 0; i < spec.state_dim(); ++i) {
    if (!std::isfinite(v[static_cast<std::size_t>(i)]))
      throw InputError("--x0: entry " + std::to_string(i) + " is not finite");
    x0[i] = v[static_cast<std::size_t>(i)];
  }
  return x0;
}

// The rollout of theta on `task`, as `tadell simulate` would do it with the
// run's reward: predict's "simulate" object.
json SimulatePrediction(const PredictRequest& request, const Domain& domain,
                        const ExperimentConfig& config, Task task, const Eigen::VectorXd& theta) {
  const Eigen::VectorXd x0 = PredictStartState(request.x0, domain.spec());
  if (request.steps && (*request.steps < 1 || *request.steps > kMaxSimulateSteps))
    throw InputError("--steps must be a whole number from 1 to " +
                     std::to_string(kMaxSimulateSteps) + ", got " +
                     std::to_string(*request.steps));
  if (!std::isfinite(request.sigma) || request.sigma < 0)
    throw InputError("--sigma must be a finite number >= 0");
  const int steps = request.steps ? *request.steps : config.domain.horizon;
  task.x0 = x0;
  RewardOptions reward;
  reward.action_cost = config.domain.action_cost;
  reward.fail_reward = config.domain.fail_reward;
  Rng rng(request.seed);
  const Trajectory t = domain.SimulatePolicy(task, x0, theta, request.sigma, steps, reward, rng);
  return {{"x0", PredictArray(x0)},
          {"steps", steps},
          {"sigma", request.sigma},
          {"seed", request.seed},
          {"average_reward", t.rewards.mean()},
          {"failed_at", t.failed_at >= 0 ? json(t.failed_at) : json()}};
}

}  // namespace

json Predict(const PredictRequest& request) {
  const fs::path config_path = RunConfigOf(request.model);
  const json model = ReadModelJson(request.model);
  const std::string file = request.model;
  const SavedBases bases = ReadSavedBases(model, file);

  // The run's own config and descriptor map (fitted on the trial's training
  // tasks, exactly as the trial did).
  const ExperimentConfig config = EffectiveConfig(LoadExperimentConfig(config_path.string(), {}));
  if (bases.trial < 0 || bases.trial >= config.trials)
    throw InputError(file + ": trial " + std::to_string(bases.trial) + " is not a trial of " +
                     config_path.string());
  const DictionaryOptions* options = TunedOptions(config.method_options, bases.method);
  if (options == nullptr)
    throw InputError(file + ": method '" + bases.method + "' has no dictionary options");
  const Domain& domain = GetDomain(config.domain.name);
  const DomainSpec& spec = domain.spec();
  CheckBasesShape(bases, spec, file);
  const TrialTasks tasks = SampleTrialTasks(config, bases.trial);
  const DescriptorMap descriptors(spec, config.descriptor, tasks.train);
  if (descriptors.dim() != bases.d.rows())
    throw InputError(file + ": D has " + std::to_string(bases.d.rows()) +
                     " rows, the run's descriptor " + std::to_string(descriptors.dim()));
  CheckDescriptorConstant(model, config, config_path, file);

  json task_json = json::object();
  const Task task = PredictTask(request.task, spec, &task_json);
  // Eq. 10 (docs/method.md, section 5.1): s~ = argmin ||phi - D s||^2 + mu0 ||s||_1,
  // theta~ = L s~.
  const Eigen::VectorXd phi = descriptors.Phi(task);
  // The run's zero-shot guard, on the saved training codes.
  std::map<int, Eigen::VectorXd> codes;
  if (options->zero_shot_guard != ZeroShotGuard::kNone) codes = SavedTrainCodes(model, file);
  const ZeroShotPolicy z = ZeroShotFromBases(bases.l, bases.d, phi, bases.mu0, options->lasso,
                                             options->zero_shot_guard, &codes);
  json out = {{"model", request.model},      {"method", bases.method}, {"trial", bases.trial},
              {"domain", spec.name},         {"task", task_json},      {"phi", PredictArray(phi)},
              {"code", PredictArray(z.code)}, {"theta", PredictArray(z.theta)}};
  if (!request.simulate) return out;
  out["simulate"] = SimulatePrediction(request, domain, config, task, z.theta);
  return out;
}

}  // namespace tadell
