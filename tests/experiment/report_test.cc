// `tadell report` (lib/experiment/report.h) on the committed reproduction:
// every number it prints is summary.json's, found by walking summary.json
// independently here; comparisons keep summary.json's direction (a − b).
#include "experiment/report.h"

#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "core/files.h"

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
    for (const char* stat : {"reward", "jumpstart"})
      if (entry.contains(stat)) ++expected;
  ASSERT_EQ(report[0]["rows"].size(), expected);
  for (const json& row : report[0]["rows"]) {
    const std::string phase = row["phase"], method = row["method"], stat = row["statistic"];
    const json& cell = phase == "zero_shot" ? summary["zero_shot"][method][stat]
                                            : summary["phases"][phase][method][stat];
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
    const std::string line = c["a"].get<std::string>() + " − " + c["b"].get<std::string>() +
                             ": " + mean;
    EXPECT_NE(text.find(line), std::string::npos) << line;
  }
  EXPECT_NE(text.find("(domain sm, 7 trials)"), std::string::npos);
}

TEST(ReportTest, SeveralRunsSideBySideLabelledByDirectory) {
  const std::string md = Report({kPaperSm, kPaperBicycle}, ReportFormat::kMarkdown);
  EXPECT_NE(md.find("| phase | method | statistic | " + kPaperSm + " | " + kPaperBicycle + " |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Paired comparisons of " + kPaperBicycle), std::string::npos);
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
