// `tadell report` (lib/results/report.h) on the committed reproduction:
// every number it prints is summary.json's, found by walking summary.json
// independently here; comparisons keep summary.json's direction (a − b).
// The headline `tadell run` ends with (rl/headline.h) on the smoke
// run's golden summary.json and the reproduction; the labels of runs side
// by side.
#include "results/report.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "core/files.h"
#include "results/summary.h"
#include "rl/headline.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kPaperSm = std::string(TADELL_SOURCE_DIR) + "/results/paper/sm";
const std::string kPaperBicycle = std::string(TADELL_SOURCE_DIR) + "/results/paper/bicycle";

std::string Short(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

TEST(ReportTest, JsonRowsAreTheSummaryCellsExactly) {
  const json summary = json::parse(ReadFile(fs::path(kPaperSm) / "summary.json"));
  const json report = json::parse(Report({kPaperSm}, ReportFormat::kJson));
  ASSERT_EQ(report.size(), 1u);
  std::size_t expected = 0;
  for (const auto& [phase, methods] : summary["phases"].items())
    for (const auto& [method, entry] : methods.items())
      for (const char* stat : {"first", "last", "auc"})
        if (entry.contains(stat)) ++expected;
  for (const auto& [method, entry] : summary["zero_shot"].items())
    for (const char* stat : {"reward", "jumpstart", "unstable_fraction"})
      if (entry.contains(stat)) ++expected;
  ASSERT_EQ(report[0]["rows"].size(), expected);
  for (const json& row : report[0]["rows"]) {
    const std::string phase = row["phase"], method = row["method"], stat = row["statistic"];
    const json& cell = phase == "zero_shot" ? summary["zero_shot"][method][stat]
                                            : summary["phases"][phase][method][stat];
    if (stat == "unstable_fraction") {  // a number, not a cell
      EXPECT_EQ(row["value"], cell);
      continue;
    }
    EXPECT_EQ(row["mean"].get<double>(), cell["mean"].get<double>()) << phase << method << stat;
    EXPECT_EQ(row["ci"], cell["ci"]) << phase << " " << method << " " << stat;
    EXPECT_EQ(row["n"], cell["n"]);
  }
  ASSERT_EQ(report[0]["comparisons"].size(), summary["comparisons"].size());
  for (std::size_t i = 0; i < summary["comparisons"].size(); ++i) {
    const json& c = summary["comparisons"][i];
    const json& r = report[0]["comparisons"][i];
    EXPECT_EQ(r["direction"], c["a"].get<std::string>() + " − " + c["b"].get<std::string>());
    EXPECT_EQ(r["mean"].get<double>(), c["mean"].get<double>());
  }
}

TEST(ReportTest, TextNamesEveryCellWithItsIntervalAndTheDirectionOfEachComparison) {
  const json summary = json::parse(ReadFile(fs::path(kPaperSm) / "summary.json"));
  const std::string text = Report({kPaperSm}, ReportFormat::kText);
  const json& auc = summary["phases"]["learning"]["tadell"]["auc"];
  const std::string cell = Short(auc["mean"].get<double>()) + " [" +
                           Short(auc["ci"][0].get<double>()) + ", " +
                           Short(auc["ci"][1].get<double>()) + "]";
  EXPECT_NE(text.find(cell), std::string::npos) << cell << "\n" << text;
  const json& js = summary["zero_shot"]["tadell"]["jumpstart"];
  EXPECT_NE(text.find(Short(js["mean"].get<double>())), std::string::npos);
  // A comparison line reads "a − b: <a − b>" with summary.json's sign.
  for (const json& c : summary["comparisons"]) {
    if (c["statistic"] != "auc") continue;
    char mean[32];
    std::snprintf(mean, sizeof mean, "%+.4g", c["mean"].get<double>());
    const std::string line =
        c["a"].get<std::string>() + " − " + c["b"].get<std::string>() + ": " + mean;
    EXPECT_NE(text.find(line), std::string::npos) << line;
  }
  EXPECT_NE(text.find("(domain sm, 7 trials)"), std::string::npos);
}

TEST(ReportTest, SeveralRunsSideBySideLabelledByName) {
  const std::string md = Report({kPaperSm, kPaperBicycle}, ReportFormat::kMarkdown);
  // With summaries that hold the aggregates, each run also has its IQM column.
  EXPECT_NE(md.find("| phase | method | statistic | sm | sm IQM | bicycle | bicycle IQM |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Paired comparisons of bicycle"), std::string::npos);
  // The list of runs says which directory each label stands for.
  EXPECT_NE(md.find("- bicycle: " + kPaperBicycle + " (domain bicycle, 7 trials)"),
            std::string::npos)
      << md;
  const json j = json::parse(Report({kPaperSm, kPaperBicycle}, ReportFormat::kJson));
  EXPECT_EQ(j[0]["label"], "sm");
  EXPECT_EQ(j[0]["dir"], kPaperSm);
  EXPECT_EQ(j[1]["label"], "bicycle");
}

// A run directory holding only a summary.json made by Summary from a small
// hand-made set of curves and zero-shot rows (with rliable's aggregates and
// the unstable fraction, which the committed reproduction predates).
class ReportAggregatesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("report_aggregates_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::vector<CurveSet> curves;
    for (const auto& [method, base] : {std::pair{"pg", 0.0}, {"tadell", 0.5}, {"pg_ella", 0.25}}) {
      CurveSet c{"learning", method, {}};
      for (int r = 0; r < 3; ++r) {
        c.values.emplace_back();
        for (int t = 0; t < 5; ++t) c.values.back().push_back({base + 0.1 * r - 0.03 * t, base});
      }
      curves.push_back(c);
    }
    std::vector<ZeroShotScore> rows;  // {method, trial, task, reward, jumpstart, unstable}
    for (int r = 0; r < 3; ++r)
      for (int t = 0; t < 4; ++t) {
        rows.push_back({"tadell", r, t, -1.0 + 0.1 * t - 0.05 * r, 0.2, t == 0});
        rows.push_back({"pg", r, t, -1.2 + 0.07 * t, 0.0, true});
      }
    summary_ = Summary("agg", "sm", 3, curves, rows, 11);
    WriteFileAtomic(dir_ / "summary.json", DumpJson(summary_));
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string Interval(const json& c, const char* point, const char* interval) {
    return Short(c[point].get<double>()) + " [" + Short(c[interval][0].get<double>()) + ", " +
           Short(c[interval][1].get<double>()) + "]";
  }

  fs::path dir_;
  json summary_;
};

TEST_F(ReportAggregatesTest, EveryFormatShowsTheIqmTheImprovementTableAndTheUnstableShare) {
  const json& auc = summary_["phases"]["learning"]["tadell"]["auc"];
  const json& reward = summary_["zero_shot"]["tadell"]["reward"];
  ASSERT_TRUE(auc.contains("iqm"));
  const json* tadell_over_pg = nullptr;
  for (const json& e : summary_["probability_of_improvement"])
    if (e["phase"] == "learning" && e["a"] == "tadell" && e["b"] == "pg") tadell_over_pg = &e;
  ASSERT_NE(tadell_over_pg, nullptr);
  const std::string poi = Interval(*tadell_over_pg, "p", "ci");
  for (const ReportFormat format : {ReportFormat::kText, ReportFormat::kMarkdown}) {
    const std::string text = Report({dir_.string()}, format);
    EXPECT_NE(text.find("IQM [95% interval]"), std::string::npos) << text;
    EXPECT_NE(text.find(Interval(auc, "iqm", "iqm_ci")), std::string::npos) << text;
    EXPECT_NE(text.find(Interval(reward, "iqm", "iqm_ci")), std::string::npos) << text;
    EXPECT_NE(text.find("robability of improvement: learning (auc)"), std::string::npos) << text;
    EXPECT_NE(text.find("robability of improvement: zero_shot (reward)"), std::string::npos);
    EXPECT_NE(text.find("P(row > column)"), std::string::npos);
    EXPECT_NE(text.find(poi), std::string::npos) << poi << "\n" << text;
    EXPECT_NE(text.find("unstable_fraction"), std::string::npos);
  }
  // The markdown matrix row of tadell: "| tadell | P(tadell > pg) | - | P(tadell > pg_ella) |".
  const std::string md = Report({dir_.string()}, ReportFormat::kMarkdown);
  EXPECT_NE(md.find("| P(row > column) | pg | tadell | pg_ella |"), std::string::npos) << md;
  EXPECT_NE(md.find("| tadell | " + poi + " | - | "), std::string::npos) << md;
  // tadell's zero-shot policies: one of four per trial has radius 1.5.
  EXPECT_EQ(summary_["zero_shot"]["tadell"]["unstable_fraction"], 0.25);
  EXPECT_EQ(summary_["zero_shot"]["pg"]["unstable_fraction"], 1.0);
  EXPECT_NE(md.find("| zero_shot | tadell | unstable_fraction | 0.25 | - |"), std::string::npos);

  const json report = json::parse(Report({dir_.string()}, ReportFormat::kJson));
  EXPECT_EQ(report[0]["probability_of_improvement"], summary_["probability_of_improvement"]);
  bool saw_auc = false, saw_unstable = false;
  for (const json& row : report[0]["rows"]) {
    if (row["phase"] == "learning" && row["method"] == "tadell" && row["statistic"] == "auc") {
      saw_auc = true;
      EXPECT_EQ(row["iqm"], auc["iqm"]);
      EXPECT_EQ(row["iqm_ci"], auc["iqm_ci"]);
      EXPECT_EQ(row["median"], auc["median"]);
      EXPECT_EQ(row["n_scores"], 15);
    }
    if (row["statistic"] == "unstable_fraction" && row["method"] == "tadell") {
      saw_unstable = true;
      EXPECT_EQ(row["value"], 0.25);
    }
  }
  EXPECT_TRUE(saw_auc);
  EXPECT_TRUE(saw_unstable);
}

// A summary.json from before the aggregates (the new keys removed): no IQM
// column, no improvement table, no unstable share, the rest unchanged.
TEST_F(ReportAggregatesTest, ASummaryWithoutTheAggregatesShowsNone) {
  json old = summary_;
  old.erase("probability_of_improvement");
  old.erase("aggregates");
  for (auto& [method, entry] : old["phases"]["learning"].items())
    for (const char* key : {"iqm", "iqm_ci", "median", "n_scores"}) entry["auc"].erase(key);
  for (auto& [method, entry] : old["zero_shot"].items()) {
    entry.erase("unstable_fraction");
    for (const char* key : {"iqm", "iqm_ci", "median", "n_scores"}) entry["reward"].erase(key);
  }
  const fs::path old_dir = dir_ / "old";
  fs::create_directories(old_dir);
  WriteFileAtomic(old_dir / "summary.json", DumpJson(old));
  const std::string text = Report({old_dir.string()}, ReportFormat::kText);
  EXPECT_EQ(text.find("IQM"), std::string::npos) << text;
  EXPECT_EQ(text.find("probability of improvement"), std::string::npos);
  EXPECT_EQ(text.find("unstable_fraction"), std::string::npos);
  const json& auc = summary_["phases"]["learning"]["tadell"]["auc"];
  EXPECT_NE(text.find(Interval(auc, "mean", "ci")), std::string::npos);
  EXPECT_FALSE(json::parse(Report({old_dir.string()}, ReportFormat::kJson))[0].contains(
      "probability_of_improvement"));
}

// Run directories of one summary.json (and a config.yaml where given) each,
// under a scratch directory removed with the object.
class ScratchRuns {
 public:
  ScratchRuns() {
    static std::atomic<int> counter{0};
    root_ = fs::temp_directory_path() /
            ("report_runs_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  ~ScratchRuns() { fs::remove_all(root_); }
  ScratchRuns(const ScratchRuns&) = delete;
  ScratchRuns& operator=(const ScratchRuns&) = delete;

  std::string Add(const std::string& rel, const json& summary, const std::string& config = "") {
    const fs::path dir = root_ / rel;
    fs::create_directories(dir);
    WriteFileAtomic(dir / "summary.json", DumpJson(summary));
    if (!config.empty()) WriteFileAtomic(dir / "config.yaml", config);
    return dir.string();
  }
  const fs::path& root() const { return root_; }

 private:
  fs::path root_;
};

// The summary of a run named `name` with learning curves of `methods` only.
json LearningSummary(const std::string& name, const std::vector<std::string>& methods) {
  std::vector<CurveSet> curves;
  for (std::size_t m = 0; m < methods.size(); ++m) {
    CurveSet c{"learning", methods[m], {}};
    for (int r = 0; r < 3; ++r)
      c.values.push_back({{-1.0 + 0.1 * r, -0.5 + 0.2 * static_cast<double>(m)}});
    curves.push_back(c);
  }
  return Summary(name, "sm", 3, curves, {}, 5);
}

std::vector<std::string> TextLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Columns of a line: UTF-8 lead bytes ("−" and "±" are one column each).
std::size_t Columns(const std::string& line) {
  std::size_t n = 0;
  for (unsigned char ch : line) n += (ch & 0xC0) != 0x80;
  return n;
}

// At most 40 lines of at most 100 columns, the last `full report: tadell
// report DIR`.
void ExpectOneScreen(const std::string& headline, const std::string& dir) {
  const std::vector<std::string> lines = TextLines(headline);
  ASSERT_FALSE(lines.empty());
  EXPECT_LE(lines.size(), 40u) << headline;
  for (const std::string& line : lines) EXPECT_LE(Columns(line), 100u) << line;
  EXPECT_EQ(lines.back(), "full report: tadell report " + dir);
}

// The headline line of `method` (it starts "  <method>  "), or "".
std::string MethodLine(const std::string& headline, const std::string& method) {
  for (const std::string& line : TextLines(headline))
    if (line.starts_with("  " + method + "  ")) return line;
  return "";
}

// The golden summary.json is the smoke run's (configs/smoke.yaml: every
// method and experiment; tests/CMakeLists.txt, golden_smoke).
TEST(HeadlineTest, TheSmokeRunFitsOneScreenWithEveryMethodAndThePapersComparisons) {
  ScratchRuns runs;
  const json summary =
      json::parse(ReadFile(fs::path(TADELL_SOURCE_DIR) / "tests/golden/summary.json"));
  const std::string dir = runs.Add("smoke", summary);
  const std::string headline = HeadlineReport(dir);
  ExpectOneScreen(headline, dir);
  EXPECT_TRUE(headline.starts_with("== smoke (domain sm, 2 trials): " + dir + "\n")) << headline;
  for (const auto& [method, entry] : summary["zero_shot"].items())
    EXPECT_NE(MethodLine(headline, method), "") << method << "\n" << headline;
  for (const auto& [phase, methods] : summary["phases"].items())
    for (const auto& [method, entry] : methods.items())
      EXPECT_NE(MethodLine(headline, method), "") << method << "\n" << headline;
  // tadell's line: its learning auc, zero-shot reward and warm-start auc, in order.
  const std::string tadell = MethodLine(headline, "tadell");
  const auto cell = [](const json& c) {
    return Short(c["mean"].get<double>()) + " [" + Short(c["ci"][0].get<double>()) + ", " +
           Short(c["ci"][1].get<double>()) + "]";
  };
  const std::size_t learning = tadell.find(cell(summary["phases"]["learning"]["tadell"]["auc"]));
  const std::size_t zero_shot = tadell.find(cell(summary["zero_shot"]["tadell"]["reward"]));
  const std::size_t warm = tadell.find(cell(summary["phases"]["warm_start"]["tadell"]["auc"]));
  ASSERT_NE(warm, std::string::npos) << tadell;
  EXPECT_LT(learning, zero_shot);
  EXPECT_LT(zero_shot, warm);
  // summary.json holds pg_ella − tadell and pg − tadell: the headline turns
  // them around (the mean negated, wins and losses swapped).
  for (const json& c : summary["comparisons"]) {
    const bool learning_auc = c["phase"] == "learning" && c["statistic"] == "auc" &&
                              c["a"] == "pg_ella" && c["b"] == "tadell";
    const bool zero_shot_pg = c["phase"] == "zero_shot" && c["a"] == "pg" && c["b"] == "tadell";
    if (!learning_auc && !zero_shot_pg) continue;
    char mean[32];
    std::snprintf(mean, sizeof mean, "%+.4g", -c["mean"].get<double>());
    const std::string rest = std::string(mean) + " ± ";
    const std::string what = learning_auc ? "tadell − pg_ella  " : "tadell − pg (theta_init)  ";
    const std::size_t at = headline.find(what);
    ASSERT_NE(at, std::string::npos) << headline;
    const std::string line = headline.substr(at, headline.find('\n', at) - at);
    EXPECT_NE(line.find(rest), std::string::npos) << rest << " not in " << line;
    EXPECT_NE(line.find(std::to_string(c["losses"].get<int>()) + " of 2 trials"), std::string::npos)
        << line;
  }
  for (const json& c : summary["zero_shot_vs_trained"]) {
    if (c["a"] != "tadell") continue;
    char mean[32];
    std::snprintf(mean, sizeof mean, "%+.4g", c["mean"].get<double>());
    EXPECT_NE(headline.find("tadell − pg (trained)"), std::string::npos);
    EXPECT_NE(headline.find(std::string(mean) + " ± "), std::string::npos) << headline;
  }
}

TEST(HeadlineTest, TheReproductionsRunsFitOneScreen) {
  for (const char* run : {"sm", "cartpole", "bicycle", "quadrotor", "runtime"}) {
    // (Appended piece by piece: GCC 12 warns of a bogus memcpy bound.)
    std::string dir = TADELL_SOURCE_DIR;
    dir += "/results/paper/";
    dir += run;
    const std::string headline = HeadlineReport(dir);
    ExpectOneScreen(headline, dir);
    if (std::string(run) == "runtime") continue;  // the runtime study has no curves
    EXPECT_NE(MethodLine(headline, "tadell"), "") << headline;
    EXPECT_NE(headline.find("tadell − pg_ella"), std::string::npos) << headline;
    EXPECT_NE(headline.find("tadell − pg (theta_init)"), std::string::npos) << headline;
  }
}

TEST(HeadlineTest, ARunOfOnlyPgHasNoZeroShotOrWarmStartSection) {
  ScratchRuns runs;
  const json summary = LearningSummary("pg_only", {"pg"});
  const std::string dir = runs.Add("pg_only", summary);
  const std::string headline = HeadlineReport(dir);
  ExpectOneScreen(headline, dir);
  EXPECT_NE(headline.find("learning auc"), std::string::npos) << headline;
  EXPECT_NE(MethodLine(headline, "pg"), "") << headline;
  EXPECT_EQ(headline.find("zero-shot"), std::string::npos) << headline;
  EXPECT_EQ(headline.find("warm-start"), std::string::npos) << headline;
  EXPECT_EQ(headline.find("comparisons"), std::string::npos) << headline;
  // A directory with a space is one shell word in the closing line.
  const std::string spaced = runs.Add("with space", summary);
  EXPECT_NE(HeadlineReport(spaced).find("full report: tadell report '" + spaced + "'\n"),
            std::string::npos);
  EXPECT_THROW(HeadlineReport((runs.root() / "none").string()), InputError);
}

// Labels are the runs' names; two runs of one name fall back to the
// shortest path suffixes that tell them apart.
TEST(ReportTest, RunsAreLabelledByNameAndSharedNamesByTheirPaths) {
  ScratchRuns runs;
  const std::string a = runs.Add("x/a/run", LearningSummary("same", {"pg", "tadell"}));
  const std::string b = runs.Add("x/b/run", LearningSummary("same", {"pg", "tadell"}));
  const std::string other = runs.Add("y/run", LearningSummary("other", {"pg", "tadell"}));
  // A run without a name (summary.json's `name` is ""): config.yaml's labels it.
  const std::string configured =
      runs.Add("z", LearningSummary("", {"pg"}), "name: from_config\ntrials: 3\n");
  const json j = json::parse(Report({a, b, other, configured}, ReportFormat::kJson));
  ASSERT_EQ(j.size(), 4u);
  EXPECT_EQ(j[0]["label"], "a/run");
  EXPECT_EQ(j[1]["label"], "b/run");
  EXPECT_EQ(j[2]["label"], "other");
  EXPECT_EQ(j[3]["label"], "from_config");
  EXPECT_EQ(j[0]["dir"], a);
  const std::string md = Report({a, b, other}, ReportFormat::kMarkdown);
  EXPECT_NE(md.find("| phase | method | statistic | a/run | a/run IQM | b/run | b/run IQM | "
                    "other | other IQM |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Paired comparisons of b/run"), std::string::npos) << md;
  // The same directory twice: nothing tells the two apart but their order.
  const json twice = json::parse(Report({other, other}, ReportFormat::kJson));
  EXPECT_EQ(twice[0]["label"], other);
  EXPECT_EQ(twice[1]["label"], other);
}

// A sweep's points (points/<label>/ beside sweep.json) are labelled by their
// point's label, as `tadell report SWEEP` expands them; the same label in
// two sweeps falls back to the paths.
TEST(ReportTest, SweepPointsAreLabelledByTheirPointLabel) {
  ScratchRuns runs;
  const std::string p1 = runs.Add("s1/points/pg.sigma=0.1", LearningSummary("base", {"pg"}));
  const std::string p2 = runs.Add("s1/points/pg.sigma=0.5/", LearningSummary("base", {"pg"}));
  const std::string q1 = runs.Add("s2/points/pg.sigma=0.1", LearningSummary("base", {"pg"}));
  for (const char* sweep : {"s1", "s2"}) WriteFileAtomic(runs.root() / sweep / "sweep.json", "{}");
  // points/ without sweep.json beside it is no sweep: its run's name labels it.
  const std::string loose = runs.Add("loose/points/x", LearningSummary("loose", {"pg"}));
  const json j = json::parse(Report({p1, p2, loose}, ReportFormat::kJson));
  EXPECT_EQ(j[0]["label"], "pg.sigma=0.1");
  EXPECT_EQ(j[1]["label"], "pg.sigma=0.5");
  EXPECT_EQ(j[2]["label"], "loose");
  const json both = json::parse(Report({p1, q1}, ReportFormat::kJson));
  EXPECT_EQ(both[0]["label"], "s1/points/pg.sigma=0.1");
  EXPECT_EQ(both[1]["label"], "s2/points/pg.sigma=0.1");
  const std::string text = Report({p1, p2}, ReportFormat::kText);
  EXPECT_NE(text.find("  pg.sigma=0.1: " + p1 + " (domain sm, 3 trials)"), std::string::npos)
      << text;
}

TEST(ReportTest, BadInputIsAnInputErrorNamingIt) {
  EXPECT_THROW(ParseReportFormat("html"), InputError);
  try {
    Report({"/nonexistent/run"}, ReportFormat::kText);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/run: no such directory"), std::string::npos);
  }
  try {
    Report({std::string(TADELL_SOURCE_DIR) + "/configs"}, ReportFormat::kText);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("holds no summary.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace tadell
