// End-to-end tests of the `tadell` binary: what `run` writes, that results
// do not depend on the thread count or on anything outside the saved
// config.yaml, and that bad input stops before anything is run or written.
// Expected counts come from configs/smoke.yaml itself, so the tests follow
// the smoke config if it changes.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "cli_util.h"
#include "core/files.h"
#include "core/kernel.h"
#include "core/version.h"
#include "rl/config.h"
#include "rl/headline.h"
#include "learners/learner.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace testing_cli;

// The files every run writes; a run may write more (per experiment), which
// the determinism tests cover through ResultFiles().
const std::vector<std::string> kResultFiles = {"config.yaml", "meta.json",    "tasks.csv",
                                               "curves.csv",  "sessions.csv", "summary.json"};

// The smoke config, read in-process for the expected counts.
const ExperimentConfig& SmokeConfig() {
  static const ExperimentConfig config = LoadExperimentConfig(kSmoke, {});
  return config;
}

// The smoke config's methods that have learning curves (some, e.g.
// Sinapov et al., only warm-start unseen tasks).
std::vector<std::string> CurveMethods() {
  std::vector<std::string> out;
  for (const auto& m : SmokeConfig().methods)
    if (Methods().Get(m).learning_curve) out.push_back(m);
  return out;
}

// One smoke run per thread count, done on first use and shared by the tests
// of this process (ctest runs each test in its own process, so only the
// runs a test needs are done).
struct SmokeRuns {
  TempDir dir{"smoke"};
  std::map<int, Result> results;
};

SmokeRuns& Runs() {
  static SmokeRuns runs;
  return runs;
}

fs::path SmokeDir(int threads) { return Runs().dir / ("threads" + std::to_string(threads)); }

const Result& SmokeResult(int threads) {
  SmokeRuns& runs = Runs();
  auto it = runs.results.find(threads);
  if (it == runs.results.end())
    it = runs.results
             .emplace(threads, Tadell({"run", kSmoke, "--out", SmokeDir(threads).string(),
                                       "--threads", std::to_string(threads)},
                                      runs.dir.path()))
             .first;
  return it->second;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = std::make_unique<TempDir>(info->name());
  }
  void TearDown() override { scratch_.reset(); }

  // Writes a config the test expects to be rejected.
  std::string BadConfig(const std::string& content) {
    return Write(*scratch_ / "bad.yaml", content);
  }
  // Runs a config that must be rejected: status 2, the location and key on
  // stderr, and no results directory.
  void ExpectRejected(const std::string& config, const std::string& where, const std::string& key) {
    const fs::path out = *scratch_ / "out";
    const Result r = Tadell({"run", config, "--out", out.string()}, scratch_->path());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, where));
    EXPECT_TRUE(Contains(r.err, key));
    EXPECT_FALSE(fs::exists(out)) << "a rejected config must not create " << out;
  }

  std::unique_ptr<TempDir> scratch_;
};

TEST_F(CliTest, RunExitsZeroAndWritesEveryFile) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  for (const auto& f : kResultFiles) {
    ASSERT_TRUE(fs::is_regular_file(SmokeDir(1) / f)) << f;
    EXPECT_GT(fs::file_size(SmokeDir(1) / f), 0u) << f;
  }
  // No temporary file of the atomic writes is left behind.
  for (const auto& e : fs::recursive_directory_iterator(SmokeDir(1)))
    EXPECT_FALSE(Contains(e.path().filename().string(), ".tmp.")) << e.path();
}

TEST_F(CliTest, RunWritesTheResolvedConfig) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const std::string saved = ReadFile(SmokeDir(1) / "config.yaml");
  EXPECT_EQ(saved, ResolvedYaml(SmokeConfig()));
  // Defaults the smoke file leaves out are written too.
  const YAML::Node n = YAML::Load(saved);
  EXPECT_TRUE(n["pg"]["hessian_ridge"]) << saved;
  EXPECT_TRUE(n["domain"]["start_noise"]) << saved;
}

TEST_F(CliTest, MetaJsonRecordsTheRun) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const json meta = json::parse(ReadFile(SmokeDir(1) / "meta.json"));
  for (const char* key :
       {"tadell_version", "git_revision", "build_type", "compiler", "host", "command_line", "seed",
        "start_time", "end_time", "status", "wall_seconds"}) {
    ASSERT_TRUE(meta.contains(key)) << key << " missing from " << meta.dump(2);
    EXPECT_FALSE(meta[key].is_null()) << key;
  }
  EXPECT_EQ(meta["status"], "completed");
  EXPECT_TRUE(meta.contains("error") && meta["error"].is_null());
  EXPECT_EQ(meta["tadell_version"], Version());
  EXPECT_EQ(meta["git_revision"], GitRevision());
  EXPECT_EQ(meta["build_type"], BuildType());
  EXPECT_EQ(meta["rollout_kernel"], KernelName(ActiveKernel()));
  EXPECT_EQ(meta["seed"].get<std::uint64_t>(), SmokeConfig().seed);
  EXPECT_EQ(meta["threads"], 1);
  EXPECT_TRUE(Contains(meta["command_line"].get<std::string>(), "run " + kSmoke));
  EXPECT_TRUE(IsIsoUtc(meta["start_time"].get<std::string>())) << meta["start_time"];
  EXPECT_TRUE(IsIsoUtc(meta["end_time"].get<std::string>())) << meta["end_time"];
  EXPECT_GE(meta["end_time"].get<std::string>(), meta["start_time"].get<std::string>());
  ASSERT_TRUE(meta["wall_seconds"].is_number());
  EXPECT_GE(meta["wall_seconds"].get<double>(), 0.0);
}

TEST_F(CliTest, TasksCsvHasOneRowPerTask) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const auto lines = Lines(ReadFile(SmokeDir(1) / "tasks.csv"));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines[0], "trial,split,task,m,d,k,x0_p,x0_v");
  const ExperimentConfig& c = SmokeConfig();
  EXPECT_EQ(lines.size() - 1,
            static_cast<std::size_t>(c.trials * (c.tasks.train + c.tasks.tune + c.tasks.test)));
  std::map<std::string, int> per_split;
  for (std::size_t i = 1; i < lines.size(); ++i) ++per_split[Fields(lines[i]).at(1)];
  EXPECT_EQ(per_split["train"], c.trials * c.tasks.train);
  EXPECT_EQ(per_split["tune"], c.trials * c.tasks.tune);
  EXPECT_EQ(per_split["test"], c.trials * c.tasks.test);
}

TEST_F(CliTest, CurvesCsvHasEveryIterationOfEveryTask) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const auto lines = Lines(ReadFile(SmokeDir(1) / "curves.csv"));
  ASSERT_FALSE(lines.empty());
  EXPECT_TRUE(lines[0].starts_with("phase,method,trial,task,iteration,reward")) << lines[0];
  const ExperimentConfig& c = SmokeConfig();
  // Rows of the learning phase per method; other phases (zero-shot, warm
  // start) have their own counts and are not checked here.
  std::map<std::string, int> per_method;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto fields = Fields(lines[i]);
    ASSERT_GE(fields.size(), 6u) << lines[i];
    if (fields[0] == "learning") ++per_method[fields[1]];
  }
  ASSERT_EQ(per_method.size(), CurveMethods().size() + (c.lqr ? 1 : 0));
  for (const auto& m : CurveMethods())
    EXPECT_EQ(per_method[m], c.trials * c.tasks.train * (c.evaluation.iterations + 1)) << m;
  // The LQR reference is a fixed controller: one row (iteration 0) per task.
  if (c.lqr) {
    EXPECT_EQ(per_method["lqr"], c.trials * c.tasks.train);
  }
}

TEST_F(CliTest, SessionsCsvHasItsHeader) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const auto lines = Lines(ReadFile(SmokeDir(1) / "sessions.csv"));
  ASSERT_GT(lines.size(), 1u);
  EXPECT_EQ(lines[0], "trial,presentation,task,visit,reward_first,reward_last");
}

TEST_F(CliTest, SummaryJsonHasFirstAndLastMeanAndSe) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const json summary = json::parse(ReadFile(SmokeDir(1) / "summary.json"));
  EXPECT_EQ(summary["name"], SmokeConfig().name);
  EXPECT_EQ(summary["trials"], SmokeConfig().trials);
  ASSERT_FALSE(CurveMethods().empty());
  for (const auto& m : CurveMethods()) {
    const json& entry = summary["phases"]["learning"][m];
    ASSERT_TRUE(entry.is_object()) << summary.dump(2);
    EXPECT_EQ(entry["iterations"], SmokeConfig().evaluation.iterations);
    for (const char* at : {"first", "last"})
      for (const char* stat : {"mean", "se"})
        EXPECT_TRUE(entry[at][stat].is_number()) << m << " " << at << " " << stat;
    EXPECT_EQ(entry["first"]["n"], SmokeConfig().trials);
  }
}

// `tadell run` ends with the headline of its run (rl/headline.h):
// a line per method, one screen, then the command that prints the rest.
TEST_F(CliTest, RunEndsWithTheHeadline) {
  const Result& r = SmokeResult(1);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, HeadlineReport(SmokeDir(1).string()));
  const std::vector<std::string> lines = Lines(r.out);
  ASSERT_FALSE(lines.empty());
  EXPECT_LE(lines.size(), 40u) << r.out;
  EXPECT_EQ(lines.back(), "full report: tadell report " + SmokeDir(1).string());
  for (const auto& m : SmokeConfig().methods)
    EXPECT_TRUE(std::any_of(lines.begin(), lines.end(),
                            [&m](const std::string& l) { return l.starts_with("  " + m + "  "); }))
        << m << " has no line in:\n"
        << r.out;
}

TEST_F(CliTest, ARunOfOnlyPgEndsWithoutZeroShotOrWarmStart) {
  const fs::path out = *scratch_ / "pg";
  const Result r =
      Tadell({"run", kSmoke, "methods=[pg]", "experiments=[learning]", "--out", out.string()},
             scratch_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "learning auc"));
  EXPECT_TRUE(Contains(r.out, "\n  pg  "));
  EXPECT_FALSE(Contains(r.out, "zero-shot")) << r.out;
  EXPECT_FALSE(Contains(r.out, "warm-start")) << r.out;
  EXPECT_TRUE(r.out.ends_with("\nfull report: tadell report " + out.string() + "\n")) << r.out;
}

TEST_F(CliTest, ResultsDoNotDependOnThreadCount) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  ASSERT_EQ(SmokeResult(2).status, 0) << SmokeResult(2).err;
  // Every result file but the wall times, not only curves.csv: the units draw
  // from their own streams, so scheduling must not show anywhere.
  EXPECT_TRUE(SameResults(SmokeDir(1), SmokeDir(2)));
  EXPECT_EQ(json::parse(ReadFile(SmokeDir(2) / "meta.json"))["threads"], 2);
}

TEST_F(CliTest, SavedConfigReproducesTheRun) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const fs::path again = *scratch_ / "again";
  const Result r = Tadell(
      {"run", (SmokeDir(1) / "config.yaml").string(), "--out", again.string(), "--threads", "2"},
      scratch_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  // config.yaml is a fixed point, and everything computed from it repeats.
  EXPECT_TRUE(SameResults(SmokeDir(1), again));
}

// A rerun of another config into a finished run's directory is refused and
// changes nothing; --force moves the old run aside and then replaces it
// (tests/runs/run_dir_e2e_test.cc has the other directory rules).
TEST_F(CliTest, RerunOfAnotherConfigIsRefusedUnlessForced) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const fs::path out = *scratch_ / "out";
  ASSERT_EQ(Tadell({"run", kSmoke, "--out", out.string(), "trials=1"}, scratch_->path()).status, 0);
  const std::string old_curves = ReadFile(out / "curves.csv");
  const Result refused = Tadell({"run", kSmoke, "--out", out.string()}, scratch_->path());
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_TRUE(Contains(refused.err, "trials ("));
  EXPECT_EQ(ReadFile(out / "curves.csv"), old_curves);
  const Result r = Tadell({"run", kSmoke, "--out", out.string(), "--force"}, scratch_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ReadFile(out / "curves.csv"), ReadFile(SmokeDir(1) / "curves.csv"));
  EXPECT_EQ(json::parse(ReadFile(out / "meta.json"))["status"], "completed");
}

TEST_F(CliTest, UnknownKeyIsRejectedWithPositionAndKey) {
  const std::string config = BadConfig(
      "name: bad\n"
      "trials: 2\n"
      "domain:\n"
      "  name: sm\n"
      "  horizn: 50\n");
  ExpectRejected(config, config + ":5:3", "'domain.horizn'");
}

TEST_F(CliTest, WrongTypeIsRejectedWithPositionAndKey) {
  const std::string config = BadConfig("name: bad\ntrials: two\n");
  ExpectRejected(config, config + ":2:1", "'trials' must be an integer");
}

TEST_F(CliTest, ZeroTrialsIsRejectedWithPositionAndKey) {
  const std::string config = BadConfig("name: bad\ntrials: 0\n");
  ExpectRejected(config, config + ":2:1", "'trials' must be >= 1");
}

TEST_F(CliTest, BadOverrideIsRejectedNamingTheOverride) {
  const fs::path out = *scratch_ / "out";
  const Result r = Tadell({"run", kSmoke, "--out", out.string(), "trials=0"}, scratch_->path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Contains(r.err, "command-line override 'trials=0'"));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliTest, MissingConfigIsAnInputError) {
  const fs::path out = *scratch_ / "out";
  const std::string missing = (*scratch_ / "missing.yaml").string();
  const Result r = Tadell({"run", missing, "--out", out.string()}, scratch_->path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Contains(r.err, missing));
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliTest, BadCommandLinesExitTwo) {
  const fs::path out = *scratch_ / "out";
  EXPECT_EQ(Tadell({"run"}, scratch_->path()).status, 2);
  EXPECT_EQ(
      Tadell({"run", kSmoke, "--out", out.string(), "--threads", "0"}, scratch_->path()).status, 2);
  EXPECT_EQ(Tadell({"frobnicate"}, scratch_->path()).status, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliTest, ValidatePrintsTheResolvedConfig) {
  const Result r = Tadell({"validate", kSmoke}, scratch_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  // The same text `run` saves as config.yaml (RunWritesTheResolvedConfig).
  EXPECT_EQ(r.out, ResolvedYaml(SmokeConfig()));
  const YAML::Node n = YAML::Load(r.out);
  EXPECT_EQ(n["name"].as<std::string>(), SmokeConfig().name);
  // Defaults the smoke file leaves out are filled in.
  EXPECT_EQ(n["pg"]["hessian"].as<std::string>(), "full");
  EXPECT_EQ(n["domain"]["action_cost"].as<double>(), 0.1);
}

TEST_F(CliTest, ValidateAppliesOverrides) {
  const Result r = Tadell({"validate", kSmoke, "trials=3", "pg.sigma=0.25", "domain.horizon=7"},
                          scratch_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  const YAML::Node n = YAML::Load(r.out);
  EXPECT_EQ(n["trials"].as<int>(), 3);
  EXPECT_EQ(n["pg"]["sigma"].as<double>(), 0.25);
  EXPECT_EQ(n["domain"]["horizon"].as<int>(), 7);
  EXPECT_EQ(n["domain"]["name"].as<std::string>(), "sm");
}

TEST_F(CliTest, ValidateRejectsBadConfigs) {
  const std::string config = BadConfig("name: bad\ntrials: 0\n");
  const Result r = Tadell({"validate", config}, scratch_->path());
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Contains(r.err, config + ":2:1"));
  EXPECT_EQ(r.out, "");
}

TEST_F(CliTest, ListNamesTheRegistries) {
  const Result r = Tadell({"list"}, scratch_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  // Entries are indented lines "  <name> <summary>"; collect the names.
  std::set<std::string> names;
  for (const auto& line : Lines(r.out)) {
    if (!line.starts_with("  ")) continue;
    std::istringstream in(line);
    std::string name;
    in >> name;
    names.insert(name);
  }
  for (const char* name : {"sm", "cartpole", "enac", "reinforce", "pg", "learning"})
    EXPECT_TRUE(names.count(name)) << name << " not listed in:\n" << r.out;
}

TEST_F(CliTest, VersionPrintsTheVersion) {
  const Result r = Tadell({"--version"}, scratch_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "tadell " + Version()));
  EXPECT_TRUE(Contains(r.out, GitRevision()));
  EXPECT_TRUE(Contains(r.out, std::string("rollout kernel ") + KernelName(ActiveKernel())))
      << r.out;
}

TEST_F(CliTest, AnUnknownKernelIsRefusedBeforeAnyWork) {
  const Result r = Tadell({"--kernel", "avx3", "list"}, scratch_->path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "unknown rollout kernel; the kernels are sse2, avx2, avx512"))
      << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(CliTest, UnwritableOutputDirectoryFails) {
  // A directory cannot be made under a regular file, even by root (which
  // ignores permissions, so a read-only directory would not do).
  const std::string file = Write(*scratch_ / "plain_file", "x");
  const Result r = Tadell({"run", kSmoke, "--out", file + "/out"}, scratch_->path());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, "tadell: failed"));
  EXPECT_EQ(ReadFile(file), "x");
}

TEST_F(CliTest, FailedRunLeavesFailedMetaAndNoSummary) {
  // A completed run, resumed, except that curves.csv is a non-empty
  // directory the resume can neither remove nor rename over.
  const fs::path out = *scratch_ / "out";
  ASSERT_EQ(Tadell({"run", kSmoke, "--out", out.string()}, scratch_->path()).status, 0);
  ASSERT_EQ(json::parse(ReadFile(out / "meta.json"))["status"], "completed");
  const std::string unit0 = ReadFile(out / "units" / "trial0.json");
  fs::remove(out / "curves.csv");
  fs::create_directories(out / "curves.csv");
  Write(out / "curves.csv" / "keep", "x");

  const Result r = Tadell({"run", kSmoke, "--resume", out.string()}, scratch_->path());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(Contains(r.err, "curves.csv"));
  const json meta = json::parse(ReadFile(out / "meta.json"));
  EXPECT_EQ(meta["status"], "failed");
  ASSERT_TRUE(meta["error"].is_string()) << meta.dump(2);
  EXPECT_TRUE(Contains(meta["error"].get<std::string>(), "curves.csv"));
  EXPECT_FALSE(meta["end_time"].is_null());
  // The older result files are gone rather than passed off as this run's;
  // the complete units stay, and what tadell did not write is kept.
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  for (const char* f : {"tasks.csv", "sessions.csv"}) EXPECT_FALSE(fs::exists(out / f)) << f;
  EXPECT_EQ(ReadFile(out / "units" / "trial0.json"), unit0);
  EXPECT_EQ(ReadFile(out / "curves.csv" / "keep"), "x");
}

}  // namespace
}  // namespace tadell

namespace tadell {
namespace {

using namespace testing_cli;

// Rows of a CSV as maps from header to field.
std::vector<std::map<std::string, std::string>> CsvRows(const fs::path& path) {
  const auto lines = Lines(ReadFile(path));
  std::vector<std::map<std::string, std::string>> rows;
  if (lines.empty()) return rows;
  const auto header = Fields(lines[0]);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = Fields(lines[i]);
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < f.size(); ++c) row[header[c]] = f[c];
    rows.push_back(row);
  }
  return rows;
}

// The appendix studies vary one thing and keep the learner's own stream, so
// their full setting (every feature; every training task) is the zero-shot
// experiment itself, to the last bit; every other variant has its rows.
TEST(AppendixStudies, FullSettingReproducesTheZeroShotExperiment) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  const ExperimentConfig& c = SmokeConfig();
  std::map<std::string, std::string> zero_shot;  // trial/task/method -> reward
  for (const auto& r : CsvRows(SmokeDir(1) / "zero_shot.csv"))
    zero_shot[r.at("trial") + "/" + r.at("task") + "/" + r.at("method")] = r.at("reward");
  std::map<std::string, int> per_variant;
  int full = 0;
  for (const auto& r : CsvRows(SmokeDir(1) / "studies.csv")) {
    ++per_variant[r.at("study") + " " + r.at("variant") + " " + r.at("method")];
    const bool is_full =
        (r.at("study") == "feature_subsets" && r.at("variant") == "m+d+k") ||
        (r.at("study") == "train_tasks" && r.at("variant") == std::to_string(c.tasks.train));
    if (!is_full) continue;
    ++full;
    EXPECT_EQ(r.at("reward"),
              zero_shot.at(r.at("trial") + "/" + r.at("task") + "/" + r.at("method")));
  }
  EXPECT_EQ(full, 2 * c.trials * c.tasks.test * static_cast<int>(c.studies.methods.size()));
  // 7 feature subsets of {m, d, k} and every n of studies.train_tasks, per method.
  EXPECT_EQ(per_variant.size(), (7 + c.studies.train_tasks.size()) * c.studies.methods.size());
  for (const auto& [variant, rows] : per_variant)
    EXPECT_EQ(rows, c.trials * c.tasks.test) << variant;
}

// policies.csv holds the same policies as the saved models: theta = L s of
// every training task and the zero-shot theta of every test task.
TEST(AppendixStudies, PoliciesAreTheModelsPolicies) {
  ASSERT_EQ(SmokeResult(1).status, 0) << SmokeResult(1).err;
  int checked = 0;
  for (const auto& r : CsvRows(SmokeDir(1) / "policies.csv")) {
    if (r.at("method") != "tadell") continue;
    const json model =
        json::parse(ReadFile(SmokeDir(1) / "models" / ("tadell_trial" + r.at("trial") + ".json")));
    const int task = std::stoi(r.at("task"));
    const json& entry = model.at(r.at("split")).at(task);
    ASSERT_EQ(entry.at("task").get<int>(), task);
    const std::vector<double> theta = entry.at("theta");
    for (std::size_t i = 0; i < theta.size(); ++i) {
      const std::string col = "theta_F_" + std::string(i == 0 ? "p" : "v");
      EXPECT_EQ(std::stod(r.at(col)), theta[i]) << col;
    }
    ++checked;
  }
  const ExperimentConfig& c = SmokeConfig();
  EXPECT_EQ(checked, c.trials * (c.tasks.train + c.tasks.test));
}

}  // namespace
}  // namespace tadell
