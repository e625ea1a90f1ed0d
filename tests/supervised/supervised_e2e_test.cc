// The supervised family end to end, through the binary: a run's result
// files do not depend on the thread count, a run sharded in two and merged
// equals the whole run byte for byte, `tadell validate` resolves a
// supervised config, a bad data file is refused before anything is written,
// and the shipped school and landmine configs run (shortened) and print
// their headline.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../apps/cli_util.h"

namespace tadell::testing_cli {
namespace {

const std::string kSynthetic = R"(family: supervised
name: tiny
trials: 2
data:
  source: synthetic
  synthetic: {tasks: 16, samples: 30, features: 4, k: 2, descriptor_dim: 3}
sample_efficiency: {n: [4, 8]}
tasks_seen: {fractions: [0.5, 1]}
experiments: [learning, zero_shot, sample_efficiency, tasks_seen]
)";

TEST(SupervisedE2e, ThreadsAndShardsDoNotChangeTheResults) {
  TempDir dir("supervised");
  const std::string config = Write(dir / "tiny.yaml", kSynthetic);
  const Result one = Tadell({"run", config, "--out", (dir / "one").string(), "--threads", "1"},
                            dir.path());
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_TRUE(Contains(one.out, "tadell − ella (learning)"));
  EXPECT_TRUE(Contains(one.out, "full report: tadell report"));
  const Result two = Tadell({"run", config, "--out", (dir / "two").string(), "--threads", "2"},
                            dir.path());
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_TRUE(SameResults(dir / "one", dir / "two"));

  for (const char* s : {"0/2", "1/2"}) {
    const Result r =
        Tadell({"run", config, "--out", (dir / "sharded").string(), "--shard", s}, dir.path());
    ASSERT_EQ(r.status, 0) << s << ": " << r.err;
  }
  const Result merged = Tadell({"merge", (dir / "sharded").string()}, dir.path());
  ASSERT_EQ(merged.status, 0) << merged.err;
  EXPECT_TRUE(SameResults(dir / "one", dir / "sharded"));

  const auto lines = Lines(ReadFile(dir / "one" / "supervised.csv"));
  ASSERT_GT(lines.size(), 1u);
  EXPECT_EQ(lines[0], "experiment,trial,split,task,method,n,train_tasks,metric,value");
  const Result report = Tadell({"report", (dir / "one").string()}, dir.path());
  ASSERT_EQ(report.status, 0) << report.err;
  EXPECT_TRUE(Contains(report.out, "sample_efficiency"));
}

TEST(SupervisedE2e, ValidatePrintsTheResolvedConfig) {
  TempDir dir("supervised");
  const std::string config = Write(dir / "tiny.yaml", kSynthetic);
  const Result r = Tadell({"validate", config}, dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Contains(r.out, "family: supervised"));
  EXPECT_TRUE(Contains(r.out, "descriptor_noise"));
}

TEST(SupervisedE2e, ABadDataFileIsRefusedBeforeAnythingIsWritten) {
  TempDir dir("supervised");
  const std::string csv = Write(dir / "bad.csv", "task,x1,y\n1,0.5,1\n1,oops,2\n");
  // Appended piecewise: GCC 12 warns falsely (-Warray-bounds) on "..." + string.
  std::string yaml = "family: supervised\ndata:\n  source: csv\n  csv: {file: ";
  yaml += csv;
  yaml += ", task: task, features: [x1], target: y, descriptor: [rows], min_samples: 1}\n";
  const std::string config = Write(dir / "bad.yaml", yaml);
  const Result r = Tadell({"run", config, "--out", (dir / "out").string()}, dir.path());
  EXPECT_NE(r.status, 0);
  EXPECT_TRUE(Contains(r.err, "bad.csv"));
  EXPECT_TRUE(Contains(r.err, "x1"));
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(SupervisedE2e, TheShippedConfigsRunAndPrintTheirHeadline) {
  TempDir dir("supervised");
  // Data paths are relative to the current directory: the repository's
  // root for the shipped configs.
  const fs::path root = TADELL_SOURCE_DIR;
  auto key = [&](const char* k, const char* file) {
    std::string s = k;
    s += "=";
    s += (root / "data" / file).string();
    return s;
  };
  const std::vector<std::vector<std::string>> runs = {
      {"school", key("data.csv.file", "school.csv.gz")},
      {"landmine", key("data.csv.file", "landmine.csv.gz"),
       key("data.csv.descriptor_file", "landmine_tasks.csv")}};
  for (const auto& run : runs) {
    const std::string& name = run[0];
    std::vector<std::string> args = {"run", (root / "configs" / (name + ".yaml")).string(),
                                     "--out", (dir / name).string(), "trials=1",
                                     "experiments=[learning, zero_shot]"};
    args.insert(args.end(), run.begin() + 1, run.end());
    const Result r = Tadell(args, dir.path());
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_TRUE(Contains(r.out, "tadell − pooled (zero-shot)")) << name;
  }
}

}  // namespace
}  // namespace tadell::testing_cli
