// Experiment `policies` (Figure 7): every learned policy of a trial, for the
// scatter of its first two parameters: on each training task its latest
// alpha (PG after the sessions) and each learner's theta (pg excluded: it is
// theta_init), on each test task each zero-shot policy; the LQR policies
// beside them; each with the spectral radius of its closed loop on its task's
// sampled linearisation (control/stability.h). Rows: policies.csv.
#pragma once

#include "rl/experiment.h"

namespace tadell {

void RegisterPolicies(ExperimentRegistry& registry);

}  // namespace tadell
