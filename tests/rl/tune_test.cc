// `tadell tune` (docs/method.md, section 6.9): the grid expansion, the score of a
// hand-written summary against the formula worked by hand, the ordering and
// files, and a tiny end-to-end tune of configs/smoke.yaml that checks the
// best point round-trips as overrides and that no test task is ever touched.
#include "rl/tune.h"

#include "rl/family.h"
#include "runs/tune.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "config/loader.h"
#include "core/files.h"
#include "rl/config.h"
#include "runs/runner.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSmoke = std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml";

class TempDir {
 public:
  explicit TempDir(const std::string& label) {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() / ("tadell_tune_" + label + "_" + std::to_string(::getpid()) +
                                         "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

std::vector<std::vector<std::string>> ReadCsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ReadFile(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// ---------------------------------------------------------------- options

TEST(TuneOptions, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(TuneOptions{}.IsValid(&error)) << error;
  for (const std::string& m : TuneOptions{}.methods) {
    MethodOptions o;
    EXPECT_NE(TunedOptions(o, m), nullptr) << m;
  }
}

TEST(TuneOptions, EveryTunableMethodHasDictionaryOptionsAndNoOtherDoes) {
  MethodOptions o;
  EXPECT_EQ(TunedOptions(o, "pg_ella"), &o.pg_ella);
  EXPECT_EQ(TunedOptions(o, "tadell"), &o.tadell);
  EXPECT_EQ(TunedOptions(o, "go_mtl"), &o.go_mtl);
  EXPECT_EQ(TunedOptions(o, "tademtl"), &o.tademtl);
  EXPECT_EQ(TunedOptions(o, "sinapov"), nullptr);
  EXPECT_EQ(TunedOptions(o, "pg"), nullptr);
}

TEST(TuneOptions, IsValidRejectsFractionalKRepeatsAndNoMethods) {
  std::string error;
  TuneOptions t;
  t.k = {1, 2.5};
  EXPECT_FALSE(t.IsValid(&error));
  EXPECT_NE(error.find("tune.k"), std::string::npos) << error;
  t = TuneOptions{};
  t.mu = {1, 1};
  EXPECT_FALSE(t.IsValid(&error));
  EXPECT_NE(error.find("tune.mu"), std::string::npos) << error;
  t = TuneOptions{};
  t.methods = {};
  EXPECT_FALSE(t.IsValid(&error));
  EXPECT_NE(error.find("tune.methods"), std::string::npos) << error;
}

TEST(TuneOptions, LoaderRejectsMethodsWithoutKMuLambdaAndOutOfRangeValues) {
  auto error_of = [](const std::vector<std::string>& overrides) {
    try {
      LoadExperimentConfig(kSmoke, overrides);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of({"tune.methods=[tadell,sinapov]"}).find("tune.methods"), std::string::npos);
  EXPECT_NE(error_of({"tune.k=[0]"}).find("tune.k"), std::string::npos);
  EXPECT_NE(error_of({"tune.lambda=[0]"}).find("tune.lambda"), std::string::npos);
  EXPECT_NE(error_of({"tune.mu=[-1]"}).find("tune.mu"), std::string::npos);
  EXPECT_EQ(error_of({"tune.k=[1,3]", "tune.mu=[]", "tune.trials=1"}), "");
}

// ---------------------------------------------------------------- grid

// The point configs of a tune of configs/smoke.yaml with `args`.
std::vector<ExperimentConfig> PointConfigs(const SweepPlan& plan) {
  std::vector<ExperimentConfig> out;
  for (const auto& c : LoadPointConfigs(kSmoke, plan, LoadRlConfig))
    out.push_back(static_cast<const RlRunConfig&>(*c).config());
  return out;
}

TEST(TunePlan, IsTheProductInKMuLambdaOrderSetOnEveryTuneMethod) {
  const SweepPlan plan =
      TunePlan(kSmoke, {"tune.k=[1,3]", "tune.mu=[0.1,1,10]", "tune.lambda=[0.001,100]"}, "");
  ASSERT_EQ(plan.points.size(), 2u * 3u * 2u);
  const auto configs = PointConfigs(plan);
  std::size_t i = 0;
  for (int k : {1, 3})
    for (double mu : {0.1, 1.0, 10.0})
      for (double lambda : {0.001, 100.0}) {
        EXPECT_EQ(plan.points[i].index, i);
        for (const std::string& m : configs[i].tune.methods) {
          const DictionaryOptions* o = TunedOptions(configs[i].method_options, m);
          EXPECT_EQ(o->k, k) << m;
          EXPECT_EQ(o->mu, mu) << m;
          EXPECT_EQ(o->lambda, lambda) << m;
        }
        ++i;
      }
  EXPECT_EQ(plan.points[0].label, "k=1,mu=0.1,lambda=0.001");
  EXPECT_EQ(plan.points.back().label, "k=3,mu=10,lambda=100");
  std::set<std::string> labels;
  for (const auto& p : plan.points) labels.insert(p.label);
  EXPECT_EQ(labels.size(), plan.points.size());  // one directory per point
}

TEST(TunePlan, AnEmptyListIsNotTunedAndKeepsEachMethodsValue) {
  const SweepPlan plan =
      TunePlan(kSmoke,
               {"tune.k=[]", "tune.mu=[5,50]", "tune.lambda=[]", "tune.methods=[pg_ella,tadell]",
                "pg_ella.k=2", "tadell.k=3", "pg_ella.lambda=0.5", "tadell.lambda=0.5"},
               "");
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_EQ(plan.points[1].label, "mu=50");
  const auto configs = PointConfigs(plan);
  const ExperimentConfig& c = configs[1];
  EXPECT_EQ(c.method_options.pg_ella.k, 2);
  EXPECT_EQ(c.method_options.tadell.k, 3);
  EXPECT_EQ(c.method_options.pg_ella.mu, 50);
  EXPECT_EQ(c.method_options.tadell.mu, 50);
  EXPECT_EQ(c.method_options.tadell.lambda, 0.5);
  // Methods not in tune.methods are untouched.
  EXPECT_EQ(c.method_options.go_mtl.mu, ExperimentConfig().method_options.go_mtl.mu);

  // The csv shows the shared lambda and leaves the differing k empty.
  TuneRow row{plan.points[1], TuneColumns(c, plan, plan.points[1]), {-1.0, {{"pg_learning", -1.0}}}};
  EXPECT_EQ(TuneCsv({row}), "k,mu,lambda,score,pg_learning\n,50,0.5,-1,-1\n");
  // Nothing tuned: one point, the config itself.
  const SweepPlan none = TunePlan(kSmoke, {"tune.k=[]", "tune.mu=[]", "tune.lambda=[]"}, "");
  ASSERT_EQ(none.points.size(), 1u);
  EXPECT_EQ(none.points[0].label, "config");
}

TEST(TunePlan, RunsOnTheTuningTasksWithTheThreeExperimentsAndTuneTrials) {
  const std::vector<std::string> base = {"trials=7", "experiments=[learning, runtime]",
                                         "tune.k=[2]", "tune.mu=[0.25]", "tune.lambda=[4]"};
  std::vector<std::string> args = base;
  args.push_back("tune.trials=3");
  const auto configs = PointConfigs(TunePlan(kSmoke, args, ""));
  ASSERT_EQ(configs.size(), 1u);
  const ExperimentConfig& c = configs[0];
  EXPECT_TRUE(c.tuning);
  EXPECT_EQ(c.trials, 3);
  EXPECT_EQ(c.experiments, (std::vector<std::string>{"learning", "zero_shot", "warm_start"}));
  for (const std::string& m : c.tune.methods) {
    const DictionaryOptions* o = TunedOptions(c.method_options, m);
    EXPECT_EQ(o->k, 2) << m;
    EXPECT_EQ(o->mu, 0.25) << m;
    EXPECT_EQ(o->lambda, 4) << m;
  }
  args = base;
  args.push_back("tune.trials=0");
  EXPECT_EQ(PointConfigs(TunePlan(kSmoke, args, ""))[0].trials, 7);
}

TEST(TunePlan, ScorePgSweepsTheBaseLearnerOnSingleTaskPgAlone) {
  const SweepPlan plan = TunePlan(kSmoke,
                                  {"tune.score=pg", "tune.k=[]", "tune.mu=[]", "tune.lambda=[]",
                                   "pg.sigma=0.25,0.5", "pg.learning_rate=0.1|0.2"},
                                  "");
  ASSERT_EQ(plan.points.size(), 4u);
  EXPECT_EQ(plan.points[1].label, "pg.sigma=0.25,pg.learning_rate=0.2");
  const auto configs = PointConfigs(plan);
  EXPECT_EQ(configs[1].methods, (std::vector<std::string>{"pg"}));
  EXPECT_EQ(configs[1].experiments, (std::vector<std::string>{"learning"}));
  EXPECT_TRUE(configs[1].tuning);
  EXPECT_EQ(configs[1].pg.sigma, 0.25);
  EXPECT_EQ(configs[1].pg.learning_rate, 0.2);
  // The score is PG's mean curve alone.
  json summary;
  summary["phases"]["learning"]["pg"]["curve"]["mean"] = {-3.0, -1.0};
  const TuneScore s = ScoreSummary(summary, configs[1]);
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].first, "pg_learning");
  EXPECT_EQ(s.score, -2.0);
  // Errors: a pg score with a k grid; sweeping what the tune sets.
  auto error_of = [](const std::vector<std::string>& args) {
    try {
      TunePlan(kSmoke, args, "");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of({"tune.score=pg"}).find("tune.k=[]"), std::string::npos);
  EXPECT_NE(error_of({"trials=1,2"}).find("'trials' cannot be swept"), std::string::npos);
  EXPECT_NE(error_of({"tune.k=[1,2]", "tadell.k=3,4"}).find("tadell.k"), std::string::npos);
}

// ---------------------------------------------------------------- score

json Curve(std::vector<double> mean) {
  std::vector<double> se(mean.size(), 0.01);
  return {{"curve", {{"mean", mean}, {"se", se}}}};
}

json HandSummary() {
  json s;
  s["phases"]["learning"]["pg"] = Curve({-2.0, -1.0});
  s["phases"]["learning"]["pg_ella"] = Curve({-1.0, -0.5, 0.0});
  s["phases"]["learning"]["tadell"] = Curve({-0.8, -0.4});
  s["phases"]["warm_start"]["pg"] = Curve({-5.0});
  s["phases"]["warm_start"]["tadell"] = Curve({-0.6, -0.2});
  s["phases"]["warm_start"]["sinapov"] = Curve({-1.0, -0.5});
  s["zero_shot"]["pg"]["reward"]["mean"] = -3.0;
  s["zero_shot"]["tadell"]["reward"]["mean"] = -0.7;
  s["zero_shot"]["sinapov"]["reward"]["mean"] = -0.9;
  return s;
}

TEST(ScoreSummary, IsTheMeanOfEveryLearningCurveAndEachZeroShotMethodsRewardAndWarmStart) {
  ExperimentConfig config;
  config.methods = {"pg", "pg_ella", "tadell", "sinapov"};
  const TuneScore s = ScoreSummary(HandSummary(), config);
  // pg's zero-shot and warm start (theta_init) are not parts: pg is not a
  // zero-shot method; sinapov has no learning curve.
  const std::vector<std::pair<std::string, double>> expected = {
      {"pg_learning", -1.5},        {"pg_ella_learning", -0.5},  {"tadell_learning", -0.6},
      {"tadell_zero_shot", -0.7},   {"tadell_warm_start", -0.4}, {"sinapov_zero_shot", -0.9},
      {"sinapov_warm_start", -0.75}};
  ASSERT_EQ(s.parts.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(s.parts[i].first, expected[i].first);
    EXPECT_NEAR(s.parts[i].second, expected[i].second, 1e-15) << expected[i].first;
  }
  EXPECT_NEAR(s.score, -5.35 / 7.0, 1e-15);
}

TEST(ScoreSummary, WithPgEllaAndTadellIsTheMeanOfItsFourParts) {
  // docs/tuning.md's score (as the retired scripts/tune_grid.py computed
  // it): mean(pg_ella learning, tadell learning, tadell zero-shot, tadell
  // warm start) = mean(-0.5, -0.6, -0.7, -0.4).
  ExperimentConfig config;
  config.methods = {"pg_ella", "tadell"};
  const TuneScore s = ScoreSummary(HandSummary(), config);
  ASSERT_EQ(s.parts.size(), 4u);
  EXPECT_EQ(s.parts[0].first, "pg_ella_learning");
  EXPECT_EQ(s.parts[3].first, "tadell_warm_start");
  EXPECT_NEAR(s.score, -0.55, 1e-15);
}

TEST(ScoreSummary, AMissingEntryIsAnErrorNamingItAndNullIsNaN) {
  ExperimentConfig config;
  config.methods = {"pg", "go_mtl"};
  try {
    ScoreSummary(HandSummary(), config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("phases.learning.go_mtl"), std::string::npos) << e.what();
  }
  json s = HandSummary();
  s["phases"]["learning"]["pg"]["curve"]["mean"][1] = nullptr;
  config.methods = {"pg"};
  EXPECT_TRUE(std::isnan(ScoreSummary(s, config).score));
}

// ---------------------------------------------------------------- ordering, files

TEST(SortRows, BestFirstTiesInGridOrderNaNLast) {
  std::vector<TuneRow> rows;
  const std::vector<double> scores = {-2.0, std::nan(""), -1.0, -2.0, -0.5, -1.0};
  for (std::size_t i = 0; i < scores.size(); ++i) {
    TuneRow r;
    r.point.index = i;
    r.score.score = scores[i];
    rows.push_back(r);
  }
  SortRows(&rows);
  std::vector<std::size_t> order;
  for (const auto& r : rows) order.push_back(r.point.index);
  EXPECT_EQ(order, (std::vector<std::size_t>{4, 2, 5, 0, 3, 1}));
}

TEST(BestYaml, NamesEveryTunedKeyAndTheOverrides) {
  const SweepPlan plan = TunePlan(kSmoke,
                                  {"tune.methods=[pg_ella,tadell]", "tune.k=[3]", "tune.mu=[100]",
                                   "tune.lambda=[0.001]", "pg.sigma=0.1,0.5"},
                                  "");
  ASSERT_EQ(plan.points.size(), 2u);
  TuneRow best;
  best.point = plan.points[1];
  best.columns = TuneColumns(PointConfigs(plan)[1], plan, plan.points[1]);
  best.score.score = -4.5;
  EXPECT_EQ(BestOverrides(best, plan),
            (std::vector<std::string>{"pg_ella.k=3", "tadell.k=3", "pg_ella.mu=100",
                                      "tadell.mu=100", "pg_ella.lambda=0.001",
                                      "tadell.lambda=0.001", "pg.sigma=0.5"}));
  const YAML::Node y = YAML::Load(BestYaml(best, plan));
  ASSERT_TRUE(y.IsMap());
  EXPECT_EQ(y.size(), 3u);
  EXPECT_EQ(y["tadell"]["k"].as<int>(), 3);
  EXPECT_EQ(y["pg_ella"]["mu"].as<double>(), 100);
  EXPECT_EQ(y["tadell"]["lambda"].as<double>(), 0.001);
  EXPECT_EQ(y["pg"]["sigma"].as<double>(), 0.5);
  // One line per method, as in a config.
  EXPECT_NE(BestYaml(best, plan).find("\ntadell: {k: 3, mu: 100, lambda: 0.001}\n"),
            std::string::npos)
      << BestYaml(best, plan);
}

// ---------------------------------------------------------------- end to end

// The leaves of best.yaml as dotted overrides (independently of BestOverrides).
std::vector<std::string> YamlAsOverrides(const YAML::Node& y) {
  std::vector<std::string> out;
  for (const auto& method : y)
    for (const auto& kv : method.second)
      out.push_back(method.first.as<std::string>() + "." + kv.first.as<std::string>() + "=" +
                    kv.second.as<std::string>());
  return out;
}

// tasks.csv rows without their split and index, by split.
std::map<std::string, std::multiset<std::string>> TasksBySplit(const fs::path& file) {
  std::map<std::string, std::multiset<std::string>> out;
  const auto rows = ReadCsv(file);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::string key = rows[i][0];  // trial
    for (std::size_t c = 3; c < rows[i].size(); ++c) key += "," + rows[i][c];
    out[rows[i][1]].insert(key);
  }
  return out;
}

TEST(RunTune, SmokeGridWritesASortedTableABestThatRoundTripsAndNeverTouchesTestTasks) {
  TempDir dir("e2e");
  const std::vector<std::string> common = {
      "tasks.tune=4",          "session_iterations=2",    "evaluation.iterations=2",
      "evaluation.episodes=3", "warm_start.iterations=2", "sinapov.pg_iterations=1"};
  std::vector<std::string> overrides = common;
  for (const char* o : {"tune.k=[1,2]", "tune.mu=[1]", "tune.lambda=[0.001]", "tune.trials=1"})
    overrides.push_back(o);
  const ExperimentConfig config = LoadExperimentConfig(kSmoke, overrides);
  RunOptions options;
  options.out_dir = (dir / "tune").string();
  options.threads = 2;
  const TuneResult result = RunTune(kSmoke, TunePlan(kSmoke, overrides, ""), options, LoadRlConfig);

  // tune.csv: the header, two rows sorted by score (best first).
  const auto csv = ReadCsv(dir / "tune" / "tune.csv");
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[0][0], "k");
  EXPECT_EQ(csv[0][3], "score");
  EXPECT_GE(std::stod(csv[1][3]), std::stod(csv[2][3]));
  EXPECT_EQ(std::set<std::string>({csv[1][0], csv[2][0]}), (std::set<std::string>{"1", "2"}));
  ASSERT_EQ(result.rows.size(), 2u);
  EXPECT_EQ(result.rows[0].point.values[0], csv[1][0]);
  // Each row's score is the mean of its parts.
  for (std::size_t r = 1; r < csv.size(); ++r) {
    double sum = 0;
    for (std::size_t c = 4; c < csv[r].size(); ++c) sum += std::stod(csv[r][c]);
    EXPECT_NEAR(std::stod(csv[r][3]), sum / static_cast<double>(csv[r].size() - 4), 1e-12);
  }

  // best.yaml loads back as overrides that give the best row's values.
  const YAML::Node best = YAML::LoadFile((dir / "tune" / "best.yaml").string());
  std::vector<std::string> back = common;
  for (const auto& o : YamlAsOverrides(best)) back.push_back(o);
  const ExperimentConfig tuned = LoadExperimentConfig(kSmoke, back);
  ASSERT_EQ(best.size(), config.tune.methods.size());
  for (const std::string& m : config.tune.methods) {
    const DictionaryOptions* o = TunedOptions(tuned.method_options, m);
    EXPECT_EQ(std::to_string(o->k), csv[1][0]) << m;
    EXPECT_EQ(FormatDouble(o->mu), csv[1][1]) << m;
    EXPECT_EQ(FormatDouble(o->lambda), csv[1][2]) << m;
  }

  // The tuning runs saw only tuning-task draws: their training and test
  // tasks are exactly the plain run's 'tune' split, never its train or test.
  RunOptions plain;
  plain.out_dir = (dir / "plain").string();
  plain.progress = false;
  std::vector<std::string> plain_overrides = common;
  for (const char* o : {"trials=1", "methods=[pg]", "experiments=[learning]"})
    plain_overrides.push_back(o);
  RunExperiment(LoadExperimentConfig(kSmoke, plain_overrides), plain);
  auto reference = TasksBySplit(dir / "plain" / "tasks.csv");
  ASSERT_EQ(reference["tune"].size(), 4u);
  for (const auto& row : result.rows) {
    auto tuning = TasksBySplit(dir / "tune" / "points" / row.point.label / "tasks.csv");
    std::multiset<std::string> seen = tuning["train"];
    seen.insert(tuning["test"].begin(), tuning["test"].end());
    EXPECT_EQ(seen, reference["tune"]) << row.point.label;
    for (const auto& task : seen) {
      EXPECT_EQ(reference["train"].count(task), 0u);
      EXPECT_EQ(reference["test"].count(task), 0u);
    }
  }
}

}  // namespace
}  // namespace tadell
