// Unit files (runs/units.h): a TrialResult survives the JSON round
// trip exactly, and ReadUnit never returns a unit of another config.
#include "runs/units.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/files.h"
#include "core/version.h"
#include "rl/config.h"
#include "rl/family.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;

// The RL family's unit body through the generic unit file.
void WriteTrialUnit(const fs::path& dir, const TrialResult& r, const std::string& hash) {
  WriteUnit(dir, r.trial, TrialResultToJson(r), hash);
}
std::optional<TrialResult> ReadTrialUnit(const fs::path& dir, int unit, const std::string& hash,
                                         std::string* why = nullptr) {
  static const RlRunConfig config{ExperimentConfig{}};
  std::optional<nlohmann::json> body = ReadUnit(dir, unit, hash, config, why);
  if (!body) return std::nullopt;
  return TrialResultFromJson(*body);
}

TrialResult Example() {
  TrialResult r;
  r.trial = 3;
  r.tables.tasks = {{3, "train", 0, {1.25, 0.1 + 0.2}, {1e-300, -3.0}},
                    {3, "test", 0, {std::nextafter(1.0, 2.0), 5.0}, {0.1, 2.0 / 3.0}}};
  r.tables.sessions = {{3, 0, 0, 0, -1.5, -0.25}};
  r.tables.curves = {{"learning", "pg", 3, 0, 0, -1.0 / 7.0}, {"learning", "pg", 3, 0, 1, -0.0}};
  r.tables.zero_shot = {
      {3, 0, "tadell", -0.5, std::numeric_limits<double>::quiet_NaN(), 1.0 + 1e-16 * 3}};
  r.tables.runtime = {{"tadell", 5, 3, 0.0123, 4.9e-324}};
  r.tables.studies = {
      {"train_tasks", "10", "tademtl", 3, 0, -0.7, std::numeric_limits<double>::infinity()}};
  r.tables.policies = {
      {3, "test", 0, "lqr", {-1.0, 2.0 / 9.0, -std::numeric_limits<double>::infinity()}, 0.1}};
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
  EXPECT_EQ(b.tables.zero_shot[0].spectral_radius, a.tables.zero_shot[0].spectral_radius);
  EXPECT_EQ(b.tables.studies[0].jumpstart, std::numeric_limits<double>::infinity());
  ASSERT_EQ(b.tables.policies[0].theta.size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_TRUE(SameDouble(b.tables.policies[0].theta[i], a.tables.policies[0].theta[i]));
  EXPECT_EQ(b.tables.policies[0].spectral_radius, 0.1);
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
  WriteTrialUnit(dir, Example(), "aaaa");
  std::string why;
  EXPECT_TRUE(ReadTrialUnit(dir, 3, "aaaa", &why).has_value());
  EXPECT_FALSE(ReadTrialUnit(dir, 3, "bbbb", &why).has_value());
  EXPECT_NE(why.find("another config"), std::string::npos) << why;
  // Both hashes, the unit's and the run's (it once printed one twice).
  EXPECT_NE(why.find("the unit's hash aaaa, this run's bbbb"), std::string::npos) << why;
  why.clear();
  EXPECT_FALSE(ReadTrialUnit(dir, 2, "aaaa", &why).has_value());  // absent
  EXPECT_TRUE(why.empty());
  // A truncated file (which WriteUnit never leaves) is reported, not used.
  WriteFileAtomic(UnitPath(dir, 4), "{\"format\": 1, \"config_ha");
  EXPECT_FALSE(ReadTrialUnit(dir, 4, "aaaa", &why).has_value());
  EXPECT_NE(why.find("not a unit file"), std::string::npos) << why;
  fs::remove_all(dir);
}

// A scratch run directory holding one good unit (trial 3, config "aaaa").
class UnitDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("tadell_units_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    WriteTrialUnit(dir_, Example(), "aaaa");
    good_ = nlohmann::json::parse(ReadFile(UnitPath(dir_, 3)));
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Unit 3 replaced by `text`: the result of reading it, `why` its message.
  std::optional<TrialResult> ReadAs(const std::string& text, std::string* why, int unit = 3) {
    WriteFileAtomic(UnitPath(dir_, unit), text);
    why->clear();
    return ReadTrialUnit(dir_, unit, "aaaa", why);
  }
  std::string Path(int unit) const { return UnitPath(dir_, unit).string(); }

  fs::path dir_;
  nlohmann::json good_;
};

TEST_F(UnitDirTest, WriteUnitRecordsFormatVersionHashAndIndex) {
  EXPECT_EQ(good_.at("format"), "tadell-unit-" + std::to_string(kUnitFormat));
  EXPECT_EQ(good_.at("tadell_version"), Version());
  EXPECT_EQ(good_.at("config_hash"), "aaaa");
  EXPECT_EQ(good_.at("unit"), 3);
  EXPECT_EQ(good_.at("result").at("trial"), 3);
}

// Valid JSON that is not a unit gives nullopt and a message naming the
// file, never a JSON exception (which once escaped --resume).
TEST_F(UnitDirTest, JsonThatIsNotAUnitIsRejectedWithAMessage) {
  std::string why;
  EXPECT_FALSE(ReadAs("[]", &why));
  EXPECT_EQ(why, Path(3) + ": not a unit file (a JSON array, not an object)");
  EXPECT_FALSE(ReadAs(R"({"format": "csv", "unit": 3})", &why));
  EXPECT_EQ(why, Path(3) + ": not a unit file (format \"csv\")");
  EXPECT_FALSE(ReadAs("{}", &why));
  EXPECT_EQ(why, Path(3) + ": not a unit file (no 'format')");
  for (const char* text : {"42", "\"trial\"", "null", "true", "[1, {\"format\": 3}]"}) {
    EXPECT_FALSE(ReadAs(text, &why)) << text;
    EXPECT_EQ(why.rfind(Path(3) + ": not a unit file (a JSON ", 0), 0u) << text << ": " << why;
  }
}

TEST_F(UnitDirTest, UnitOfAnotherFormatOrVersionIsNotReused) {
  std::string why;
  nlohmann::json j = good_;
  j["format"] = 2;  // what format 2 wrote
  EXPECT_FALSE(ReadAs(j.dump(), &why));
  EXPECT_EQ(why, Path(3) + ": a unit of another format (2; this version reads \"tadell-unit-" +
                     std::to_string(kUnitFormat) + "\")");
  j = good_;
  j["tadell_version"] = "0.0.1";
  EXPECT_FALSE(ReadAs(j.dump(), &why));
  EXPECT_EQ(why,
            Path(3) + ": written by tadell \"0.0.1\", not by this version (" + Version() + ")");
  j.erase("tadell_version");
  EXPECT_FALSE(ReadAs(j.dump(), &why));
  EXPECT_EQ(why, Path(3) + ": not a unit file (no 'tadell_version')");
}

// A unit copied or renamed to another index would duplicate a trial's rows.
TEST_F(UnitDirTest, RenamedUnitIsRejected) {
  fs::copy_file(UnitPath(dir_, 3), UnitPath(dir_, 5));
  std::string why;
  EXPECT_FALSE(ReadTrialUnit(dir_, 5, "aaaa", &why));
  EXPECT_EQ(why,
            Path(5) + ": holds unit 3, not unit 5 as its name says (a copied or renamed file?)");
  // Its index rewritten too, the result inside still says trial 3.
  nlohmann::json j = good_;
  j["unit"] = 5;
  EXPECT_FALSE(ReadAs(j.dump(), &why, 5));
  EXPECT_EQ(why, Path(5) + ": holds the result of trial 3, not of trial 5");
  // The original is untouched and still read.
  EXPECT_TRUE(ReadTrialUnit(dir_, 3, "aaaa", &why));
}

TEST_F(UnitDirTest, DirectoryInPlaceOfAUnitIsRejected) {
  fs::create_directories(UnitPath(dir_, 6));
  std::string why;
  EXPECT_FALSE(ReadTrialUnit(dir_, 6, "aaaa", &why));
  EXPECT_EQ(why, Path(6) + ": not a unit file (not a regular file)");
}

// Every field of the envelope and of the result, removed or replaced by a
// value of each JSON type, gives nullopt and a message, never an exception.
TEST_F(UnitDirTest, NoDamagedFieldThrowsOrIsReused) {
  const std::vector<nlohmann::json> replacements = {
      nullptr, nlohmann::json::array(), nlohmann::json::object(), 7, -1, 2.5, "x", true};
  int cases = 0;
  auto check = [&](const nlohmann::json& j, const std::string& label) {
    std::string why;
    std::optional<TrialResult> r;
    ASSERT_NO_THROW(r = ReadAs(j.dump(), &why)) << label;
    EXPECT_FALSE(r.has_value()) << label;
    EXPECT_EQ(why.rfind(Path(3) + ": ", 0), 0u) << label << ": " << why;
    ++cases;
  };
  for (const auto& [key, value] : good_.items()) {
    nlohmann::json j = good_;
    j.erase(key);
    check(j, "without " + key);
    for (const auto& r : replacements) {
      if (r == value) continue;
      j = good_;
      j[key] = r;
      check(j, key + " = " + r.dump());
    }
  }
  for (const auto& [key, value] : good_.at("result").items()) {
    nlohmann::json j = good_;
    j["result"].erase(key);
    check(j, "without result." + key);
    for (const auto& r : {nlohmann::json(nullptr), nlohmann::json("x"), nlohmann::json(-1)}) {
      j = good_;
      j["result"][key] = r;
      check(j, "result." + key + " = " + r.dump());
    }
  }
  // What the merge reads without further checks: seconds as numbers,
  // coherence per method as an object.
  for (const char* field : {"timings", "coherence"}) {
    nlohmann::json j = good_;
    auto& object = j["result"][field];
    object[object.begin().key()] = "x";
    check(j, std::string("a bad entry of result.") + field);
  }
  EXPECT_GT(cases, 40);
  std::string why;
  EXPECT_TRUE(ReadAs(good_.dump(), &why).has_value()) << why;
}

TEST(Units, ConfigHashFollowsTheResolvedConfig) {
  ExperimentConfig a, b;
  EXPECT_EQ(ConfigHash(a), ConfigHash(b));
  b.seed = 2;
  EXPECT_NE(ConfigHash(a), ConfigHash(b));
}

}  // namespace
}  // namespace tadell
