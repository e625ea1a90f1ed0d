// The runtime experiment (docs/method.md, section 6.7; Figure 2): per-task CPU
// time (of the one thread it runs on) of TaDeLL (sessions plus updates) and of Sinapov et al. (pairwise
// transferability plus regression) for growing numbers of tasks, on one
// thread, with the same code paths as a normal run (MakeLearners).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rl/experiment.h"
#include "rl/protocol.h"
#include "rl/rows.h"

namespace tadell {

// Times both methods on the first n training tasks of trial `trial`, for
// every n of runtime.tasks. Each task is presented once (a random order),
// so the per-task time measures the algorithm, not the revisits of the
// coverage schedule (whose presentations per task grow like ln n).
std::vector<RuntimeRow> RunRuntime(const ExperimentConfig& config, int trial,
                                   const TrialTasks& tasks,
                                   const std::function<void(std::uint64_t)>& progress);

// Per method and n: mean and s.e. of seconds_per_task; the Sinapov/TaDeLL ratio.
nlohmann::json RuntimeSummary(const std::vector<RuntimeRow>& rows);

// The experiment `runtime` (rows: runtime.csv); it runs last in a trial and
// on one thread, so nothing else of this process runs while it is timed.
void RegisterRuntime(ExperimentRegistry& registry);

}  // namespace tadell
