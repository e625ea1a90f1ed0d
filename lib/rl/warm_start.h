// Experiment `warm_start` (docs/method.md, section 6.6; Figures 3b-d, 4): PG on
// every test task from each zero-shot policy (pg: from theta_init),
// warm_start.iterations iterations; the LQR reference at iteration 0 only.
// Rows: curves.csv, phase warm_start.
#pragma once

#include "rl/experiment.h"

namespace tadell {

void RegisterWarmStart(ExperimentRegistry& registry);

}  // namespace tadell
