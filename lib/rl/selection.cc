#include "rl/selection.h"

#include <algorithm>

#include "rl/config.h"
#include "rl/trial.h"
#include "learners/learner.h"

namespace tadell {

namespace {

bool SelectionHas(const std::vector<std::string>& v, const std::string& name) {
  return std::find(v.begin(), v.end(), name) != v.end();
}

std::string SelectionList(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

std::vector<std::string> NothingToComputeWarnings(const ExperimentConfig& config) {
  std::vector<std::string> out;
  const MethodSets sets = GetMethodSets(config);
  std::vector<std::string> zero_shot_capable;
  for (const auto& e : Methods().entries())
    if (e.value.zero_shot) zero_shot_capable.push_back(e.name);
  const std::string methods = SelectionList(config.methods);
  const auto& ex = config.experiments;
  if (SelectionHas(ex, "learning") && sets.curve.empty())
    out.push_back("experiment 'learning': none of the methods (" + methods +
                  ") has a learning curve; curves.csv gets no learning rows");
  for (const char* e : {"zero_shot", "warm_start"})
    if (SelectionHas(ex, e) && sets.zero_shot.empty())
      out.push_back(std::string("experiment '") + e + "': none of the methods (" + methods +
                    ") makes zero-shot policies (" + SelectionList(zero_shot_capable) +
                    "); only theta_init's " +
                    (std::string(e) == "zero_shot" ? "reward" : "curve") + " is recorded");
  if (SelectionHas(ex, "runtime") && config.runtime.tasks.empty())
    out.push_back("experiment 'runtime': runtime.tasks is empty; nothing is timed");
  for (const char* e : {"feature_subsets", "train_tasks"})
    if (SelectionHas(ex, e) && config.studies.methods.empty())
      out.push_back(std::string("experiment '") + e +
                    "': studies.methods is empty; the study has no rows");
  if (SelectionHas(ex, "train_tasks") && config.studies.train_tasks.empty())
    out.push_back("experiment 'train_tasks': studies.train_tasks is empty; the study has no rows");
  return out;
}

}  // namespace tadell
