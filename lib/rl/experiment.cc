// The experiment registry: one registration per experiment, each in its own
// file pair.
#include "rl/experiment.h"

#include <algorithm>

#include "rl/learning.h"
#include "rl/policies.h"
#include "rl/runtime.h"
#include "rl/studies.h"
#include "rl/warm_start.h"
#include "rl/zero_shot.h"

namespace tadell {

const ExperimentRegistry& Experiments() {
  static const ExperimentRegistry registry = [] {
    ExperimentRegistry r("experiment");
    RegisterLearning(r);
    RegisterZeroShot(r);
    RegisterWarmStart(r);
    RegisterRuntime(r);
    RegisterFeatureSubsets(r);
    RegisterTrainTasks(r);
    RegisterPolicies(r);
    return r;
  }();
  return registry;
}

std::vector<const ExperimentRegistry::Entry*> ExperimentsInRunOrder() {
  std::vector<const ExperimentRegistry::Entry*> out;
  for (const auto& e : Experiments().entries()) out.push_back(&e);
  std::stable_sort(out.begin(), out.end(),
                   [](const auto* a, const auto* b) { return a->value.step < b->value.step; });
  return out;
}

}  // namespace tadell
