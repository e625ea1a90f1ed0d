// Experiment `learning` (docs/method.md, section 6.4; Figure 1): PG on every
// training task from each method's policy after the lifelong phase,
// evaluation.iterations iterations; the LQR reference at iteration 0 only
// (a fixed controller, not a learner). Rows: curves.csv, phase learning.
#pragma once

#include "rl/experiment.h"

namespace tadell {

void RegisterLearning(ExperimentRegistry& registry);

}  // namespace tadell
