// The runtime experiment (SPEC section 5, step 7; Figure 2): per-task CPU
// time of TaDeLL (sessions plus updates) and of Sinapov et al. (pairwise
// transferability plus regression) for growing numbers of tasks, each
// measured on one thread with that thread's CPU clock, with the same code
// paths as a normal run (MakeLearners).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/experiment.h"
#include "experiment/protocol.h"
#include "experiment/rows.h"

namespace tadell {

// Times both methods on the first n training tasks of trial `trial`, for
// every n of runtime.tasks. Each task is presented once (a random order),
// so the per-task time measures the algorithm, not the revisits of the
// coverage schedule (whose presentations per task grow like ln n). The
// numbers n run on up to `threads` threads, one n per thread at a time; a
// measurement includes only the CPU time of its own thread, so it does not
// depend on `threads` beyond what the cores share (caches, memory).
std::vector<RuntimeRow> RunRuntime(const ExperimentConfig& config, int trial,
                                   const TrialTasks& tasks, int threads,
                                   const std::function<void(std::uint64_t)>& progress);

// Per method and n: mean and s.e. of seconds_per_task; the Sinapov/TaDeLL ratio.
nlohmann::json RuntimeSummary(const std::vector<RuntimeRow>& rows);

// The experiment `runtime` (rows: runtime.csv); it runs last in a trial, on
// the unit's one thread, and times with that thread's CPU clock, so units
// running side by side (--threads N) do not disturb each other's times.
void RegisterRuntime(ExperimentRegistry& registry);

}  // namespace tadell
