// `tadell tune` of a supervised config (supervised/family.h): the plan
// fixes the tuning split and experiments, its axes are k, mu, lambda over
// tune.methods then the base learner's penalty, an axis may not set what
// the tune sets, and the score is the mean of the learning and zero-shot
// parts of a summary (a hand-written one).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/check.h"
#include "supervised/family.h"

namespace tadell {
namespace {

std::string WriteConfig(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("tadell_supervised_tune_" + std::to_string(::testing::UnitTest::GetInstance()
                                                                    ->random_seed()) +
                     ".yaml");
  std::ofstream(path) << text;
  return path.string();
}

const char* kConfig = R"(family: supervised
methods: [single_task, ella, tadell, pooled]
tune: {k: [1, 2], mu: [0.1], lambda: [], beta: [0.01, 1], methods: [ella, tadell], trials: 3}
)";

TEST(SupervisedTune, ThePlanFixesTheSplitAndSweepsTheGridThenThePenalty) {
  const std::string file = WriteConfig(kConfig);
  const SweepPlan plan = SupervisedTunePlan(file, {}, "");
  EXPECT_EQ(plan.fixed, (std::vector<std::string>{
                            "tuning=true", "experiments=[learning, zero_shot]", "trials=3"}));
  ASSERT_EQ(plan.axes.size(), 3u);
  EXPECT_EQ(plan.axes[0].keys, (std::vector<std::string>{"ella.k", "tadell.k"}));
  EXPECT_EQ(plan.axes[1].name, "mu");
  EXPECT_EQ(plan.axes[2].keys, (std::vector<std::string>{"base.beta"}));
  EXPECT_EQ(plan.points.size(), 4u);  // 2 k x 1 mu x 2 beta
  EXPECT_THROW(SupervisedTunePlan(file, {"trials=1,2"}, ""), InputError);
  std::filesystem::remove(file);
}

TEST(SupervisedTune, TheScoreIsTheMeanOfTheLearningAndZeroShotParts) {
  SupervisedConfig config;
  config.methods = {"single_task", "ella", "tadell", "pooled"};
  auto cell = [](double v) { return nlohmann::json{{"auc", {{"mean", v}}}}; };
  const nlohmann::json summary = {
      {"phases",
       {{"learning", {{"single_task", cell(0.5)}, {"ella", cell(0.6)}, {"tadell", cell(0.7)}}}}},
      {"zero_shot",
       {{"single_task", {{"reward", {{"mean", 0.9}}}}},
        {"tadell", {{"reward", {{"mean", 0.4}}}}},
        {"pooled", {{"reward", {{"mean", 0.2}}}}}}}};
  const TuneScore s = SupervisedScore(summary, config);
  // single_task's zero-shot row is the reference, not a part.
  ASSERT_EQ(s.parts.size(), 5u);
  EXPECT_DOUBLE_EQ(s.score, (0.5 + 0.6 + 0.7 + 0.4 + 0.2) / 5);
  EXPECT_THROW(SupervisedScore(nlohmann::json::object(), config), InputError);
}

}  // namespace
}  // namespace tadell
