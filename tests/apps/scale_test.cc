// Sharded, merged and resumed runs (docs/results.md, "Units"): every way of
// running a config gives byte-identical result files, a merge refuses to
// write anything while a unit is missing, and SIGTERM stops a run cleanly
// with status `interrupted` and its finished units reusable. (The SIGKILL
// test at random moments is tests/scale/kill_resume.py.)
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_util.h"
#include "core/files.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace testing_cli;

// Three units (trials), so shards of 2 and 3 both have uneven shares.
const std::vector<std::string> kThreeTrials = {"trials=3"};

std::vector<std::string> RunArgs(const fs::path& out, std::vector<std::string> extra = {},
                                 const std::vector<std::string>& overrides = kThreeTrials) {
  std::vector<std::string> args = {"run", kSmoke};
  args.insert(args.end(), overrides.begin(), overrides.end());
  if (!out.empty()) args.insert(args.end(), {"--out", out.string()});  // `--out ''` is an error
  args.insert(args.end(), {"--threads", "2"});
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

json Meta(const fs::path& path) { return json::parse(ReadFile(path)); }

class ScaleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::make_unique<TempDir>(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  // A plain run of the three-trial smoke config, the reference of each test.
  fs::path Plain() {
    const fs::path out = *dir_ / "plain";
    const Result r = Tadell(RunArgs(out), dir_->path());
    EXPECT_EQ(r.status, 0) << r.err;
    return out;
  }
  std::unique_ptr<TempDir> dir_;
};

TEST_F(ScaleTest, UnitsCountsTheTrials) {
  const Result r = Tadell({"units", kSmoke, "trials=5"}, dir_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "5\n");
}

TEST_F(ScaleTest, ShardsOfASharedDirectoryMergeIntoThePlainRun) {
  const fs::path plain = Plain();
  const fs::path shared = *dir_ / "shared";
  // Shard 2/3 first: the order in which shards run does not matter.
  for (const char* s : {"2/3", "0/3", "1/3"}) {
    const Result r = Tadell(RunArgs(shared, {"--shard", s}), dir_->path());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  // A shard writes only its units; the result files come from the merge.
  EXPECT_FALSE(fs::exists(shared / "curves.csv"));
  EXPECT_EQ(Meta(shared / "shards" / "0-of-3.json")["status"], "completed");
  EXPECT_EQ(Meta(shared / "shards" / "0-of-3.json")["units_computed"], json::array({0}));
  const Result m = Tadell({"merge", shared.string()}, dir_->path());
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(Meta(shared / "meta.json")["status"], "completed");
  EXPECT_TRUE(SameResults(plain, shared));
}

TEST_F(ScaleTest, ShardsOfSeparateDirectoriesMergeIntoThePlainRun) {
  const fs::path plain = Plain();
  const fs::path a = *dir_ / "a", b = *dir_ / "b", out = *dir_ / "merged";
  ASSERT_EQ(Tadell(RunArgs(a, {"--shard", "0/2"}), dir_->path()).status, 0);
  ASSERT_EQ(Tadell(RunArgs(b, {"--shard", "1/2"}), dir_->path()).status, 0);
  const Result m = Tadell({"merge", a.string(), b.string(), "--out", out.string()}, dir_->path());
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_TRUE(SameResults(plain, out));
}

TEST_F(ScaleTest, MergeWithAMissingUnitNamesItAndWritesNothing) {
  const fs::path a = *dir_ / "a";
  ASSERT_EQ(Tadell(RunArgs(a, {"--shard", "0/2"}), dir_->path()).status, 0);
  const Result m = Tadell({"merge", a.string()}, dir_->path());
  EXPECT_EQ(m.status, 2);
  EXPECT_TRUE(Contains(m.err, "1 of 3 units are missing (1)"));
  EXPECT_FALSE(fs::exists(a / "curves.csv"));
  EXPECT_FALSE(fs::exists(a / "meta.json"));
}

TEST_F(ScaleTest, MergeRefusesUnitsOfAnotherConfig) {
  const fs::path a = *dir_ / "a", b = *dir_ / "b";
  ASSERT_EQ(Tadell(RunArgs(a, {"--shard", "0/2"}), dir_->path()).status, 0);
  ASSERT_EQ(Tadell(RunArgs(b, {"--shard", "1/2"}, {"trials=3", "seed=8"}), dir_->path()).status, 0);
  const Result m = Tadell({"merge", a.string(), b.string()}, dir_->path());
  EXPECT_EQ(m.status, 2);
  EXPECT_TRUE(Contains(m.err, "differs"));
  EXPECT_FALSE(fs::exists(a / "curves.csv"));
}

TEST_F(ScaleTest, ResumeReusesCompleteUnitsAndRecomputesTheRest) {
  const fs::path plain = Plain();
  const fs::path run = *dir_ / "run";
  ASSERT_EQ(Tadell(RunArgs(run), dir_->path()).status, 0);
  // As if the run had died before unit 1 finished.
  fs::remove(run / "units" / "trial1.json");
  fs::remove(run / "curves.csv");
  const Result r = Tadell(RunArgs({}, {"--resume", run.string()}), dir_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  const json meta = Meta(run / "meta.json");
  EXPECT_EQ(meta["units_reused"], json::array({0, 2}));
  EXPECT_EQ(meta["units_computed"], json::array({1}));
  EXPECT_TRUE(SameResults(plain, run));
}

// A resume with another config (a forgotten override) is refused, naming
// the key, and leaves the run as it was (it used to recompute and
// overwrite every unit).
TEST_F(ScaleTest, ResumeWithAnotherConfigIsRefused) {
  const fs::path run = *dir_ / "run";
  ASSERT_EQ(Tadell(RunArgs(run), dir_->path()).status, 0);
  const std::string meta = ReadFile(run / "meta.json"), unit = ReadFile(run / "units/trial0.json");
  const std::vector<std::string> seed8 = {"trials=3", "seed=8"};
  const Result r = Tadell(RunArgs({}, {"--resume", run.string()}, seed8), dir_->path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "seed (" + run.string() + ": 7, this run: 8)"));
  EXPECT_EQ(ReadFile(run / "meta.json"), meta);
  EXPECT_EQ(ReadFile(run / "units/trial0.json"), unit);
}

TEST_F(ScaleTest, BadShardIsAnInputError) {
  for (const char* s : {"3/3", "1", "a/2", "1/0", "-1/2", "1/2x"}) {
    const Result r = Tadell(RunArgs(*dir_ / "x", {"--shard", s}), dir_->path());
    EXPECT_EQ(r.status, 2) << s << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, "--shard")) << s;
  }
}

// Starts `tadell args...` as a child process (stdio to /dev/null).
pid_t Spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    std::string bin = TADELL_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

TEST_F(ScaleTest, SigtermStopsCleanlyAndTheRunResumes) {
  // Enough units that the run is still going when the first one lands.
  const std::vector<std::string> many = {"trials=6", "tasks.train=6"};
  const fs::path run = *dir_ / "run", plain = *dir_ / "plain";
  const pid_t pid = Spawn(RunArgs(run, {}, many));
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(run / "units" / "trial0.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "tadell did not exit by itself after SIGTERM";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  const json meta = Meta(run / "meta.json");
  EXPECT_EQ(meta["status"], "interrupted");
  EXPECT_TRUE(Contains(meta["error"].get<std::string>(), "interrupted"));
  EXPECT_FALSE(fs::exists(run / "summary.json"));
  ASSERT_LT(meta["units_computed"].size(), 6u) << "the run finished before the signal";
  // No temporary file is mistaken for a unit, and the resumed run is the run.
  const Result r = Tadell(RunArgs({}, {"--resume", run.string()}, many), dir_->path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Meta(run / "meta.json")["units_reused"].size(), meta["units_computed"].size());
  ASSERT_EQ(Tadell(RunArgs(plain, {}, many), dir_->path()).status, 0);
  EXPECT_TRUE(SameResults(plain, run));
}

}  // namespace
}  // namespace tadell
