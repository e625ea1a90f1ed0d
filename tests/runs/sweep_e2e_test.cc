// `tadell sweep` end to end, through the binary: a two-key sweep over the
// smoke config, sharded in two and merged, equals the same sweep run
// plainly, byte for byte; an interrupted one resumes to
// the same bytes; a point equals the plain `tadell run` of its overrides;
// and a directory holding something else is refused with nothing changed;
// `tadell report` of a sweep labels its points by their labels.
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../apps/cli_util.h"

namespace tadell::testing_cli {
namespace {

// Small and quick: 4 points x 2 trials = 8 units.
const std::vector<std::string> kSweepArgs = {
    "experiments=[learning, zero_shot, warm_start]",
    "session_iterations=2",
    "evaluation.iterations=2",
    "warm_start.iterations=2",
    "sinapov.pg_iterations=1",
    "pg.sigma=0.4,0.5",
    "tadell.mu,tademtl.mu=0.1|1"};

std::vector<std::string> Sweep(const std::vector<std::string>& extra) {
  std::vector<std::string> a = {"sweep", kSmoke};
  a.insert(a.end(), kSweepArgs.begin(), kSweepArgs.end());
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

const std::vector<std::string> kLabels = {"pg.sigma=0.4,mu=0.1", "pg.sigma=0.4,mu=1",
                                          "pg.sigma=0.5,mu=0.1", "pg.sigma=0.5,mu=1"};

// Every point's result files and sweep.csv agree.
::testing::AssertionResult SameSweep(const fs::path& a, const fs::path& b) {
  for (const auto& label : kLabels) {
    auto same = SameResults(a / "points" / label, b / "points" / label);
    if (!same) return same << " (point " << label << ")";
  }
  if (ReadFile(a / "sweep.csv") != ReadFile(b / "sweep.csv"))
    return ::testing::AssertionFailure() << "sweep.csv differs";
  if (ReadFile(a / "sweep.json") != ReadFile(b / "sweep.json"))
    return ::testing::AssertionFailure() << "sweep.json differs";
  return ::testing::AssertionSuccess();
}

TEST(SweepE2e, ShardedInTwoAndMergedEqualsThePlainSweep) {
  TempDir dir("sweep");
  const Result units = Tadell(Sweep({"--units"}), dir.path());
  ASSERT_EQ(units.status, 0) << units.err;
  EXPECT_EQ(units.out, "8\n");

  const Result plain = Tadell(Sweep({"--out", (dir / "plain").string(), "--threads", "2"}), dir.path());
  ASSERT_EQ(plain.status, 0) << plain.err;
  for (const auto& label : kLabels)
    EXPECT_TRUE(fs::exists(dir / "plain" / "points" / label / "summary.json")) << label;
  const auto csv = Lines(ReadFile(dir / "plain" / "sweep.csv"));
  ASSERT_EQ(csv.size(), 5u);
  EXPECT_EQ(Fields(csv[0])[2], "pg.sigma");
  EXPECT_EQ(Fields(csv[0])[3], "mu");
  EXPECT_TRUE(Contains(csv[0], "tadell_zero_shot"));
  EXPECT_TRUE(Contains(plain.out, "tadell_learning"));  // the table
  // `tadell report SWEEP`: a column per point, headed by the point's label.
  const Result report =
      Tadell({"report", (dir / "plain").string(), "--format", "markdown"}, dir.path());
  ASSERT_EQ(report.status, 0) << report.err;
  std::string head = "| phase | method | statistic |";
  for (const auto& label : kLabels) head += " " + label + " | " + label + " IQM |";
  EXPECT_TRUE(Contains(report.out, head));

  const std::string shared = (dir / "sharded").string();
  for (const char* s : {"0/2", "1/2"}) {
    const Result r = Tadell(Sweep({"--out", shared, "--shard", s}), dir.path());
    ASSERT_EQ(r.status, 0) << s << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "sharded" / "sweep.csv")) << "a shard merged";
  }
  const Result merged = Tadell({"merge", shared}, dir.path());
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_TRUE(SameSweep(dir / "plain", dir / "sharded"));
  EXPECT_EQ(merged.out, Tadell({"merge", shared}, dir.path()).out);  // again: nothing changes

  // A point is the run of its overrides.
  std::vector<std::string> run = {"run", kSmoke};
  for (std::size_t i = 0; i + 2 < kSweepArgs.size(); ++i) run.push_back(kSweepArgs[i]);
  for (const char* o : {"pg.sigma=0.5", "tadell.mu=1", "tademtl.mu=1", "--out"}) run.push_back(o);
  run.push_back((dir / "run").string());
  ASSERT_EQ(Tadell(run, dir.path()).status, 0);
  EXPECT_TRUE(SameResults(dir / "plain" / "points" / kLabels[3], dir / "run"));
}

// Every file below `dir` (relative path -> bytes).
std::map<std::string, std::string> SweepTreeBytes(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = ReadFile(e.path());
  return out;
}

// A sweep merge checks every point before it writes any: one corrupt unit
// refuses the whole merge and leaves every byte of every point.
TEST(SweepE2e, AMergeWithOneCorruptPointWritesNoPoint) {
  TempDir dir("sweep_corrupt");
  const std::string shared = (dir / "sharded").string();
  for (const char* s : {"0/2", "1/2"})
    ASSERT_EQ(Tadell(Sweep({"--out", shared, "--shard", s}), dir.path()).status, 0) << s;
  Write(dir / "sharded" / "points" / kLabels[2] / "units" / "trial1.json", "{\"format\": 1");
  const auto before = SweepTreeBytes(dir / "sharded");
  const Result r = Tadell({"merge", shared}, dir.path());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "point " + kLabels[2])) << r.err;
  EXPECT_TRUE(Contains(r.err, "no point was")) << r.err;
  EXPECT_EQ(SweepTreeBytes(dir / "sharded"), before);
}

// `sweep --out LINK/ --force`, LINK a symbolic link to the old sweep, moves
// the link aside and starts afresh in a new directory, as `run` does.
TEST(SweepE2e, ForceMovesASymlinkedSweepAsideAsRunDoes) {
  TempDir dir("sweep_link");
  fs::create_directories(dir / "real");
  fs::create_symlink("real", dir / "LINK");
  const std::string link = (dir / "LINK").string() + "/";
  ASSERT_EQ(Tadell(Sweep({"--out", link}), dir.path()).status, 0);
  const Result r = Tadell(Sweep({"--out", link, "--force"}), dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_directory(fs::symlink_status(dir / "LINK")));
  EXPECT_TRUE(fs::exists(dir / "LINK" / "sweep.csv"));
  EXPECT_TRUE(fs::exists(dir / "real" / "sweep.csv"));  // the old sweep, untouched
  int links = 0;
  for (const auto& e : fs::directory_iterator(dir.path()))
    links += e.path().filename().string().rfind("LINK.old-", 0) == 0 && e.is_symlink();
  EXPECT_EQ(links, 1);
}

// Points that are one config under two texts, and a fixed key given twice,
// are refused before anything runs, as a repeated literal value is.
TEST(SweepE2e, EqualPointsAndAKeySetTwiceAreRefused) {
  TempDir dir("sweep_equal");
  for (const char* axis : {"pg.sigma=0.5,\"0.5\"", "pg.sigma=0.1,0.10", "pg.sigma=1,1.0",
                                  "pg.sigma=0.1,1e-1", "seed=1,01", "pg.theta_init=[1,2]|[1, 2]"}) {
    const Result r = Tadell({"sweep", kSmoke, axis, "--dry-run"}, dir.path());
    EXPECT_EQ(r.status, 2) << axis << ": " << r.out;
    EXPECT_TRUE(Contains(r.err, "are the same config")) << axis;
  }
  const Result twice =
      Tadell({"sweep", kSmoke, "pg.sigma=0.1", "pg.sigma=0.2", "tadell.mu=1,2", "--dry-run"},
             dir.path());
  EXPECT_EQ(twice.status, 2);
  EXPECT_TRUE(Contains(twice.err, "'pg.sigma' is set twice")) << twice.err;
}

TEST(SweepE2e, AShardAloneResumesToThePlainSweepAndOtherDirectoriesAreRefused) {
  TempDir dir("sweep_resume");
  const std::string out = (dir / "s").string();
  ASSERT_EQ(Tadell(Sweep({"--out", (dir / "plain").string()}), dir.path()).status, 0);
  // Half the units, then `--resume DIR` alone (its own plan and base.yaml).
  ASSERT_EQ(Tadell(Sweep({"--out", out, "--shard", "1/2"}), dir.path()).status, 0);
  const Result again = Tadell(Sweep({"--out", out}), dir.path());
  EXPECT_EQ(again.status, 2);
  EXPECT_TRUE(Contains(again.err, "--resume"));
  const Result merge = Tadell({"merge", out}, dir.path());
  EXPECT_EQ(merge.status, 2);
  EXPECT_TRUE(Contains(merge.err, "lack units"));
  const Result resumed = Tadell({"sweep", "--resume", out}, dir.path());
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_TRUE(SameSweep(dir / "plain", dir / "s"));
  // Complete: running it again writes nothing new.
  const std::string before = ReadFile(dir / "s" / "sweep.csv");
  ASSERT_EQ(Tadell(Sweep({"--out", out}), dir.path()).status, 0);
  EXPECT_EQ(ReadFile(dir / "s" / "sweep.csv"), before);

  // Another sweep, or a directory that is not a sweep: refused, unchanged.
  const auto files = ResultFiles(dir / "s");
  const Result other = Tadell({"sweep", kSmoke, "trials=1", "pg.sigma=0.3,0.5", "--out", out},
                              dir.path());
  EXPECT_EQ(other.status, 2);
  EXPECT_TRUE(Contains(other.err, "holds another sweep"));
  EXPECT_EQ(ResultFiles(dir / "s"), files);
  Write(dir / "notes.txt", "mine\n");
  const Result foreign =
      Tadell({"sweep", kSmoke, "pg.sigma=0.3,0.5", "--out", dir.path().string()}, dir.path());
  EXPECT_EQ(foreign.status, 2);
  EXPECT_TRUE(Contains(foreign.err, "holds no sweep"));
  // Nothing to sweep, and a bad value naming its point.
  EXPECT_TRUE(Contains(Tadell({"sweep", kSmoke, "trials=1"}, dir.path()).err, "nothing varies"));
  const Result bad = Tadell({"sweep", kSmoke, "pg.sigma=0.5,-1", "--units"}, dir.path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(Contains(bad.err, "sweep point pg.sigma=-1"));
}

TEST(SweepE2e, ATuneShardedInTwoIsScoredByTheMergeAsThePlainTune) {
  TempDir dir("tune_shards");
  const std::vector<std::string> tune = {
      "tune",          kSmoke,          "tasks.tune=4",         "session_iterations=2",
      "evaluation.iterations=2",        "warm_start.iterations=2", "sinapov.pg_iterations=1",
      "tune.k=[1,2]",  "tune.mu=[1]",   "tune.lambda=[0.001]",  "tune.trials=1",
      "pg.sigma=0.4,0.5"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = tune;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const Result plain = Tadell(with({"--out", (dir / "plain").string()}), dir.path());
  ASSERT_EQ(plain.status, 0) << plain.err;
  const auto csv = Lines(ReadFile(dir / "plain" / "tune.csv"));
  ASSERT_EQ(csv.size(), 5u);  // 2 k x 2 sigma
  EXPECT_EQ(Fields(csv[0])[3], "pg.sigma");
  EXPECT_EQ(Fields(csv[0])[4], "score");
  EXPECT_TRUE(Contains(ReadFile(dir / "plain" / "best.yaml"), "pg: {sigma: "));
  const std::string shared = (dir / "sharded").string();
  for (const char* s : {"0/2", "1/2"})
    ASSERT_EQ(Tadell(with({"--out", shared, "--shard", s}), dir.path()).status, 0) << s;
  EXPECT_FALSE(fs::exists(dir / "sharded" / "tune.csv"));
  const Result merged = Tadell({"merge", shared}, dir.path());
  ASSERT_EQ(merged.status, 0) << merged.err;
  for (const char* f : {"tune.csv", "sweep.csv", "sweep.json"})
    EXPECT_EQ(ReadFile(dir / "plain" / f), ReadFile(dir / "sharded" / f)) << f;
  EXPECT_EQ(ReadFile(dir / "plain" / "best.yaml"), ReadFile(dir / "sharded" / "best.yaml"));
  EXPECT_TRUE(Contains(merged.out, "best:"));
  // `sweep --resume` of a tune's directory is refused: it is a tune.
  const Result wrong = Tadell({"sweep", "--resume", shared}, dir.path());
  EXPECT_EQ(wrong.status, 2);
  EXPECT_TRUE(Contains(wrong.err, "tadell tune --resume"));
}

}  // namespace
}  // namespace tadell::testing_cli
