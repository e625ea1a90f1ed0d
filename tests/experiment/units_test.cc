// Unit files (experiment/units.h): a TrialResult survives the JSON round
// trip exactly, and ReadUnit never returns a unit of another config.
#include "experiment/units.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/files.h"
#include "experiment/config.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;

TrialResult Example() {
  TrialResult r;
  r.trial = 3;
  r.tasks.train = {{{1.25, 0.1 + 0.2}, Eigen::Vector2d(1e-300, -3.0)}};
  r.tasks.test = {{{std::nextafter(1.0, 2.0), 5.0}, Eigen::Vector2d(0.1, 2.0 / 3.0)}};
  Eigen::MatrixXd g(2, 2);
  g << 1.0 / 3.0, -0.0, 4.9e-324, 7.0;
  r.stream.push_back({0, 0, Eigen::Vector2d(M_PI, -M_E), g, -1.5, -0.25});
  r.curves.push_back({"learning", "pg", {{-1.0 / 7.0, -0.1}}});
  r.zero_shot.push_back({3, 0, "tadell", -0.5, std::numeric_limits<double>::quiet_NaN()});
  r.runtime.push_back({"tadell", 5, 3, 0.0123, 0.00246});
  r.studies.push_back({"train_tasks", "10", "tademtl", 3, 0, -0.7, std::numeric_limits<double>::infinity()});
  r.policies.push_back({3, "test", 0, "lqr", {-1.0, 2.0 / 9.0}});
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
  EXPECT_EQ(b.tasks.train[0].params, a.tasks.train[0].params);
  EXPECT_EQ(b.tasks.train[0].x0, a.tasks.train[0].x0);
  EXPECT_EQ(b.tasks.test[0].x0, a.tasks.test[0].x0);
  EXPECT_EQ(b.stream[0].alpha, a.stream[0].alpha);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(SameDouble(b.stream[0].gamma(i), a.stream[0].gamma(i))) << i;
  EXPECT_EQ(b.stream[0].reward_last, -0.25);
  EXPECT_EQ(b.curves[0].values, a.curves[0].values);
  EXPECT_TRUE(std::isnan(b.zero_shot[0].jumpstart));
  EXPECT_EQ(b.zero_shot[0].trial, 3);
  EXPECT_EQ(b.studies[0].jumpstart, std::numeric_limits<double>::infinity());
  EXPECT_EQ(b.policies[0].theta, a.policies[0].theta);
  EXPECT_EQ(b.runtime[0].seconds_per_task, 0.00246);
  EXPECT_EQ(b.coherence, a.coherence);
  EXPECT_EQ(b.models, a.models);
  // And the text itself is a fixed point.
  EXPECT_EQ(TrialResultToJson(b).dump(), TrialResultToJson(a).dump());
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
