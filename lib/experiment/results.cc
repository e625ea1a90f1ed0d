#include "experiment/results.h"

#include <array>
#include <cmath>
#include <map>

#include "core/format.h"
#include "experiment/statistics.h"
#include "sparse/basis.h"

namespace tadell {

namespace {

nlohmann::json Number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

nlohmann::json ToJson(const MeanSe& s) {
  return {{"mean", Number(s.mean)}, {"se", Number(s.se)}, {"n", s.n}};
}

// Per-trial task-mean at iteration i.
std::vector<double> TrialMeans(const CurveSet& c, std::size_t i) {
  std::vector<double> out;
  for (const auto& trial : c.values) {
    if (trial.empty()) continue;
    double sum = 0;
    for (const auto& task : trial) sum += task.at(i);
    out.push_back(sum / static_cast<double>(trial.size()));
  }
  return out;
}

}  // namespace

std::string TasksCsv(const DomainSpec& spec, const std::vector<TrialTasks>& trials) {
  std::string out = "trial,split,task";
  for (const auto& p : spec.params) out += "," + p.name;
  for (const auto& s : spec.state_names) out += ",x0_" + s;
  out += "\n";
  for (std::size_t r = 0; r < trials.size(); ++r) {
    for (int s = 0; s < 3; ++s) {
      const auto& tasks = trials[r].Get(static_cast<Split>(s));
      for (std::size_t i = 0; i < tasks.size(); ++i) {
        out += std::to_string(r) + "," + kSplitNames[s] + "," + std::to_string(i);
        for (double v : tasks[i].params) {
          out += ",";
          AppendDouble(out, v);
        }
        for (Eigen::Index k = 0; k < tasks[i].x0.size(); ++k) {
          out += ",";
          AppendDouble(out, tasks[i].x0[k]);
        }
        out += "\n";
      }
    }
  }
  return out;
}

std::string CurvesCsv(const std::vector<CurveSet>& curves) {
  std::string out = "phase,method,trial,task,iteration,reward\n";
  for (const auto& c : curves) {
    const std::string prefix = c.phase + "," + c.method + ",";
    for (std::size_t r = 0; r < c.values.size(); ++r)
      for (std::size_t t = 0; t < c.values[r].size(); ++t)
        for (std::size_t i = 0; i < c.values[r][t].size(); ++i) {
          out += prefix;
          out += std::to_string(r) + "," + std::to_string(t) + "," + std::to_string(i) + ",";
          AppendDouble(out, c.values[r][t][i]);
          out += "\n";
        }
  }
  return out;
}

std::string SessionsCsv(const std::vector<std::vector<Presentation>>& streams) {
  std::string out = "trial,presentation,task,visit,reward_first,reward_last\n";
  for (std::size_t r = 0; r < streams.size(); ++r)
    for (std::size_t p = 0; p < streams[r].size(); ++p) {
      const Presentation& s = streams[r][p];
      out += std::to_string(r) + "," + std::to_string(p) + "," + std::to_string(s.task) + "," +
             std::to_string(s.visit) + ",";
      AppendDouble(out, s.reward_first);
      out += ",";
      AppendDouble(out, s.reward_last);
      out += "\n";
    }
  return out;
}

nlohmann::json Summary(const std::string& name, const std::string& domain, int trials,
                       const std::vector<CurveSet>& curves) {
  nlohmann::json phases = nlohmann::json::object();
  for (const auto& c : curves) {
    std::size_t iterations = 0;
    for (const auto& trial : c.values)
      for (const auto& task : trial) iterations = std::max(iterations, task.size());
    nlohmann::json entry;
    entry["iterations"] = iterations == 0 ? 0 : iterations - 1;
    if (iterations > 0) {
      entry["first"] = ToJson(ComputeMeanSe(TrialMeans(c, 0)));
      entry["last"] = ToJson(ComputeMeanSe(TrialMeans(c, iterations - 1)));
      nlohmann::json mean = nlohmann::json::array(), se = nlohmann::json::array();
      for (std::size_t i = 0; i < iterations; ++i) {
        const MeanSe s = ComputeMeanSe(TrialMeans(c, i));
        mean.push_back(Number(s.mean));
        se.push_back(Number(s.se));
      }
      entry["curve"] = {{"mean", mean}, {"se", se}};
    }
    phases[c.phase][c.method] = entry;
  }
  return {{"name", name},
          {"domain", domain},
          {"trials", trials},
          {"statistic",
           "per trial, the mean over tasks of the per-step reward; across trials, mean and "
           "standard error (ddof = 1)"},
          {"phases", phases}};
}

std::string ZeroShotCsv(const std::vector<ZeroShotRow>& rows) {
  std::string out = "trial,task,method,reward,jumpstart\n";
  for (const auto& row : rows) {
    out += std::to_string(row.trial) + "," + std::to_string(row.task) + "," + row.method + ",";
    AppendDouble(out, row.reward);
    out += ",";
    AppendDouble(out, row.jumpstart);
    out += "\n";
  }
  return out;
}

nlohmann::json ZeroShotSummary(const std::vector<ZeroShotRow>& rows) {
  // method -> trial -> (sum reward, sum jumpstart, count), in first-seen method order.
  std::vector<std::string> order;
  std::map<std::string, std::map<int, std::array<double, 3>>> acc;
  for (const auto& row : rows) {
    if (!acc.count(row.method)) order.push_back(row.method);
    auto& a = acc[row.method][row.trial];
    a[0] += row.reward;
    a[1] += row.jumpstart;
    a[2] += 1;
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& method : order) {
    std::vector<double> reward, jump;
    for (const auto& [trial, a] : acc[method]) {
      reward.push_back(a[0] / a[2]);
      jump.push_back(a[1] / a[2]);
    }
    out[method] = {{"reward", ToJson(ComputeMeanSe(reward))}, {"jumpstart", ToJson(ComputeMeanSe(jump))}};
  }
  return out;
}

nlohmann::json Coherence(const LearnedModel& model, int trial) {
  nlohmann::json j = {{"trial", trial}, {"L", MutualCoherence(model.l)}, {"D", nullptr}, {"K", nullptr}};
  if (model.d.size() > 0) {
    Eigen::MatrixXd k(model.l.rows() + model.d.rows(), model.l.cols());
    k << model.l, model.d;
    j["D"] = MutualCoherence(model.d);
    j["K"] = MutualCoherence(k);
  }
  return j;
}

namespace {
nlohmann::json VectorJson(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}
nlohmann::json MatrixJson(const Eigen::MatrixXd& m) {  // a list of rows
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(VectorJson(m.row(i).transpose()));
  return a;
}
}  // namespace

nlohmann::json ModelJson(const std::string& method, int trial, const LearnedModel& model,
                         const std::vector<Presentation>& stream,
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
                      {"train", train}};
  if (model.d.size() > 0) j["D"] = MatrixJson(model.d);
  if (!model.objective.empty()) j["objective"] = model.objective;
  if (zero_shot) {
    nlohmann::json test = nlohmann::json::array();
    for (std::size_t t = 0; t < zero_shot->size(); ++t)
      test.push_back({{"task", t},
                      {"phi", VectorJson(test_phi.at(t))},
                      {"s", VectorJson((*zero_shot)[t].code)},
                      {"theta", VectorJson((*zero_shot)[t].theta)}});
    j["test"] = test;
  }
  return j;
}

std::string DumpJson(const nlohmann::json& j) { return j.dump(2) + "\n"; }

}  // namespace tadell
