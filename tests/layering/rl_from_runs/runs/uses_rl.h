// Not compiled: the `layering_catches_rl_include_from_runs` test runs the
// layering check on this directory and expects it to report this include
// (the run machinery may not include the RL protocol, only the interface of
// runs/family.h that the RL protocol implements).
#pragma once

#include "rl/config.h"
