// The supervised trial protocol (supervised/protocol.h): the task split
// partitions the tasks, the sample split partitions each task's rows and
// is stratified by class, the stream presents every training task `passes`
// times, every draw is a function of (seed, trial) alone, and the
// descriptor features are standardised over the training tasks.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "supervised/protocol.h"
#include "supervised/summary.h"

namespace tadell {
namespace {

// `tasks` tasks of n = 20 + 3 t rows with labels 1 on every fourth row.
SupervisedData Data(int tasks, Problem problem) {
  SupervisedData data;
  data.problem = problem;
  for (int t = 0; t < tasks; ++t) {
    SupervisedTask task;
    task.id = t;
    task.name = "task" + std::to_string(t);
    const int n = 20 + 3 * t;
    task.x = Eigen::MatrixXd::Ones(n, 2);
    task.y = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i) {
      task.x(i, 0) = i;
      task.y(i) = i % 4 == 0 ? 1.0 : 0.0;
    }
    task.descriptor = Eigen::Vector2d(t, 2.0 * t * t);
    data.tasks.push_back(task);
  }
  return data;
}

SupervisedConfig Config() {
  SupervisedConfig c;
  c.split.train = 0.5;
  c.split.tune = 0.2;
  c.split.samples = 0.5;
  return c;
}

TEST(SupervisedProtocol, TheTaskSplitPartitionsTheTasks) {
  const SupervisedData data = Data(21, Problem::kRegression);
  const TrialSplit s = SplitTrial(Config(), data, 3);
  EXPECT_EQ(s.train.size(), 11u);  // round(0.5 * 21) = 11 (half away from zero)
  EXPECT_EQ(s.tune.size(), 4u);    // round(0.2 * 21) = 4
  EXPECT_EQ(s.test.size(), 6u);
  std::set<int> all(s.train.begin(), s.train.end());
  all.insert(s.tune.begin(), s.tune.end());
  all.insert(s.test.begin(), s.test.end());
  EXPECT_EQ(all.size(), 21u);
  EXPECT_TRUE(std::is_sorted(s.train.begin(), s.train.end()));
}

TEST(SupervisedProtocol, TuningUsesOnlyTheTuningTasks) {
  const SupervisedData data = Data(21, Problem::kRegression);
  SupervisedConfig c = Config();
  const TrialSplit plain = SplitTrial(c, data, 0);
  c.tuning = true;
  const TrialSplit tuning = SplitTrial(c, data, 0);
  std::set<int> used(tuning.train.begin(), tuning.train.end());
  used.insert(tuning.test.begin(), tuning.test.end());
  EXPECT_EQ(used, std::set<int>(plain.tune.begin(), plain.tune.end()));
  EXPECT_EQ(tuning.train.size(), 2u);  // the first half, rounded up, of 4
  EXPECT_EQ(tuning.test.size(), 2u);
}

TEST(SupervisedProtocol, TheSampleSplitIsAStratifiedPartition) {
  const SupervisedData data = Data(6, Problem::kClassification);
  const TrialSplit s = SplitTrial(Config(), data, 1);
  for (std::size_t t = 0; t < data.tasks.size(); ++t) {
    const auto& train = s.train_rows[t];
    const auto& eval = s.eval_rows[t];
    std::set<int> rows(train.begin(), train.end());
    rows.insert(eval.begin(), eval.end());
    const int n = static_cast<int>(data.tasks[t].y.size());
    ASSERT_EQ(static_cast<int>(rows.size()), n);
    ASSERT_EQ(static_cast<int>(train.size() + eval.size()), n);
    int positives = 0, train_positives = 0;
    for (int i = 0; i < n; ++i) positives += data.tasks[t].y(i) > 0.5;
    for (int i : train) train_positives += data.tasks[t].y(i) > 0.5;
    EXPECT_EQ(train_positives, static_cast<int>(std::lround(0.5 * positives))) << t;
    // The first two training rows are of different classes.
    EXPECT_NE(data.tasks[t].y(train[0]), data.tasks[t].y(train[1])) << t;
  }
}

TEST(SupervisedProtocol, EveryDrawIsAFunctionOfSeedAndTrial) {
  const SupervisedData data = Data(10, Problem::kRegression);
  SupervisedConfig c = Config();
  c.passes = 2;
  const TrialSplit a = SplitTrial(c, data, 2), b = SplitTrial(c, data, 2);
  EXPECT_EQ(a.train, b.train);
  EXPECT_EQ(a.train_rows, b.train_rows);
  EXPECT_EQ(a.stream, b.stream);
  const TrialSplit other = SplitTrial(c, data, 3);
  EXPECT_NE(a.train_rows, other.train_rows);
  // Each pass presents every training task once.
  ASSERT_EQ(a.stream.size(), 2 * a.train.size());
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> p(a.stream.begin() + pass * static_cast<long>(a.train.size()),
                       a.stream.begin() + (pass + 1) * static_cast<long>(a.train.size()));
    std::sort(p.begin(), p.end());
    for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(p[i], static_cast<int>(i));
  }
}

TEST(SupervisedProtocol, DescriptorsAreStandardisedOverTheTrainingTasks) {
  const SupervisedData data = Data(9, Problem::kRegression);
  SupervisedDescriptorOptions options;
  options.constant = 2.5;
  const std::vector<int> train = {0, 2, 3, 7};
  const auto phis = DescriptorFeatures(options, data, train, train);
  ASSERT_EQ(phis.size(), 4u);
  for (int e = 0; e < 2; ++e) {
    double mean = 0, square = 0;
    for (const auto& phi : phis) mean += phi(e) / 4.0;
    for (const auto& phi : phis) square += (phi(e) - mean) * (phi(e) - mean) / 4.0;
    EXPECT_NEAR(mean, 0.0, 1e-12);
    EXPECT_NEAR(square, 1.0, 1e-12);
  }
  for (const auto& phi : phis) EXPECT_EQ(phi(2), 2.5);
  options.transform = SupervisedDescriptorTransform::kRaw;
  options.constant = 0;
  const auto raw = DescriptorFeatures(options, data, train, {5});
  EXPECT_EQ(raw[0], data.tasks[5].descriptor);
}

TEST(SupervisedProtocol, AnEntryEqualOnEveryTrainingTaskIsOnlyCentred) {
  SupervisedData data = Data(4, Problem::kRegression);
  // 0.1 + 0.2 three times: equal doubles whose computed variance is not 0.
  for (int t = 0; t < 3; ++t) data.tasks[static_cast<std::size_t>(t)].descriptor(0) = 0.1 + 0.2;
  data.tasks[3].descriptor(0) = 1.3;
  SupervisedDescriptorOptions options;
  options.constant = 0;
  const auto phi = DescriptorFeatures(options, data, {0, 1, 2}, {3});
  EXPECT_NEAR(phi[0](0), 1.0, 1e-12);
}

TEST(SupervisedProtocol, TasksSeenCountsRoundAndKeepOneTask) {
  TasksSeenOptions o;
  o.fractions = {0.01, 0.5, 1.0};
  EXPECT_EQ(TasksSeenCounts(o, 15), (std::vector<int>{1, 8, 15}));
}

TEST(SupervisedSummary, CurveSetsAndZeroShotScoresComeFromTheRows) {
  std::vector<SupervisedRow> rows;
  auto add = [&](const std::string& exp, int trial, const std::string& split,
                 const std::string& task, const std::string& method, const std::string& n,
                 int seen, double value) {
    rows.push_back({exp, trial, split, task, method, n, seen, "auc", value});
  };
  add("zero_shot", 0, "test", "a", "single_task", "all", 4, 0.9);
  add("zero_shot", 0, "test", "a", "tadell", "all", 4, 0.7);
  add("sample_efficiency", 0, "train", "b", "ella", "10", 4, 0.6);
  add("sample_efficiency", 0, "train", "b", "ella", "5", 4, 0.5);
  add("tasks_seen", 1, "test", "a", "tadell", "all", 2, 0.4);
  add("tasks_seen", 1, "test", "a", "tadell", "all", 4, 0.8);
  const auto sets = SupervisedCurveSets(rows, "auc", 2);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].phase, "sample_efficiency");
  // Iterations in ascending n: 5 then 10.
  EXPECT_EQ(sets[0].values[0][0], (std::vector<double>{0.5, 0.6}));
  EXPECT_TRUE(sets[0].values[1].empty());
  EXPECT_EQ(sets[1].values[1][0], (std::vector<double>{0.4, 0.8}));
  const auto scores = SupervisedZeroShotScores(rows, "auc");
  ASSERT_EQ(scores.size(), 2u);
  EXPECT_EQ(scores[1].method, "tadell");
  EXPECT_NEAR(scores[1].jumpstart, 0.7 - 0.9, 1e-15);
  EXPECT_EQ(scores[0].jumpstart, 0.0);
}

}  // namespace
}  // namespace tadell
