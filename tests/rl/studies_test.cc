// The feature-subset study (rl/studies.h, docs/method.md, sections 6.8 and 8):
// with studies.subset_k: auto each subset's learner has k = |subset| + 1,
// which is the study run with `keep` and the methods' k set to that size,
// subset size by subset size; and the descriptor's constant reaches every
// subset's learner.
#include "rl/studies.h"

#include <algorithm>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "rl/config.h"
#include "rl/protocol.h"

namespace tadell {
namespace {

ExperimentConfig SubsetStudyConfig() {
  ExperimentConfig c;
  c.domain.name = "sm";
  c.domain.horizon = 30;
  c.tasks = {4, 0, 3};
  c.pg.trajectories = 5;
  c.session_iterations = 3;
  c.evaluation.episodes = 3;
  c.studies.methods = {"tadell", "tademtl"};
  c.experiments = {"feature_subsets"};
  return c;
}

// (variant, method, task) -> zero-shot reward.
using SubsetRewards = std::map<std::tuple<std::string, std::string, int>, double>;

SubsetRewards RunSubsetStudy(const ExperimentConfig& c) {
  const TrialTasks tasks = SampleTrialTasks(c, 0);
  const std::vector<Presentation> stream =
      RunSessions(c, 0, tasks.train, LifelongSchedule(c.seed, 0, c.tasks.train), 1, nullptr);
  const std::vector<double> baseline(tasks.test.size(), 0.0);
  SubsetRewards out;
  for (const StudyRow& r : FeatureSubsetStudy(c, 0, tasks, stream, baseline, 2))
    out[{r.variant, r.method, r.task}] = r.reward;
  return out;
}

int SubsetSize(const std::string& variant) {
  return 1 + static_cast<int>(std::count(variant.begin(), variant.end(), '+'));
}

TEST(FeatureSubsetStudy, AutoKIsTheSubsetSizePlusOne) {
  const ExperimentConfig auto_k = SubsetStudyConfig();
  ASSERT_EQ(auto_k.studies.subset_k, SubsetKRule::kAuto);
  const SubsetRewards with_auto = RunSubsetStudy(auto_k);
  ASSERT_EQ(with_auto.size(), 7u * 2u * 3u);  // 7 subsets of {m, d, k}, 2 methods, 3 test tasks
  int checked = 0, differ_from_k4 = 0;
  ExperimentConfig keep4 = auto_k;
  keep4.studies.subset_k = SubsetKRule::kKeep;
  const SubsetRewards with_k4 = RunSubsetStudy(keep4);
  for (int size = 1; size <= 3; ++size) {
    ExperimentConfig keep = auto_k;
    keep.studies.subset_k = SubsetKRule::kKeep;
    keep.method_options.tadell.k = size + 1;
    keep.method_options.tademtl.k = size + 1;
    const SubsetRewards with_keep = RunSubsetStudy(keep);
    for (const auto& [key, reward] : with_auto) {
      if (SubsetSize(std::get<0>(key)) != size) continue;
      EXPECT_EQ(reward, with_keep.at(key)) << std::get<0>(key) << " " << std::get<1>(key);
      differ_from_k4 += reward != with_k4.at(key);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 42);
  // keep uses the methods' k = 4 for every subset: different results for the
  // smaller subsets (the subset of all three features has k = 4 either way).
  EXPECT_GT(differ_from_k4, 0);
}

TEST(FeatureSubsetStudy, TheDescriptorConstantReachesEverySubset) {
  ExperimentConfig c = SubsetStudyConfig();
  c.studies.methods = {"tadell"};
  const SubsetRewards plain = RunSubsetStudy(c);
  c.descriptor.constant = 30.0;
  const SubsetRewards constant = RunSubsetStudy(c);
  std::map<std::string, bool> changed;
  for (const auto& [key, reward] : plain)
    changed[std::get<0>(key)] = changed[std::get<0>(key)] || reward != constant.at(key);
  ASSERT_EQ(changed.size(), 7u);
  for (const auto& [variant, differs] : changed) EXPECT_TRUE(differs) << variant;
}

}  // namespace
}  // namespace tadell
