#include "supervised/models.h"

#include "learners/model_json.h"

namespace tadell {

namespace {

nlohmann::json Names(const SupervisedData& data, const std::vector<int>& tasks) {
  nlohmann::json a = nlohmann::json::array();
  for (int t : tasks) a.push_back(data.tasks[static_cast<std::size_t>(t)].name);
  return a;
}

}  // namespace

nlohmann::json SupervisedModelJson(const std::string& method, int trial,
                                   const SupervisedConfig& config, const MethodInputs& in,
                                   const MethodModels& models,
                                   const std::vector<std::string>& train_names,
                                   const std::vector<std::string>& test_names) {
  if (!models.model) {
    // A learner without bases (descriptor_ridge): its report, as the RL
    // family saves it (scripts/check_descriptor_ridge.py reads both).
    nlohmann::json j = models.report;
    j["method"] = method;
    j["trial"] = trial;
    j["preprocess"] = PreprocessJson(in.preprocess);
    nlohmann::json test = nlohmann::json::array();
    for (std::size_t t = 0; t < models.zero_shot.size(); ++t)
      test.push_back({{"task", t},
                      {"task_name", test_names.at(t)},
                      {"phi", VectorJson(in.test_phi.at(t))},
                      {"theta", VectorJson(models.zero_shot[t].theta)}});
    if (!test.empty()) j["test"] = test;
    return j;
  }
  nlohmann::json j = {
      {"method", method}, {"trial", trial}, {"preprocess", PreprocessJson(in.preprocess)}};
  const LearnedModel& model = *models.model;
  nlohmann::json train = nlohmann::json::array();
  for (const auto& [task, s] : model.codes) {
    const auto p = static_cast<std::size_t>(task);
    nlohmann::json t = {{"task", task},
                        {"task_name", train_names.at(p)},
                        {"alpha", VectorJson(in.train_fits.at(p).alpha)},
                        {"gamma", MatrixJson(in.train_fits.at(p).gamma)},
                        {"phi", VectorJson(in.train_phi.at(p))},
                        {"s", VectorJson(s)},
                        {"theta", VectorJson(in.coupling_scale * (model.l * s))}};
    if (auto it = model.rhos.find(task); it != model.rhos.end()) t["rho"] = it->second;
    train.push_back(t);
  }
  j.update({{"k", model.l.cols()},
            {"mu", model.mu},
            {"zero_shot_mu", model.zero_shot_mu},
            {"lambda", model.lambda},
            {"L", MatrixJson(model.l)},
            {"train", train},
            {"problem", ToString(in.problem)}});
  if (model.d.size() > 0) {
    j["D"] = MatrixJson(model.d);
    j["descriptor_constant"] = config.descriptor.constant;
    j["rho_auto"] = model.rho_auto;
    j["rho_scale"] = model.rho_scale;
  }
  if (!model.objective.empty()) j["objective"] = model.objective;
  if (!models.zero_shot.empty()) {
    nlohmann::json test = nlohmann::json::array();
    for (std::size_t t = 0; t < models.zero_shot.size(); ++t)
      test.push_back({{"task", t},
                      {"task_name", test_names.at(t)},
                      {"phi", VectorJson(in.test_phi.at(t))},
                      {"s", VectorJson(models.zero_shot[t].code)},
                      {"theta", VectorJson(models.zero_shot[t].theta)}});
    j["test"] = test;
  }
  return j;
}

nlohmann::json SplitJson(int trial, const SupervisedData& data, const TrialSplit& split) {
  nlohmann::json rows = nlohmann::json::object();
  for (std::size_t t = 0; t < data.tasks.size(); ++t)
    rows[data.tasks[t].name] = {{"train", split.train_rows[t]}, {"eval", split.eval_rows[t]}};
  nlohmann::json stream = nlohmann::json::array();
  for (int pos : split.stream) stream.push_back(pos);
  return {{"trial", trial},
          {"train", Names(data, split.train)},
          {"tune", Names(data, split.tune)},
          {"test", Names(data, split.test)},
          {"stream", stream},
          {"rows", rows}};
}

}  // namespace tadell
