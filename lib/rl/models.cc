#include "rl/models.h"

#include <map>
#include <utility>

#include "control/stability.h"
#include "learners/model_json.h"
#include "sparse/basis.h"

namespace tadell {

std::vector<CurveSet> CurveSets(const std::vector<CurveRow>& rows, int trials) {
  std::vector<CurveSet> sets;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (const CurveRow& row : rows) {
    auto [it, added] = index.emplace(std::make_pair(row.phase, row.method), sets.size());
    if (added)
      sets.push_back(
          {row.phase, row.method, std::vector<std::vector<std::vector<double>>>(trials)});
    auto& trial = sets[it->second].values.at(static_cast<std::size_t>(row.trial));
    if (trial.size() <= static_cast<std::size_t>(row.task)) trial.resize(row.task + 1);
    auto& task = trial[row.task];
    if (task.size() <= static_cast<std::size_t>(row.iteration)) task.resize(row.iteration + 1);
    task[row.iteration] = row.reward;
  }
  return sets;
}

std::vector<ZeroShotScore> ZeroShotScores(const std::vector<ZeroShotRow>& rows) {
  std::vector<ZeroShotScore> out;
  out.reserve(rows.size());
  for (const ZeroShotRow& r : rows)
    out.push_back({r.method, r.trial, r.task, r.reward, r.jumpstart,
                   r.spectral_radius >= kUnstableSpectralRadius});
  return out;
}

nlohmann::json Coherence(const LearnedModel& model, int trial) {
  nlohmann::json j = {
      {"trial", trial}, {"L", MutualCoherence(model.l)}, {"D", nullptr}, {"K", nullptr}};
  if (model.d.size() > 0) {
    Eigen::MatrixXd k(model.l.rows() + model.d.rows(), model.l.cols());
    k << model.l, model.d;
    j["D"] = MutualCoherence(model.d);
    j["K"] = MutualCoherence(k);
  }
  return j;
}

nlohmann::json ModelJson(const std::string& method, int trial, const LearnedModel& model,
                         const ExperimentConfig& config, const std::vector<Presentation>& stream,
                         const std::vector<Eigen::VectorXd>& train_phi,
                         const std::vector<Eigen::VectorXd>& test_phi,
                         const std::vector<ZeroShotPolicy>* zero_shot) {
  // The latest presentation of each task holds the alpha and Gamma of its
  // latest contribution to the bases.
  std::map<int, const Presentation*> latest;
  for (const Presentation& p : stream) latest[p.task] = &p;
  nlohmann::json train = nlohmann::json::array();
  for (const auto& [task, s] : model.codes) {
    const Presentation& p = *latest.at(task);
    nlohmann::json t = {{"task", task},
                        {"alpha", VectorJson(p.alpha)},
                        {"gamma", MatrixJson(p.gamma)},
                        {"phi", VectorJson(train_phi.at(task))},
                        {"s", VectorJson(s)},
                        {"theta", VectorJson(model.l * s)}};
    if (auto it = model.rhos.find(task); it != model.rhos.end()) t["rho"] = it->second;
    train.push_back(t);
  }
  nlohmann::json j = {{"method", method},
                      {"trial", trial},
                      {"k", model.l.cols()},
                      {"mu", model.mu},
                      {"zero_shot_mu", model.zero_shot_mu},
                      {"lambda", model.lambda},
                      {"L", MatrixJson(model.l)},
                      {"train", train},
                      {"gamma_weight", ToString(config.pg.gamma_weight)},
                      {"hessian_horizon", config.pg.hessian_horizon > 0 ? config.pg.hessian_horizon
                                                                        : config.domain.horizon}};
  if (model.d.size() > 0) {
    j["D"] = MatrixJson(model.d);
    j["descriptor_constant"] = config.descriptor.constant;
    j["rho_auto"] = model.rho_auto;
    j["rho_scale"] = model.rho_scale;
    j["zero_shot_guard"] = ToString(model.zero_shot_guard);
  }
  if (!model.objective.empty()) j["objective"] = model.objective;
  if (zero_shot) {
    nlohmann::json test = nlohmann::json::array();
    for (std::size_t t = 0; t < zero_shot->size(); ++t) {
      const ZeroShotPolicy& z = (*zero_shot)[t];
      test.push_back({{"task", t},
                      {"phi", VectorJson(test_phi.at(t))},
                      {"s", VectorJson(z.code)},
                      {"theta", VectorJson(z.theta)}});
      // With a zero-shot guard: Alg. 2's code before it.
      if (z.unguarded_code.size() > 0) test.back()["s_unguarded"] = VectorJson(z.unguarded_code);
    }
    j["test"] = test;
  }
  return j;
}

}  // namespace tadell
