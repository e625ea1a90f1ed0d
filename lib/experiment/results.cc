#include "experiment/results.h"

#include <cmath>

#include "core/format.h"
#include "experiment/statistics.h"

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

std::string DumpJson(const nlohmann::json& j) { return j.dump(2) + "\n"; }

}  // namespace tadell
