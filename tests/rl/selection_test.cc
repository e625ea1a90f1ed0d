// NothingToComputeWarnings: a warning exactly for the selected experiments
// that record nothing (or only the theta_init baseline) with the methods.
#include "rl/selection.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rl/config.h"

namespace tadell {
namespace {

bool AnyContains(const std::vector<std::string>& v, const std::string& text) {
  for (const auto& s : v)
    if (s.find(text) != std::string::npos) return true;
  return false;
}

TEST(NothingToComputeWarnings, TheShippedSmokeSelectionHasNone) {
  ExperimentConfig c;
  c.methods = {"pg", "pg_ella", "tadell", "go_mtl", "tademtl", "sinapov"};
  c.experiments = {"learning", "zero_shot", "warm_start", "runtime", "feature_subsets",
                   "train_tasks", "policies"};
  EXPECT_TRUE(NothingToComputeWarnings(c).empty());
}

TEST(NothingToComputeWarnings, ZeroShotAndWarmStartWithoutAZeroShotMethod) {
  ExperimentConfig c;
  c.methods = {"pg", "pg_ella"};
  c.experiments = {"learning", "zero_shot", "warm_start"};
  const auto w = NothingToComputeWarnings(c);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(AnyContains(w, "experiment 'zero_shot': none of the methods (pg, pg_ella)"));
  EXPECT_TRUE(AnyContains(w, "experiment 'warm_start'"));
  EXPECT_TRUE(AnyContains(w, "tadell"));  // names the methods that would
  // The same methods without those experiments: nothing to say.
  c.experiments = {"learning"};
  EXPECT_TRUE(NothingToComputeWarnings(c).empty());
}

TEST(NothingToComputeWarnings, EmptyListsOfTheSelectedStudiesOnly) {
  ExperimentConfig c;
  c.methods = {"pg", "tadell"};
  c.runtime.tasks.clear();
  c.studies.train_tasks.clear();
  c.experiments = {"learning"};
  EXPECT_TRUE(NothingToComputeWarnings(c).empty());  // not selected: silent
  c.experiments = {"learning", "runtime", "train_tasks"};
  const auto w = NothingToComputeWarnings(c);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_TRUE(AnyContains(w, "runtime.tasks is empty"));
  EXPECT_TRUE(AnyContains(w, "studies.train_tasks is empty"));
}

}  // namespace
}  // namespace tadell
