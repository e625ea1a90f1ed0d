#include "families/families.h"

#include <yaml-cpp/yaml.h>

#include "config/loader.h"
#include "rl/family.h"
#include "rl/tune.h"
#include "supervised/family.h"

namespace tadell {

const FamilyRegistry& Families() {
  static const FamilyRegistry registry = [] {
    FamilyRegistry r("problem family");
    r.Add("rl", "lifelong reinforcement learning on the control domains (docs/method.md)",
          {/*load=*/LoadRlConfig, /*tune_plan=*/TunePlan});
    r.Add("supervised",
          "lifelong regression and classification with task descriptors (docs/supervised.md)",
          {/*load=*/LoadSupervisedRunConfig, /*tune_plan=*/SupervisedTunePlan});
    return r;
  }();
  return registry;
}

std::string FamilyOf(const std::string& file) {
  YAML::Node root;
  std::string problem;
  YAML::Mark mark;
  const std::string text = config::ReadConfigText(file, &problem, &mark);
  if (!problem.empty()) return "rl";  // the family's loader reports it, with its location
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return "rl";  // the family's loader reports the file's problem with its location
  }
  if (!root.IsMap() || !root["family"]) return "rl";
  const YAML::Node family = root["family"];
  const std::string name = family.IsScalar() ? family.Scalar() : "";
  if (!Families().Contains(name)) {
    const std::string where =
        file + ":" + std::to_string(family.Mark().line + 1) + ":" +
        std::to_string(family.Mark().column + 1);
    throw config::ConfigError({where + ": family: unknown problem family '" + name +
                               "'; known: " + Families().JoinedNames()});
  }
  return name;
}

std::unique_ptr<RunConfig> LoadAnyConfig(const std::string& file,
                                         const std::vector<std::string>& overrides) {
  return Families().Get(FamilyOf(file)).load(file, overrides);
}

SweepPlan AnyTunePlan(const std::string& file, const std::vector<std::string>& args,
                      const std::string& grid_file) {
  return Families().Get(FamilyOf(file)).tune_plan(file, args, grid_file);
}

}  // namespace tadell
