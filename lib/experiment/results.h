// The result files of a run (docs/results.md documents every column).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "domains/domain.h"
#include "experiment/protocol.h"

namespace tadell {

// The learning curves of one phase and method: values[trial][task][iteration].
struct CurveSet {
  std::string phase;
  std::string method;
  std::vector<std::vector<std::vector<double>>> values;
};

// tasks.csv: trial,split,task,<parameters>,x0_<state>...
std::string TasksCsv(const DomainSpec& spec, const std::vector<TrialTasks>& trials);

// curves.csv: phase,method,trial,task,iteration,reward (long format).
std::string CurvesCsv(const std::vector<CurveSet>& curves);

// sessions.csv: trial,presentation,task,visit,reward_first,reward_last.
std::string SessionsCsv(const std::vector<std::vector<Presentation>>& streams);

// summary.json: per phase and method, the across-trial mean and standard
// error of the per-trial task-mean reward, at the first and last iteration
// and at every iteration.
nlohmann::json Summary(const std::string& name, const std::string& domain, int trials,
                       const std::vector<CurveSet>& curves);

// JSON text with a trailing newline; NaN becomes null.
std::string DumpJson(const nlohmann::json& j);

}  // namespace tadell
