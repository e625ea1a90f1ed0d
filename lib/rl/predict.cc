#include "rl/predict.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "core/check.h"
#include "core/files.h"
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

}  // namespace

json Predict(const PredictRequest& request) {
  const fs::path model_path(request.model);
  std::error_code ec;
  if (!fs::is_regular_file(model_path, ec))
    throw InputError("--model " + request.model + ": no such file");
  const fs::path run_dir = model_path.parent_path().parent_path();
  const fs::path config_path = run_dir / "config.yaml";
  if (model_path.parent_path().filename() != "models" || !fs::is_regular_file(config_path, ec))
    throw InputError("--model " + request.model +
                     ": not in the models/ directory of a tadell run (no " +
                     config_path.string() + ")");
  json model;
  try {
    model = json::parse(ReadFile(model_path));
  } catch (const json::exception& e) {
    throw InputError("--model " + request.model + ": not JSON (" + e.what() + ")");
  }
  const std::string file = request.model;
  if (!model.is_object() || !model.contains("method") || !model.contains("trial") ||
      !model.contains("L"))
    throw InputError(file + ": not a saved model of a dictionary method (no method, trial, L)");
  const std::string method = model["method"].is_string() ? model["method"].get<std::string>() : "";
  if (!model.contains("D") || !model.contains("zero_shot_mu"))
    throw InputError(file + ": the " + method +
                     " model has no descriptor basis D; zero-shot needs tadell or tademtl");
  if (!model["trial"].is_number_integer() || !model["zero_shot_mu"].is_number())
    throw InputError(file + ": 'trial' or 'zero_shot_mu' is not a number");
  const int trial = model["trial"].get<int>();
  const Eigen::MatrixXd l = PredictMatrix(model["L"], "L", file);
  const Eigen::MatrixXd d = PredictMatrix(model["D"], "D", file);
  const double mu0 = model["zero_shot_mu"].get<double>();

  // The run's own config and descriptor map (fitted on the trial's training
  // tasks, exactly as the trial did).
  const ExperimentConfig config = EffectiveConfig(LoadExperimentConfig(config_path.string(), {}));
  if (trial < 0 || trial >= config.trials)
    throw InputError(file + ": trial " + std::to_string(trial) + " is not a trial of " +
                     config_path.string());
  const DictionaryOptions* options = TunedOptions(config.method_options, method);
  if (options == nullptr)
    throw InputError(file + ": method '" + method + "' has no dictionary options");
  const Domain& domain = GetDomain(config.domain.name);
  const DomainSpec& spec = domain.spec();
  if (l.rows() != spec.policy_dim() || l.cols() != d.cols())
    throw InputError(file + ": L is " + std::to_string(l.rows()) + " x " +
                     std::to_string(l.cols()) + ", D has " + std::to_string(d.cols()) +
                     " columns; the run's domain " + spec.name + " has d = " +
                     std::to_string(spec.policy_dim()));
  const TrialTasks tasks = SampleTrialTasks(config, trial);
  const DescriptorMap descriptors(spec, config.descriptor, tasks.train);
  if (descriptors.dim() != d.rows())
    throw InputError(file + ": D has " + std::to_string(d.rows()) +
                     " rows, the run's descriptor " + std::to_string(descriptors.dim()));
  // The constant feature the model was trained with (models record it since
  // version 0.3.0): a config.yaml edited since would give another phi.
  if (model.contains("descriptor_constant") &&
      (!model["descriptor_constant"].is_number() ||
       model["descriptor_constant"].get<double>() != config.descriptor.constant))
    throw InputError(file + ": the model was trained with descriptor_constant " +
                     model["descriptor_constant"].dump() + ", the run's " + config_path.string() +
                     " has descriptor.constant " + PredictNumber(config.descriptor.constant));

  // The task: every parameter of the domain, each once, finite and (with a
  // warning-free contract) inside its sampling range.
  const auto named = ParseNamedNumbers(request.task, "--task");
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
  Task task;
  std::string missing;
  json task_json = json::object();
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
    task_json[p.name] = it->second;
  }
  if (!missing.empty())
    throw InputError("--task: missing parameter(s) of domain '" + spec.name + "': " + missing);

  const Eigen::VectorXd phi = descriptors.Phi(task);
  const ZeroShotPolicy z = ZeroShotFromBases(l, d, phi, mu0, options->lasso);
  json out = {{"model", request.model},      {"method", method}, {"trial", trial},
              {"domain", spec.name},         {"task", task_json}, {"phi", PredictArray(phi)},
              {"code", PredictArray(z.code)}, {"theta", PredictArray(z.theta)}};
  if (!request.simulate) return out;

  // The rollout, as `tadell simulate` would do it with the run's reward.
  Eigen::VectorXd x0(spec.state_dim());
  if (request.x0.empty()) {
    for (int i = 0; i < spec.state_dim(); ++i)
      x0[i] = 0.5 * (spec.start_box[static_cast<std::size_t>(i)].lo +
                     spec.start_box[static_cast<std::size_t>(i)].hi);
  } else {
    const std::vector<double> v = ParseNumbers(request.x0, "--x0");
    if (static_cast<int>(v.size()) != spec.state_dim())
      throw InputError("--x0: " + std::to_string(v.size()) + " numbers, domain '" + spec.name +
                       "' has " + std::to_string(spec.state_dim()) + " state coordinates");
    for (int i = 0; i < spec.state_dim(); ++i) {
      if (!std::isfinite(v[static_cast<std::size_t>(i)]))
        throw InputError("--x0: entry " + std::to_string(i) + " is not finite");
      x0[i] = v[static_cast<std::size_t>(i)];
    }
  }
  if (request.steps < 0) throw InputError("--steps must be a positive integer");
  if (!std::isfinite(request.sigma) || request.sigma < 0)
    throw InputError("--sigma must be a finite number >= 0");
  const int steps = request.steps > 0 ? request.steps : config.domain.horizon;
  task.x0 = x0;
  RewardOptions reward;
  reward.action_cost = config.domain.action_cost;
  reward.fail_reward = config.domain.fail_reward;
  Rng rng(request.seed);
  const Trajectory t = domain.SimulatePolicy(task, x0, z.theta, request.sigma, steps, reward, rng);
  out["simulate"] = {{"x0", PredictArray(x0)},
                     {"steps", steps},
                     {"sigma", request.sigma},
                     {"seed", request.seed},
                     {"average_reward", t.rewards.mean()},
                     {"failed_at", t.failed_at >= 0 ? json(t.failed_at) : json()}};
  return out;
}

}  // namespace tadell
