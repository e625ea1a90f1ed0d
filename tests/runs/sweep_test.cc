// `tadell sweep` without running anything: how arguments become axes, the
// grid's order and directory names, the refusals of ambiguous plans, grid
// files, and the headline numbers of a hand-written summary.
#include "runs/sweep.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "core/enum_names.h"
#include "rl/config.h"
#include "rl/family.h"
#include "runs/run_dir.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSweepSmoke = std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml";

// Each point's RL config (LoadPointConfigs with the RL family's loader).
std::vector<ExperimentConfig> RlPointConfigs(const std::string& file, const SweepPlan& plan) {
  std::vector<ExperimentConfig> out;
  for (const auto& c : LoadPointConfigs(file, plan, LoadRlConfig))
    out.push_back(static_cast<const RlRunConfig&>(*c).config());
  return out;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SplitSweepValues, CommasOrBarsOutsideBracketsAndQuotes) {
  using V = std::vector<std::string>;
  EXPECT_EQ(SplitSweepValues("0.1,1, 10"), (V{"0.1", "1", "10"}));
  EXPECT_EQ(SplitSweepValues("[0,0,30,6]|[0,0,10,2]"), (V{"[0,0,30,6]", "[0,0,10,2]"}));
  EXPECT_EQ(SplitSweepValues("[1,2]"), (V{"[1,2]"}));
  EXPECT_EQ(SplitSweepValues("[1,2],[3]"), (V{"[1,2]", "[3]"}));
  EXPECT_EQ(SplitSweepValues("{a: 1, b: 2},{a: 3}"), (V{"{a: 1, b: 2}", "{a: 3}"}));
  EXPECT_EQ(SplitSweepValues("'a,b',c"), (V{"'a,b'", "c"}));
  EXPECT_EQ(SplitSweepValues("a|b,c"), (V{"a", "b,c"}));  // bars win
  EXPECT_EQ(SplitSweepValues("5"), (V{"5"}));
  EXPECT_NE(ErrorOf([] { SplitSweepValues("1,,2"); }).find("empty value"), std::string::npos);
  EXPECT_NE(ErrorOf([] { SplitSweepValues("[1,2"); }).find("unclosed"), std::string::npos);
  EXPECT_NE(ErrorOf([] { SplitSweepValues("1]"); }).find("unbalanced"), std::string::npos);
  EXPECT_NE(ErrorOf([] { SplitSweepValues("'a"); }).find("unclosed quote"), std::string::npos);
}

TEST(ParseSweepArgument, KeysValuesAndNames) {
  SweepAxis a = ParseSweepArgument("pg.sigma=0.1,0.5");
  EXPECT_EQ(a.name, "pg.sigma");
  EXPECT_EQ(a.keys, (std::vector<std::string>{"pg.sigma"}));
  EXPECT_EQ(a.values, (std::vector<std::string>{"0.1", "0.5"}));
  a = ParseSweepArgument("tadell.k,pg_ella.k=1,2");
  EXPECT_EQ(a.name, "k");  // the keys' common last part
  EXPECT_EQ(a.keys, (std::vector<std::string>{"tadell.k", "pg_ella.k"}));
  EXPECT_EQ(ParseSweepArgument("tadell.k,pg.sigma=1,2").name, "tadell.k+pg.sigma");
  for (const char* bad : {"=1,2", "pg.sigma", "pg..sigma=1", ".x=1", "a b=1", "a,a=1,2"})
    EXPECT_NE(ErrorOf([bad] { ParseSweepArgument(bad); }).find(bad), std::string::npos) << bad;
  EXPECT_NE(ErrorOf([] { ParseSweepArgument("trials=1,1"); }).find("repeated"),
            std::string::npos);
}

TEST(MakeSweepPlan, TheProductFirstAxisOutermostWithFixedOverridesFirst) {
  const SweepPlan plan = PlanFromArguments({"trials=1", "pg.sigma=0.1,0.5", "seed=1,2,3"}, "");
  EXPECT_EQ(plan.fixed, (std::vector<std::string>{"trials=1"}));
  ASSERT_EQ(plan.axes.size(), 2u);
  ASSERT_EQ(plan.points.size(), 6u);
  std::size_t i = 0;
  for (const char* sigma : {"0.1", "0.5"})
    for (const char* seed : {"1", "2", "3"}) {
      const SweepPoint& p = plan.points[i];
      EXPECT_EQ(p.index, i);
      EXPECT_EQ(p.values, (std::vector<std::string>{sigma, seed}));
      EXPECT_EQ(p.overrides, (std::vector<std::string>{"trials=1", std::string("pg.sigma=") + sigma,
                                                       std::string("seed=") + seed}));
      EXPECT_EQ(p.label, std::string("pg.sigma=") + sigma + ",seed=" + seed);
      ++i;
    }
}

TEST(MakeSweepPlan, LabelsAreDirectorySafeAndDistinct) {
  SweepPlan plan = PlanFromArguments({"pg.theta_init=[0,0,30,6]|[0,0,10,2]"}, "");
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_EQ(plan.points[0].label, "pg.theta_init=0_0_30_6");
  // Two values that read alike once made safe: numbered.
  plan = PlanFromArguments({"name=a b,a/b"}, "");
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_EQ(plan.points[0].label, "p0-name=a_b");
  EXPECT_EQ(plan.points[1].label, "p1-name=a_b");
  for (const auto& p : plan.points) {
    EXPECT_EQ(p.label.find('/'), std::string::npos);
    EXPECT_LE(p.label.size(), 200u);
  }
  // A very long value is cut, and numbered.
  plan = PlanFromArguments({"name=" + std::string(300, 'x') + ",y"}, "");
  EXPECT_LE(plan.points[0].label.size(), 200u);
  EXPECT_NE(plan.points[0].label, plan.points[1].label);
}

TEST(MakeSweepPlan, AKeySetTwiceIsRefused) {
  EXPECT_NE(ErrorOf([] { PlanFromArguments({"pg.sigma=0.1,0.5", "pg.sigma=0.2"}, ""); })
                .find("'pg.sigma' is swept"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { PlanFromArguments({"pg.sigma=0.1,0.5", "pg={sigma: 1}"}, ""); })
                .find("pg.sigma"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { PlanFromArguments({"pg.sigma=0.1,0.5", "pg.sigma,tadell.mu=1,2"}, ""); })
                .find("both swept"),
            std::string::npos);
  // A fixed override given twice too: which won would depend on the order.
  EXPECT_NE(ErrorOf([] { PlanFromArguments({"trials=1", "trials=2", "seed=1,2"}, ""); })
                .find("'trials' is set twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { PlanFromArguments({"pg={sigma: 1}", "pg.sigma=0.2", "seed=1,2"}, ""); })
                .find("set twice"),
            std::string::npos);
}

class GridFile {
 public:
  explicit GridFile(const std::string& text)
      : path_(fs::temp_directory_path() /
              ("tadell_sweep_grid_" + std::to_string(::getpid()) + "_" +
               std::to_string(counter_++) + ".yaml")) {
    std::ofstream(path_) << text;
  }
  ~GridFile() { fs::remove(path_); }
  std::string path() const { return path_.string(); }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

TEST(ReadSweepFile, AxesInOrderListValuesAndLocatedErrors) {
  GridFile f("pg.theta_init: [[0, 30], [0, 10]]\npg.sigma: [0.1, 0.5]\n"
             "tadell.k,pg_ella.k: [1]\n");
  const auto axes = ReadSweepFile(f.path());
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(axes[0].values, (std::vector<std::string>{"[0, 30]", "[0, 10]"}));
  EXPECT_EQ(axes[1].values, (std::vector<std::string>{"0.1", "0.5"}));
  EXPECT_EQ(axes[2].name, "k");
  // One value is fixed: 4 points, the k keys on each.
  const SweepPlan plan = PlanFromArguments({"trials=1"}, f.path());
  ASSERT_EQ(plan.points.size(), 4u);
  EXPECT_EQ(plan.fixed,
            (std::vector<std::string>{"trials=1", "tadell.k=1", "pg_ella.k=1"}));
  // The point's config reads the list value back.
  const auto configs = RlPointConfigs(kSweepSmoke, plan);
  EXPECT_EQ(configs[2].pg.theta_init, (std::vector<double>{0, 10}));
  EXPECT_EQ(configs[1].pg.sigma, 0.5);
  EXPECT_EQ(configs[3].method_options.tadell.k, 1);

  GridFile scalar("trials: [1, 2]\npg.sigma: 0.5\n");
  EXPECT_NE(ErrorOf([&] { ReadSweepFile(scalar.path()); }).find(":2:1: 'pg.sigma' must be"),
            std::string::npos)
      << ErrorOf([&] { ReadSweepFile(scalar.path()); });
  GridFile twice("trials: [1, 2]\ntrials: [3]\n");
  EXPECT_NE(ErrorOf([&] { ReadSweepFile(twice.path()); }).find("duplicate key 'trials'"),
            std::string::npos);
  GridFile empty("");
  EXPECT_NE(ErrorOf([&] { ReadSweepFile(empty.path()); }).find("mapping"), std::string::npos);
}

TEST(ReadSweepFile, VariantsAreNamedSetsOfOverridesCrossedWithTheOtherAxes) {
  GridFile f("pg.sigma: [0.1, 0.5]\n"
             "variants:\n"
             "  literal: {}\n"
             "  theta: {pg.theta_init: [0, 30], pg.learning_rate: 0.25}\n"
             "  k2: {\"tadell.k,pg_ella.k\": 2}\n");  // quoted: a flow map splits at commas
  const SweepPlan plan = PlanFromArguments({"trials=1"}, f.path());
  ASSERT_EQ(plan.axes.size(), 2u);
  EXPECT_EQ(plan.axes[1].name, "variant");
  EXPECT_EQ(plan.axes[1].values, (std::vector<std::string>{"literal", "theta", "k2"}));
  ASSERT_EQ(plan.points.size(), 6u);
  EXPECT_EQ(plan.points[1].label, "pg.sigma=0.1,variant=theta");
  EXPECT_EQ(plan.points[1].overrides,
            (std::vector<std::string>{"trials=1", "pg.sigma=0.1", "pg.theta_init=[0, 30]",
                                      "pg.learning_rate=0.25"}));
  EXPECT_EQ(plan.points[0].overrides, (std::vector<std::string>{"trials=1", "pg.sigma=0.1"}));
  const auto configs = RlPointConfigs(kSweepSmoke, plan);
  EXPECT_EQ(configs[4].pg.theta_init, (std::vector<double>{0, 30}));
  EXPECT_EQ(configs[5].method_options.tadell.k, 2);
  EXPECT_EQ(configs[5].method_options.pg_ella.k, 2);
  EXPECT_EQ(configs[3].pg.learning_rate, configs[0].pg.learning_rate);
  // A variant may not set what a fixed override or another axis sets.
  EXPECT_NE(ErrorOf([&] { PlanFromArguments({"pg.learning_rate=0.5"}, f.path()); })
                .find("'pg.learning_rate' is swept"),
            std::string::npos);
  GridFile bad("variants: {a/b: {}}\n");
  EXPECT_NE(ErrorOf([&] { ReadSweepFile(bad.path()); }).find(":1:"), std::string::npos);
}

TEST(LoadPointConfigs, ABadValueNamesThePointAndTheOverride) {
  const SweepPlan plan = PlanFromArguments({"pg.sigma=0.5,oops"}, "");
  const std::string e = ErrorOf([&] { RlPointConfigs(kSweepSmoke, plan); });
  EXPECT_NE(e.find("sweep point pg.sigma=oops"), std::string::npos) << e;
  EXPECT_NE(e.find("command-line override 'pg.sigma=oops'"), std::string::npos) << e;
}

json HandCurve(std::vector<double> mean) { return {{"curve", {{"mean", mean}}}}; }

TEST(HeadlineNumbers, CurveMeansFinalsZeroShotAndWarmStartOfThePhasesPresent) {
  json s;
  s["phases"]["learning"]["pg"] = HandCurve({-2.0, -1.0});
  s["phases"]["learning"]["tadell"] = HandCurve({-0.8, -0.4, -0.3});
  s["phases"]["warm_start"]["tadell"] = HandCurve({-0.6, -0.2});
  s["zero_shot"]["tadell"]["reward"]["mean"] = -0.7;
  s["zero_shot"]["sinapov"]["reward"]["mean"] = nullptr;  // non-finite
  ExperimentConfig c;
  c.methods = {"pg", "tadell", "sinapov", "go_mtl"};  // go_mtl: not in this summary
  const auto n = HeadlineNumbers(s, c);
  ASSERT_EQ(n.size(), 7u);
  const std::vector<std::string> names = {"pg_learning",       "pg_final",         "tadell_learning",
                                          "tadell_final",      "tadell_zero_shot", "tadell_warm_start",
                                          "sinapov_zero_shot"};
  const std::vector<double> values = {-1.5, -1.0, -0.5, -0.3, -0.7, -0.4, std::nan("")};
  for (std::size_t i = 0; i < n.size(); ++i) {
    EXPECT_EQ(n[i].first, names[i]);
    if (std::isnan(values[i]))
      EXPECT_TRUE(std::isnan(n[i].second));
    else
      EXPECT_NEAR(n[i].second, values[i], 1e-15) << names[i];
  }
}

TEST(SweepCsv, QuotesListValuesAndLeavesMissingNumbersEmpty) {
  SweepResult r;
  r.plan = PlanFromArguments({"pg.theta_init=[0,1]|[2,3]"}, "");
  for (std::size_t i = 0; i < 2; ++i) {
    SweepRow row;
    row.point = r.plan.points[i];
    row.numbers = {{"pg_learning", -1.5 - static_cast<double>(i)}};
    if (i == 0) row.numbers.push_back({"tadell_learning", -0.25});
    r.rows.push_back(row);
  }
  EXPECT_EQ(SweepCsv(r),
            "point,label,pg.theta_init,pg_learning,tadell_learning\n"
            "0,pg.theta_init=0_1,\"[0,1]\",-1.5,-0.25\n"
            "1,pg.theta_init=2_3,\"[2,3]\",-2.5,\n");
}

// sweep.json's kind and meta.json's status are enums whose names are the
// strings the files have always held; a sweep.json of another kind is
// refused.
TEST(StoredNames, SweepKindAndRunStatusKeepTheFilesStrings) {
  EXPECT_EQ(EnumNameList<SweepKind>(), (std::vector<std::string>{"sweep", "tune"}));
  EXPECT_EQ(EnumNameList<RunStatus>(),
            (std::vector<std::string>{"running", "completed", "interrupted", "failed"}));
  for (const SweepKind k : {SweepKind::kSweep, SweepKind::kTune})
    EXPECT_EQ(ParseEnum<SweepKind>(ToString(k)), k);
  for (const RunStatus s :
       {RunStatus::kRunning, RunStatus::kCompleted, RunStatus::kInterrupted, RunStatus::kFailed})
    EXPECT_EQ(ParseEnum<RunStatus>(ToString(s)), s);
  EXPECT_EQ(ParseEnum<RunStatus>("done"), std::nullopt);

  const fs::path dir =
      fs::temp_directory_path() / ("tadell_sweep_kind_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "sweep.json") << R"({"format": "tadell-sweep-1", "kind": "frobnicate"})";
  const std::string e = ErrorOf([&] { ReadStoredSweep(dir.string()); });
  fs::remove_all(dir);
  EXPECT_NE(e.find("sweep.json: unknown kind 'frobnicate' (a sweep or a tune)"), std::string::npos)
      << e;
}

}  // namespace
}  // namespace tadell
