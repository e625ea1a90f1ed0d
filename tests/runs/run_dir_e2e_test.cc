// The results directory rules of `tadell run` and `tadell merge`
// (runs/run_dir.h), end to end: nothing tadell did not write for this
// run is deleted or changed, a refused run leaves every byte (and every
// inode) as it was, --force moves the old contents aside intact, --resume
// needs a run of the same config, one directory has one writer at a time,
// and failures (a full disk, an unwritable --out, a directory as config)
// exit 1 or 2 with one line naming the path and cause, leaving meta.json
// `failed` and the complete units intact. Plus the command line's polish:
// no arguments, an unknown command, --threads 0, internal errors.
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../apps/cli_util.h"
#include "core/check.h"
#include "core/files.h"
#include "runs/run_dir.h"
#include "runs/runner.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing_cli::Contains;
using testing_cli::Result;
using testing_cli::Tadell;

const std::string& SmokeConfigPath() { return testing_cli::kSmoke; }

// A one-trial smoke run takes a tenth of a second.
const std::vector<std::string> kOneTrial = {"trials=1"};

// Every entry under `dir` (hidden ones too), by relative path: its type and
// bytes (or link target), and with `identity` a file's inode and mtime, so
// that a file rewritten with the same bytes (a new inode after rename)
// differs. (A directory's mtime is left out: taking and dropping the lock
// file changes it.)
std::map<std::string, std::string> TreeSnapshot(const fs::path& dir, bool identity = false) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    std::string v;
    if (e.is_symlink())
      v = "link " + fs::read_symlink(e.path()).string();
    else if (e.is_directory())
      v = "dir";
    else
      v = "file " + ReadFile(e.path());
    if (identity && v.rfind("file ", 0) == 0) {
      struct stat st {};
      ::lstat(e.path().c_str(), &st);
      v += " ino " + std::to_string(st.st_ino) + " mtime " + std::to_string(st.st_mtim.tv_sec) +
           "." + std::to_string(st.st_mtim.tv_nsec);
    }
    out[rel] = v;
  }
  return out;
}

// The one DIR.old-* beside `dir`, or "" if there is none.
fs::path OnlyAside(const fs::path& dir) {
  fs::path found;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    if (e.path().filename().string().rfind(dir.filename().string() + ".old-", 0) == 0) {
      found = e.path();
      ++n;
    }
  return n == 1 ? found : fs::path();
}

json ReadMeta(const fs::path& dir) { return json::parse(ReadFile(dir / "meta.json")); }

// The lines of stderr that are not spdlog's "[HH:MM:SS] ..." progress lines.
std::vector<std::string> ErrorLines(const std::string& err) {
  std::vector<std::string> out;
  for (const auto& line : testing_cli::Lines(err))
    if (!line.empty() && line[0] != '[') out.push_back(line);
  return out;
}

class RunDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_ = std::make_unique<testing_cli::TempDir>(
        ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  fs::path Path(const std::string& name) const { return *tmp_ / name; }
  Result Run(const fs::path& out, std::vector<std::string> overrides = kOneTrial,
             const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"run", SmokeConfigPath()};
    args.insert(args.end(), overrides.begin(), overrides.end());
    args.insert(args.end(), {"--out", out.string(), "--threads", "2"});
    args.insert(args.end(), extra.begin(), extra.end());
    return Tadell(args, tmp_->path());
  }
  Result Cli(const std::vector<std::string>& args) { return Tadell(args, tmp_->path()); }
  std::unique_ptr<testing_cli::TempDir> tmp_;
};

TEST_F(RunDirTest, AFinishedRunLeavesNoLockFile) {
  const fs::path out = Path("out");
  const Result r = Run(out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / ".tadell.lock"));
  EXPECT_EQ(ReadMeta(out)["status"], "completed");
}

TEST_F(RunDirTest, ADirectoryThatIsNotARunIsRefusedUntouchedAndForceMovesItAside) {
  // The example behind the rule: keep.pt must survive.
  const fs::path out = Path("p");
  fs::create_directories(out / "models");
  testing_cli::Write(out / "models" / "keep.pt", "x");
  testing_cli::Write(out / "summary.json", "mine");
  const auto before = TreeSnapshot(out, /*identity=*/true);
  const Result r = Run(out);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, out.string() + " is not empty and holds no tadell run"));
  EXPECT_TRUE(Contains(r.err, "--force"));
  EXPECT_EQ(ErrorLines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(TreeSnapshot(out, true), before);

  const Result forced = Run(out, kOneTrial, {"--force"});
  ASSERT_EQ(forced.status, 0) << forced.err;
  const fs::path aside = OnlyAside(out);
  ASSERT_FALSE(aside.empty());
  EXPECT_EQ(ReadFile(aside / "models" / "keep.pt"), "x");
  // The moved directory is exactly the old one (bytes; rename keeps inodes).
  EXPECT_EQ(TreeSnapshot(aside, true), before);
  EXPECT_EQ(ReadMeta(out)["status"], "completed");
  EXPECT_FALSE(fs::exists(out / "models" / "keep.pt"));
}

TEST_F(RunDirTest, ACompletedRunOfTheSameConfigIsReportedCompleteAndNotRewritten) {
  const fs::path out = Path("out");
  ASSERT_EQ(Run(out).status, 0);
  const auto before = TreeSnapshot(out, /*identity=*/true);
  const Result r = Run(out);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "already holds the completed run of this config"));
  EXPECT_EQ(TreeSnapshot(out, true), before);
  // --resume recomputes nothing and rewrites the result files to the same bytes.
  const Result resumed = Run(out, kOneTrial, {"--resume", out.string()});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(ReadMeta(out)["units_reused"], json::array({0}));
  EXPECT_EQ(ReadMeta(out)["units_computed"], json::array());
  auto now = TreeSnapshot(out), then = before;
  for (auto* m : {&now, &then}) m->erase("meta.json");
  for (auto& [k, v] : then) v = v.substr(0, v.find(" ino "));
  EXPECT_EQ(now, then);
}

TEST_F(RunDirTest, AnotherConfigIsRefusedNamingTheKeysAndForceMovesTheOldRunAside) {
  const fs::path out = Path("out");
  ASSERT_EQ(Run(out, {"trials=1", "seed=3"}).status, 0);
  // Files of another tool beside the run (plots) must go with the old run.
  fs::create_directories(out / "plots");
  testing_cli::Write(out / "plots" / "learning.png", "png");
  const auto before = TreeSnapshot(out, /*identity=*/true);
  const Result r = Run(out, {"trials=2", "seed=3"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "holds a run of another config"));
  EXPECT_TRUE(Contains(r.err, "trials (" + out.string() + ": 1, this run: 2)"));
  EXPECT_FALSE(Contains(r.err, "seed ("));
  EXPECT_TRUE(Contains(r.err, "--force"));
  EXPECT_EQ(ErrorLines(r.err).size(), 1u) << r.err;
  EXPECT_EQ(TreeSnapshot(out, true), before);
  // --resume of another config is refused the same way.
  const Result resume = Run(out, {"trials=2", "seed=3"}, {"--resume", out.string()});
  EXPECT_EQ(resume.status, 2) << resume.err;
  EXPECT_TRUE(Contains(resume.err, "--resume is not possible"));
  EXPECT_TRUE(Contains(resume.err, "trials ("));
  EXPECT_EQ(TreeSnapshot(out, true), before);

  const Result forced = Run(out, {"trials=2", "seed=3"}, {"--force"});
  ASSERT_EQ(forced.status, 0) << forced.err;
  const fs::path aside = OnlyAside(out);
  ASSERT_FALSE(aside.empty());
  EXPECT_EQ(TreeSnapshot(aside, true), before);
  EXPECT_FALSE(fs::exists(out / "plots"));
  EXPECT_EQ(json::parse(ReadFile(out / "summary.json"))["trials"], 2);
  // A second --force picks another name; both old runs are kept.
  ASSERT_EQ(Run(out, {"trials=1", "seed=3"}, {"--force"}).status, 0);
  int asides = 0;
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    asides += e.path().filename().string().rfind("out.old-", 0) == 0;
  EXPECT_EQ(asides, 2);
}

TEST_F(RunDirTest, AnUnfinishedRunOfTheSameConfigNeedsResume) {
  const fs::path out = Path("out"), plain = Path("plain");
  ASSERT_EQ(Run(plain, {"trials=2"}).status, 0);
  ASSERT_EQ(Run(out, {"trials=2"}).status, 0);
  // As a run that failed after unit 0.
  json meta = ReadMeta(out);
  meta["status"] = "failed";
  WriteFileAtomic(out / "meta.json", meta.dump(2));
  fs::remove(out / "units" / "trial1.json");
  fs::remove(out / "summary.json");
  const auto before = TreeSnapshot(out, true);
  const Result r = Run(out, {"trials=2"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "holds an unfinished run of this config (status failed)"));
  EXPECT_TRUE(Contains(r.err, "--resume " + out.string()));
  EXPECT_EQ(TreeSnapshot(out, true), before);
  // A killed run (`running`, no process holding the lock) says so.
  meta["status"] = "running";
  WriteFileAtomic(out / "meta.json", meta.dump(2));
  EXPECT_TRUE(Contains(Run(out, {"trials=2"}).err, "it was killed"));

  const Result resumed = Run(out, {"trials=2"}, {"--resume", out.string()});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(ReadMeta(out)["units_reused"], json::array({0}));
  EXPECT_TRUE(testing_cli::SameResults(plain, out));
}

TEST_F(RunDirTest, ResumeNeedsADirectoryHoldingARun) {
  const fs::path missing = Path("missing");
  Result r = Cli({"run", SmokeConfigPath(), "--resume", missing.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "no such directory"));
  EXPECT_FALSE(fs::exists(missing)) << "--resume must not start a fresh run";
  r = Cli({"run", "--resume", missing.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(missing));

  const fs::path empty = Path("empty");
  fs::create_directories(empty);
  r = Cli({"run", SmokeConfigPath(), "--resume", empty.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(fs::is_empty(empty));

  const fs::path other = Path("other");
  fs::create_directories(other / "units");
  testing_cli::Write(other / "units" / "notes.txt", "mine");
  const auto before = TreeSnapshot(other, true);
  r = Cli({"run", SmokeConfigPath(), "--resume", other.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "holds no tadell run"));
  r = Cli({"run", "--resume", other.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "config.yaml"));
  EXPECT_EQ(TreeSnapshot(other, true), before);

  r = Cli({"run", SmokeConfigPath(), "--resume", other.string(), "--force"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "exclude each other"));
  EXPECT_EQ(TreeSnapshot(other, true), before);
}

TEST_F(RunDirTest, ResumeWithoutAConfigReadsTheSavedOneAndRefusesAnotherConfig) {
  const fs::path out = Path("out"), plain = Path("plain");
  ASSERT_EQ(Run(plain, {"trials=2", "seed=5"}).status, 0);
  ASSERT_EQ(Run(out, {"trials=2", "seed=5"}).status, 0);
  fs::remove(out / "units" / "trial0.json");
  Result r = Cli({"run", "--resume", out.string(), "--threads", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ReadMeta(out)["units_computed"], json::array({0}));
  EXPECT_EQ(ReadMeta(out)["units_reused"], json::array({1}));
  EXPECT_TRUE(testing_cli::SameResults(plain, out));

  // Overrides after --resume DIR change the config: refused, naming the key.
  const auto before = TreeSnapshot(out, true);
  r = Cli({"run", "--resume", out.string(), "seed=6"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "seed (" + out.string() + ": 5, this run: 6)"));
  // ... as is a CONFIG of another hash (a forgotten override).
  r = Cli({"run", SmokeConfigPath(), "trials=2", "--resume", out.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "seed (" + out.string() + ": 5, this run: 7)"));
  EXPECT_TRUE(Contains(r.err, "--resume is not possible"));
  EXPECT_EQ(TreeSnapshot(out, true), before);
}

// Starts `tadell args...` (stdio to /dev/null); returns its pid.
pid_t SpawnTadell(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<std::string> copy = args;
    std::string bin = TADELL_BINARY;
    std::vector<char*> argv = {bin.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))
      ::_exit(126);
    ::execv(bin.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

TEST_F(RunDirTest, ASecondProcessIntoABusyDirectoryExitsAtOnceNamingTheFirst) {
  const fs::path out = Path("out");
  // Long enough to be running throughout (stopped below).
  const pid_t pid = SpawnTadell(
      {"run", SmokeConfigPath(), "trials=400", "--out", out.string(), "--threads", "1"});
  ASSERT_GT(pid, 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!fs::exists(out / "meta.json") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_TRUE(fs::exists(out / "meta.json"));
  // (config.yaml follows meta.json; the merge below reads it.)
  while (!fs::exists(out / "config.yaml") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  const std::string in_use =
      out.string() + " is in use by another tadell run (pid " + std::to_string(pid);
  const std::vector<std::vector<std::string>> others = {
      {"run", SmokeConfigPath(), "trials=400", "--out", out.string()},
      {"run", SmokeConfigPath(), "trials=400", "--resume", out.string()},
      {"run", SmokeConfigPath(), "trials=2", "--out", out.string(), "--force"},
      {"run", SmokeConfigPath(), "trials=400", "--shard", "0/2", "--out", out.string()},
      {"merge", out.string()},
  };
  for (const auto& args : others) {
    const auto start = std::chrono::steady_clock::now();
    const Result r = Cli(args);
    EXPECT_EQ(r.status, 2) << args.back() << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, in_use)) << args[2];
    EXPECT_EQ(ErrorLines(r.err).size(), 1u) << r.err;
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  }
  EXPECT_TRUE(OnlyAside(out).empty()) << "--force must not move a directory in use";
  ::kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << "the first run must not have been disturbed";
  EXPECT_EQ(ReadMeta(out)["status"], "interrupted");
  EXPECT_FALSE(fs::exists(out / ".tadell.lock"));
}

TEST_F(RunDirTest, ShardsShareADirectoryAndTheRulesApplyPerShard) {
  const fs::path shared = Path("shared"), plain = Path("plain");
  ASSERT_EQ(Run(plain, {"trials=3"}).status, 0);
  // scripts/slurm/submit.sh writes DIR/slurm/ before any shard starts.
  fs::create_directories(shared / "slurm");
  testing_cli::Write(shared / "slurm" / "shard.sbatch", "#!/bin/sh\n");
  ASSERT_EQ(Run(shared, {"trials=3"}, {"--shard", "0/3"}).status, 0);
  ASSERT_EQ(Run(shared, {"trials=3"}, {"--shard", "2/3"}).status, 0);
  // A finished shard again: reported complete, nothing rewritten.
  auto before = TreeSnapshot(shared, true);
  Result r = Run(shared, {"trials=3"}, {"--shard", "0/3"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "already holds this config's shard 0/3, completed"));
  EXPECT_EQ(TreeSnapshot(shared, true), before);
  // A shard of another config, a plain run without --resume: refused.
  r = Run(shared, {"trials=3", "seed=9"}, {"--shard", "1/3"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "seed ("));
  r = Run(shared, {"trials=3"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "tadell merge " + shared.string()));
  EXPECT_EQ(TreeSnapshot(shared, true), before);
  // The missing shard, then the merge.
  ASSERT_EQ(Run(shared, {"trials=3"}, {"--shard", "1/3"}).status, 0);
  r = Cli({"merge", shared.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(testing_cli::SameResults(plain, shared));
  EXPECT_EQ(ReadFile(shared / "slurm" / "shard.sbatch"), "#!/bin/sh\n");
  for (const auto& e : fs::recursive_directory_iterator(shared))
    EXPECT_NE(e.path().extension(), ".lock") << e.path();
  // Merging again: complete, nothing rewritten.
  before = TreeSnapshot(shared, true);
  r = Cli({"merge", shared.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "already holds the completed run"));
  EXPECT_EQ(TreeSnapshot(shared, true), before);
}

TEST_F(RunDirTest, MergeWritesOnlyIntoANewDirectoryOrARunOfItsConfig) {
  const fs::path a = Path("a"), other = Path("other"), foreign = Path("foreign");
  ASSERT_EQ(Run(a, {"trials=1"}, {"--shard", "0/1"}).status, 0);
  ASSERT_EQ(Run(other, {"trials=2"}).status, 0);
  fs::create_directories(foreign);
  testing_cli::Write(foreign / "tasks.csv", "mine");
  for (const fs::path& out : {other, foreign}) {
    const auto before = TreeSnapshot(out, true);
    const Result r = Cli({"merge", a.string(), "--out", out.string()});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "--force")) << r.err;
    EXPECT_EQ(TreeSnapshot(out, true), before) << out;
  }
  EXPECT_TRUE(Contains(Cli({"merge", a.string(), "--out", other.string()}).err, "trials ("));
  // --force moves the old contents aside; never for a directory merged from.
  const auto before = TreeSnapshot(foreign, true);
  Result r = Cli({"merge", a.string(), "--out", foreign.string(), "--force"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(TreeSnapshot(OnlyAside(foreign), true), before);
  EXPECT_EQ(ReadMeta(foreign)["status"], "completed");
  r = Cli({"merge", a.string(), "--force"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "merged from"));
  // A new directory; missing units leave none behind.
  const fs::path fresh = Path("fresh"), never = Path("never");
  ASSERT_EQ(Cli({"merge", a.string(), "--out", fresh.string()}).status, 0);
  EXPECT_EQ(ReadMeta(fresh)["status"], "completed");
  fs::remove(a / "units" / "trial0.json");
  r = Cli({"merge", a.string(), "--out", never.string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_FALSE(fs::exists(never));
}

// A directory holding a run that `tadell run` started and did not finish
// (killed: `running`; SIGINT: `interrupted`; `failed`) is the resume's: a
// merge into it is refused and leaves every byte, even of the same config.
TEST_F(RunDirTest, MergeNeverAdoptsAnUnfinishedRunsDirectory) {
  const fs::path src = Path("src");
  for (const char* shard : {"0/2", "1/2"})
    ASSERT_EQ(Run(src, {"trials=2"}, {"--shard", shard}).status, 0);
  for (const char* status : {"running", "interrupted", "failed"}) {
    const fs::path out = Path(std::string("out_") + status);
    ASSERT_EQ(Run(out, {"trials=2"}).status, 0);
    json meta = ReadMeta(out);
    meta["status"] = status;
    testing_cli::Write(out / "meta.json", meta.dump(2) + "\n");
    fs::remove(out / "summary.json");
    const auto before = TreeSnapshot(out, true);
    const Result r = Cli({"merge", src.string(), "--out", out.string()});
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, "not the merge's")) << r.err;
    EXPECT_TRUE(Contains(r.err, "--resume " + out.string())) << r.err;
    EXPECT_EQ(TreeSnapshot(out, true), before) << status;
  }
  // An earlier merge that did not finish is the merge's to redo.
  const fs::path merged = Path("merged");
  ASSERT_EQ(Cli({"merge", src.string(), "--out", merged.string()}).status, 0);
  json meta = ReadMeta(merged);
  meta["status"] = "failed";
  testing_cli::Write(merged / "meta.json", meta.dump(2) + "\n");
  const Result again = Cli({"merge", src.string(), "--out", merged.string()});
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(ReadMeta(merged)["status"], "completed");
}

// Where no lock file can be made (a read-only filesystem; here its lock file
// is a directory), a completed run of this config is still reported
// complete, exit 0, and anything else still fails.
TEST_F(RunDirTest, ACompletedRunIsReportedCompleteWhereNoLockCanBeTaken) {
  const fs::path done = Path("done");
  ASSERT_EQ(Run(done).status, 0);
  fs::create_directories(done / ".tadell.lock");
  const auto before = TreeSnapshot(done, true);
  const Result r = Run(done);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "already holds the completed run")) << r.err;
  EXPECT_EQ(TreeSnapshot(done, true), before);
  EXPECT_NE(Run(done, {"trials=2"}).status, 0);  // another config: not complete
  EXPECT_NE(Run(done, kOneTrial, {"--resume", done.string()}).status, 0);
}

TEST_F(RunDirTest, BadNamesAndOutputPathsAreInputErrors) {
  const std::string long_name(256, 'n');
  for (const std::string& name : std::vector<std::string>{"..", ".", "a\tb", long_name}) {
    const Result r = Cli({"run", SmokeConfigPath(), "trials=1", "name=" + name});
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, "name")) << r.err;
  }
  // `name: ..` must not write into the working directory's parent: the
  // runs above ran in tmp_ (cwd is the test's), so check nothing appeared.
  EXPECT_FALSE(fs::exists(fs::path("results") / ".." / "summary.json"));
  for (const std::string& out :
       std::vector<std::string>{Path("x").string() + "/../y", Path("x").string() + "/./y", "a\nb",
                                Path(std::string(256, 'd')).string()}) {
    const Result r = Run(out);
    EXPECT_EQ(r.status, 2) << out << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, "--out")) << r.err;
  }
  EXPECT_FALSE(fs::exists(Path("x")));
  EXPECT_FALSE(fs::exists(Path("y")));
  const Result r = Cli({"run", SmokeConfigPath(), "--resume", Path("x").string() + "/.."});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Contains(r.err, "--resume"));
}

TEST_F(RunDirTest, ADirectoryAsConfigIsAnInputErrorNamingIt) {
  const fs::path dir = Path("configs");
  fs::create_directories(dir);
  for (const char* command : {"run", "validate", "units", "tune"}) {
    const Result r = Cli({command, dir.string()});
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, dir.string() + " is a directory")) << command;
    EXPECT_EQ(ErrorLines(r.err).size(), 1u) << r.err;
  }
}

TEST_F(RunDirTest, AnUnwritableOutputIsAnEnvironmentErrorOfOneLine) {
  const std::string file = testing_cli::Write(Path("plain_file"), "x");
  const Result r = Run(file + "/out");
  EXPECT_EQ(r.status, 1) << r.err;
  const auto lines = ErrorLines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_TRUE(Contains(lines[0], file + "/out"));
  EXPECT_TRUE(Contains(lines[0], "Not a directory"));
  EXPECT_FALSE(Contains(lines[0], ".cc")) << "no source path";
  // An existing file as --out is the user's input.
  const Result f = Run(file);
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_TRUE(Contains(f.err, file + " exists and is not a directory"));
  EXPECT_EQ(ReadFile(file), "x");
}

// A run into a small tmpfs at many fill levels: the disk fills while
// config.yaml, a unit, a result file, a model or meta.json is written. Each
// fails with exit 1 and one line naming the file and the cause; meta.json,
// where one was written, ends `failed` (never `running`); every unit file
// is complete; and once space is freed, --resume finishes the run.
TEST_F(RunDirTest, AFullDiskFailsCleanlyAtEveryFillLevel) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  const fs::path mnt = Path("mnt"), plain = Path("plain");
  ASSERT_EQ(Run(plain).status, 0);
  fs::create_directories(mnt);
  // A one-trial run takes about 190 KB of a tmpfs (its largest file,
  // summary.json, 70 KB): with no filler it fits, with more than about
  // 100 KB it does not.
  constexpr int kSizeKb = 320;
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0,
              ("size=" + std::to_string(kSizeKb) + "k").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs: " << std::strerror(errno);
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  int failed = 0, resumed = 0;
  std::set<std::string> failing_files;  // what each level failed to write
  for (int fill_kb = 104; fill_kb <= kSizeKb; fill_kb += 12) {
    SCOPED_TRACE("filler of " + std::to_string(fill_kb) + " KB");
    const fs::path out = mnt / "out", filler = mnt / "filler";
    fs::remove_all(out);
    fs::remove(filler);
    {
      std::ofstream f(filler, std::ios::binary);
      const std::string kb(1024, '\0');
      for (int i = 0; i < fill_kb && f; ++i) f << kb;
    }
    const Result r = Run(out);
    if (r.status == 0) continue;  // it fit
    ++failed;
    EXPECT_EQ(r.status, 1) << r.err;
    const auto lines = ErrorLines(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_TRUE(Contains(lines[0], "tadell: failed: cannot write " + out.string()));
    EXPECT_TRUE(Contains(lines[0], "No space left on device"));
    const std::size_t at = lines[0].find(out.string() + "/");
    if (at != std::string::npos) {
      const std::string rest = lines[0].substr(at + out.string().size() + 1);
      failing_files.insert(rest.substr(0, rest.find(':')));
    }
    if (fs::exists(out / "meta.json")) {
      const json meta = ReadMeta(out);
      EXPECT_EQ(meta["status"], "failed");
      EXPECT_TRUE(Contains(meta["error"].get<std::string>(), "No space left on device"));
    }
    if (fs::is_directory(out / "units"))
      for (const auto& e : fs::directory_iterator(out / "units")) {
        EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
        EXPECT_NO_THROW(json::parse(ReadFile(e.path()))) << e.path();
      }
    EXPECT_FALSE(fs::exists(out / "summary.json") && fs::exists(out / "meta.json") &&
                 ReadMeta(out)["status"] == "completed");
    // Space again: the run resumes from its units (or, with no meta.json,
    // starts in the empty directory it left).
    fs::remove(filler);
    const bool has_meta = fs::exists(out / "meta.json");
    const Result again = has_meta ? Run(out, kOneTrial, {"--resume", out.string()}) : Run(out);
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_TRUE(testing_cli::SameResults(plain, out));
    resumed += has_meta;
  }
  EXPECT_GE(failed, 15) << "the tmpfs is too large to fill at most levels";
  EXPECT_GE(resumed, 12);
  std::string files;
  for (const auto& f : failing_files) files += " " + f;
  // The disk filled while writing each kind of file at one level or another.
  for (const char* f : {"meta.json", "config.yaml", "units/trial0.json", "summary.json"})
    EXPECT_TRUE(failing_files.count(f)) << f << " not among" << files;
  std::printf("%d fill levels failed (%d resumed), writing:%s\n", failed, resumed, files.c_str());
}

// meta.json's fallback: on a disk too full for the temporary file of an
// atomic write, the status file is rewritten in place.
TEST_F(RunDirTest, AStatusFileIsRewrittenInPlaceWhenTheDiskIsFull) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  const fs::path mnt = Path("mnt");
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs: " << std::strerror(errno);
  struct Unmount {
    fs::path p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  const fs::path meta = mnt / "meta.json", absent = mnt / "absent.json";
  WriteFileAtomic(meta, std::string(1000, 'r'));
  {
    std::ofstream f(mnt / "filler", std::ios::binary);
    const std::string kb(1024, '\0');
    for (int i = 0; i < 64 && f; ++i) f << kb;
  }
  EXPECT_THROW(WriteFileAtomic(meta, std::string(1000, 'f')), std::runtime_error);
  EXPECT_EQ(ReadFile(meta), std::string(1000, 'r'));
  EXPECT_FALSE(fs::exists(mnt / ("meta.json.tmp." + std::to_string(::getpid()))));
  WriteStatusFile(meta, std::string(1000, 'f'));
  EXPECT_EQ(ReadFile(meta), std::string(1000, 'f'));
  // No file to replace: an error naming it, and no empty file.
  try {
    WriteStatusFile(absent, "x");
    ADD_FAILURE() << "wrote " << absent << " on a full disk";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(Contains(e.what(), "cannot write " + absent.string()));
    EXPECT_TRUE(Contains(e.what(), "No space left on device"));
  }
  EXPECT_FALSE(fs::exists(absent));
}

TEST_F(RunDirTest, NoArgumentsPrintsTheHelpAndExitsTwo) {
  const Result r = Cli({});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Contains(r.out, "Subcommands:"));
  EXPECT_TRUE(Contains(r.out, "run"));
}

TEST_F(RunDirTest, AnUnknownCommandSuggestsTheClosest) {
  for (const auto& [typed, meant] :
       std::vector<std::pair<std::string, std::string>>{{"runn", "run"},
                                                        {"merg", "merge"},
                                                        {"valdate", "validate"},
                                                        {"lst", "list"},
                                                        {"simulat", "simulate"}}) {
    const Result r = Cli({typed, SmokeConfigPath()});
    EXPECT_EQ(r.status, 2) << typed;
    EXPECT_TRUE(Contains(r.err, "unknown command '" + typed + "'; did you mean '" + meant + "'?"));
  }
  const Result r = Cli({"frobnicate"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(Contains(r.err, "the commands are run, merge"));
}

TEST_F(RunDirTest, ThreadsMustBeAPositiveInteger) {
  for (const char* threads : {"0", "-3", "two", "1.5", "99999999999"}) {
    const Result r =
        Cli({"run", SmokeConfigPath(), "--out", Path("out").string(), "--threads", threads});
    EXPECT_EQ(r.status, 2) << threads << ": " << r.err;
    EXPECT_TRUE(Contains(r.err, "--threads must be a positive integer")) << threads;
    EXPECT_LT(r.err.size(), 200u) << r.err;
  }
  EXPECT_FALSE(fs::exists(Path("out")));
}

TEST(RunDirErrors, AFailedCheckReadsAsAnInternalErrorWithoutTheSourcePath) {
  try {
    internal::CheckFailed("/home/builder/tadell/lib/experiment/runner.cc", 312, "a == b (why)");
  } catch (const std::exception& e) {
    EXPECT_EQ(ErrorText(e), "internal error: a == b (why) (please report; at runner.cc:312)");
  }
  const std::runtime_error plain("cannot write x: No space left on device");
  EXPECT_EQ(ErrorText(plain), plain.what());
}

TEST(RunDirErrors, DifferingKeysNamesEachKeyWithBothValues) {
  const std::string a =
      "name: s\ntrials: 7\npg: {sigma: 0.5, learner: enac}\nruntime: {tasks: [2, 4]}\n";
  const std::string b =
      "name: s\ntrials: 2\npg: {sigma: 0.5, learner: reinforce}\nruntime: {tasks: [2]}\nextra: 1\n";
  EXPECT_EQ(DifferingKeys(a, b, "DIR", "this run"),
            (std::vector<std::string>{
                "extra (DIR: absent, this run: 1)", "pg.learner (DIR: enac, this run: reinforce)",
                "runtime.tasks (DIR: [2, 4], this run: [2])", "trials (DIR: 7, this run: 2)"}));
  EXPECT_TRUE(DifferingKeys(a, a, "x", "y").empty());
}

TEST(RunDirErrors, NamesAndDirectoryArgumentsAreChecked) {
  using Strings = std::vector<std::string>;
  for (const std::string& ok : Strings{"smoke", "sm-2", "a.b", std::string(255, 'n')})
    EXPECT_NO_THROW(CheckRunName(ok)) << ok;
  for (const std::string& bad : Strings{"", ".", "..", "a/b", "a\x01", std::string(256, 'n')})
    EXPECT_THROW(CheckRunName(bad), InputError) << bad;
  for (const std::string& ok : Strings{"out", "/tmp/out/", "results/sm", "a.old", "/x//y"})
    EXPECT_NO_THROW(CheckDirArgument("--out", ok)) << ok;
  for (const std::string& bad :
       Strings{"", ".", "..", "./out", "a/../b", "a/.", "a\x7f", "a/" + std::string(256, 'd')})
    EXPECT_THROW(CheckDirArgument("--out", bad), InputError) << bad;
}

}  // namespace
}  // namespace tadell
