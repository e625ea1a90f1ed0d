// Unit files (experiment/units.h): a TrialResult survives the JSON round
// trip exactly, and ReadUnit never returns a unit of another config.
#include "experiment/units.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "core/files.h"
#include "experiment/config.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;

TrialResult Example() {
  TrialResult r;
  r.trial = 3;
  r.tables.tasks = {{3, "train", 0, {1.25, 0.1 + 0.2}, {1e-300, -3.0}},
                    {3, "test", 0, {std::nextafter(1.0, 2.0), 5.0}, {0.1, 2.0 / 3.0}}};
  r.tables.sessions = {{3, 0, 0, 0, -1.5, -0.25}};
  r.tables.curves = {{"learning", "pg", 3, 0, 0, -1.0 / 7.0}, {"learning", "pg", 3, 0, 1, -0.0}};
  r.tables.zero_shot = {{3, 0, "tadell", -0.5, std::numeric_limits<double>::quiet_NaN()}};
  r.tables.runtime = {{"tadell", 5, 3, 0.0123, 4.9e-324}};
  r.tables.studies = {
      {"train_tasks", "10", "tademtl", 3, 0, -0.7, std::numeric_limits<double>::infinity()}};
  r.tables.policies = {
      {3, "test", 0, "lqr", {-1.0, 2.0 / 9.0, -std::numeric_limits<double>::infinity()}}};
  r.coherence["tadell"] = {{"trial", 3}, {"L", 0.5}};
  r.models.emplace_back("tadell_trial3.json", nlohmann::json{{"mu", 0.1}, {"k", 2}});
  r.timings["sessions_seconds"] = 1.5;
  return r;
}

bool SameDouble(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || (a == b && std::signbit(a) == std::signbit(b));
}

TEST(Units, RoundTripIsExact) {
  const TrialResult a = Example();
  const TrialResult b = TrialResultFromJson(nlohmann::json::parse(TrialResultToJson(a).dump()));
  EXPECT_EQ(b.trial, 3);
  ASSERT_EQ(b.tables.tasks.size(), 2u);
  EXPECT_EQ(b.tables.tasks[0].params, a.tables.tasks[0].params);
  EXPECT_EQ(b.tables.tasks[0].x0, a.tables.tasks[0].x0);
  EXPECT_EQ(b.tables.tasks[1].split, "test");
  EXPECT_EQ(b.tables.tasks[1].params, a.tables.tasks[1].params);
  EXPECT_EQ(b.tables.sessions[0].reward_last, -0.25);
  ASSERT_EQ(b.tables.curves.size(), 2u);
  EXPECT_EQ(b.tables.curves[0].reward, -1.0 / 7.0);
  EXPECT_TRUE(SameDouble(b.tables.curves[1].reward, -0.0));
  EXPECT_EQ(b.tables.curves[1].iteration, 1);
  EXPECT_TRUE(std::isnan(b.tables.zero_shot[0].jumpstart));
  EXPECT_EQ(b.tables.zero_shot[0].trial, 3);
  EXPECT_EQ(b.tables.studies[0].jumpstart, std::numeric_limits<double>::infinity());
  ASSERT_EQ(b.tables.policies[0].theta.size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(SameDouble(b.tables.policies[0].theta[i], a.tables.policies[0].theta[i]));
  EXPECT_EQ(b.tables.runtime[0].seconds_per_task, 4.9e-324);
  EXPECT_EQ(b.coherence, a.coherence);
  EXPECT_EQ(b.models, a.models);
  // And the text itself is a fixed point.
  EXPECT_EQ(TrialResultToJson(b).dump(), TrialResultToJson(a).dump());
}

// A unit whose tables have other columns (an older format) is not read.
TEST(Units, TableOfOtherColumnsIsRejected) {
  nlohmann::json j = TrialResultToJson(Example());
  j["tables"]["curves.csv"]["columns"][5] = "value";
  EXPECT_THROW(TrialResultFromJson(j), std::runtime_error);
  j = TrialResultToJson(Example());
  j["tables"]["zero_shot.csv"]["rows"][0].erase(0);
  EXPECT_THROW(TrialResultFromJson(j), std::runtime_error);
}

TEST(Units, ReadUnitChecksTheConfigHash) {
  const fs::path dir = fs::temp_directory_path() / ("tadell_units_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  WriteUnit(dir, Example(), "aaaa");
  std::string why;
  EXPECT_TRUE(ReadUnit(dir, 3, "aaaa", &why).has_value());
  EXPECT_FALSE(ReadUnit(dir, 3, "bbbb", &why).has_value());
  EXPECT_NE(why.find("another config"), std::string::npos) << why;
  why.clear();
  EXPECT_FALSE(ReadUnit(dir, 2, "aaaa", &why).has_value());  // absent
  EXPECT_TRUE(why.empty());
  // A truncated file (which WriteUnit never leaves) is reported, not used.
  WriteFileAtomic(UnitPath(dir, 4), "{\"format\": 1, \"config_ha");
  EXPECT_FALSE(ReadUnit(dir, 4, "aaaa", &why).has_value());
  EXPECT_NE(why.find("not a unit file"), std::string::npos) << why;
  fs::remove_all(dir);
}

TEST(Units, ConfigHashFollowsTheResolvedConfig) {
  ExperimentConfig a, b;
  EXPECT_EQ(ConfigHash(a), ConfigHash(b));
  b.seed = 2;
  EXPECT_NE(ConfigHash(a), ConfigHash(b));
}

}  // namespace
}  // namespace tadell
