// Warnings for a config whose selected experiments have little or nothing
// to compute with its methods (a researcher should hear it before
// the run, not find an empty file after it).
#pragma once

#include <string>
#include <vector>

namespace tadell {

struct ExperimentConfig;  // config.h

// One sentence per selected experiment that will record nothing, or only
// the theta_init baseline, with these methods and settings.
std::vector<std::string> NothingToComputeWarnings(const ExperimentConfig& config);

}  // namespace tadell
