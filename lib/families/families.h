// The problem families a config can belong to (docs/design.md, "Problem
// families"), by name: the RL protocol (lib/rl/, the default) and any other
// registered here. A config file names its family with a top-level
// `family:` key; a file without one is an RL config. `tadell list` prints
// them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/registry.h"
#include "runs/family.h"
#include "runs/sweep_plan.h"

namespace tadell {

struct FamilyInfo {
  ConfigLoader load;       // reads and validates a config of the family
  TunePlanner tune_plan;   // the plan of `tadell tune` for a config file
};

using FamilyRegistry = Registry<FamilyInfo>;
const FamilyRegistry& Families();

// The family a config file names (its top-level `family:`; "rl" without
// one). Throws config::ConfigError for a file that is not YAML or names no
// registered family.
std::string FamilyOf(const std::string& file);

// A config of any family (a ConfigLoader): FamilyOf(file)'s loader.
std::unique_ptr<RunConfig> LoadAnyConfig(const std::string& file,
                                         const std::vector<std::string>& overrides);

// The plan of `tadell tune` for a config of any family.
SweepPlan AnyTunePlan(const std::string& file, const std::vector<std::string>& args,
                      const std::string& grid_file);

}  // namespace tadell
