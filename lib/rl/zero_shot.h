// Experiment `zero_shot` (docs/method.md, section 6.5; Figure 3a): the reward of
// each method's zero-shot policy on every test task (pg: theta_init; lqr:
// the task's LQR controller) and its jumpstart over theta_init, with the
// same measurement streams for every method (common random numbers), and
// the spectral radius of each policy's closed loop on the task's sampled
// linearisation (control/stability.h). Rows: zero_shot.csv.
#pragma once

#include "rl/experiment.h"

namespace tadell {

void RegisterZeroShot(ExperimentRegistry& registry);

}  // namespace tadell
