// `tadell report` (lib/results/report.h) on the committed reproduction:
// every number it prints is summary.json's, found by walking summary.json
// independently here; comparisons keep summary.json's direction (a − b).
#include "results/report.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "core/files.h"
#include "results/summary.h"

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

TEST(ReportTest, SeveralRunsSideBySideLabelledByDirectory) {
  const std::string md = Report({kPaperSm, kPaperBicycle}, ReportFormat::kMarkdown);
  // With summaries that hold the aggregates, each run also has its IQM column.
  EXPECT_NE(md.find("| phase | method | statistic | " + kPaperSm + " | " + kPaperSm + " IQM | " +
                    kPaperBicycle + " | " + kPaperBicycle + " IQM |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Paired comparisons of " + kPaperBicycle), std::string::npos);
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
