// ValidateSummary (lib/results/summary_schema.h): the committed summaries
// and every older format pass; a hand-edited summary.json with a value of
// the wrong type or without a required key is an InputError naming the file
// and the key path, through ReadRunSummary for `tadell report` and the
// headline alike.
#include "results/summary_schema.h"

#include <unistd.h>

#include <filesystem>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "core/files.h"
#include "results/report.h"
#include "results/summary.h"
#include "rl/headline.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSchemaSource = TADELL_SOURCE_DIR;
const std::string kSchemaFile = "RUN/summary.json";

// The smoke run's summary (tests/golden/): every method, experiment and
// list, the appendix studies and coherence included.
json GoldenSummary() { return json::parse(ReadFile(kSchemaSource / "tests/golden/summary.json")); }

// The message ValidateSummary throws for `summary` ("" when it passes).
std::string SchemaError(const json& summary) {
  try {
    ValidateSummary(summary, kSchemaFile);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The golden summary with the value at `pointer` replaced by `value`.
json WithValue(const std::string& pointer, const json& value) {
  json s = GoldenSummary();
  s[json::json_pointer(pointer)] = value;
  return s;
}

// The golden summary without the key at `pointer`.
json Without(const std::string& pointer) {
  json s = GoldenSummary();
  const json::json_pointer p(pointer);
  s[p.parent_pointer()].erase(p.back());
  return s;
}

TEST(SummarySchemaTest, EveryCommittedSummaryPasses) {
  std::vector<fs::path> files = {kSchemaSource / "tests/golden/summary.json"};
  for (const auto& entry : fs::recursive_directory_iterator(kSchemaSource / "results"))
    if (entry.path().filename() == "summary.json") files.push_back(entry.path());
  // results/paper (7 runs), results/runtime, the ablations' points and the golden run.
  EXPECT_GE(files.size(), 40u);
  for (const fs::path& file : files) {
    EXPECT_EQ(SchemaError(json::parse(ReadFile(file))), "") << file;
    EXPECT_NO_THROW(ReadRunSummary(file.parent_path().string())) << file;
  }
}

TEST(SummarySchemaTest, AnEmptyObjectLacksItsFirstRequiredKey) {
  EXPECT_EQ(SchemaError(json::object()), kSchemaFile + ": name is missing");
  EXPECT_EQ(SchemaError(json::array()), kSchemaFile + ": is a list, not an object");
}

// A string, a boolean, a list and an object where a number (or null) belongs.
TEST(SummarySchemaTest, EachWrongTypeWhereANumberBelongsNamesItsPath) {
  const std::vector<std::pair<std::string, std::string>> places = {
      {"/phases/learning/tadell/curve/mean/3", "phases.learning.tadell.curve.mean[3]"},
      {"/phases/warm_start/pg/auc/ci/1", "phases.warm_start.pg.auc.ci[1]"},
      {"/phases/learning/pg_ella/first/se", "phases.learning.pg_ella.first.se"},
      {"/phases/learning/tadell/auc/values/0", "phases.learning.tadell.auc.values[0]"},
      {"/comparisons/2/sign_flip_p", "comparisons[2].sign_flip_p"},
      {"/comparisons/0/t_p", "comparisons[0].t_p"},
      {"/probability_of_improvement/1/p", "probability_of_improvement[1].p"},
      {"/zero_shot/tadell/reward/mean", "zero_shot.tadell.reward.mean"},
      {"/zero_shot/sinapov/jumpstart/ci/0", "zero_shot.sinapov.jumpstart.ci[0]"},
      {"/zero_shot/tadell/unstable_fraction", "zero_shot.tadell.unstable_fraction"},
      {"/zero_shot_vs_trained/0/mean", "zero_shot_vs_trained[0].mean"},
      {"/coherence/tadell/1/K", "coherence.tadell[1].K"},
      {"/studies/feature_subsets/m+d/tadell/reward/mean",
       "studies.feature_subsets[\"m+d\"].tadell.reward.mean"},
  };
  const std::vector<std::pair<json, std::string>> values = {
      {"0.5", "a string"},
      {true, "a boolean"},
      {json::array({1}), "a list"},
      {json::object({{"mean", 1}}), "an object"}};
  for (const auto& [pointer, path] : places)
    for (const auto& [value, what] : values)
      EXPECT_EQ(SchemaError(WithValue(pointer, value)),
                kSchemaFile + ": " + path + " is " + what + ", not a number or null")
          << pointer << " = " << value.dump();
  // null is an undefined statistic: it belongs wherever a number does.
  EXPECT_EQ(SchemaError(WithValue("/phases/learning/tadell/curve/mean/3", nullptr)), "");
  EXPECT_EQ(SchemaError(WithValue("/zero_shot/tadell/unstable_fraction", nullptr)), "");
  // Not from a file (its numbers are finite), but from a caller.
  EXPECT_EQ(SchemaError(WithValue("/zero_shot/tadell/reward/mean",
                                  std::numeric_limits<double>::infinity())),
            kSchemaFile + ": zero_shot.tadell.reward.mean is infinite, not a number or null");
}

TEST(SummarySchemaTest, ANumberOrListWhereAnObjectBelongs) {
  const std::vector<std::pair<std::string, std::string>> places = {
      {"/phases", "phases"},
      {"/phases/learning", "phases.learning"},
      {"/phases/learning/tadell", "phases.learning.tadell"},
      {"/phases/learning/tadell/auc", "phases.learning.tadell.auc"},
      {"/phases/learning/tadell/curve", "phases.learning.tadell.curve"},
      {"/zero_shot/tadell", "zero_shot.tadell"},
      {"/zero_shot/tadell/reward", "zero_shot.tadell.reward"},
      {"/comparisons/3", "comparisons[3]"},
      {"/bootstrap", "bootstrap"},
  };
  for (const auto& [pointer, path] : places) {
    EXPECT_EQ(SchemaError(WithValue(pointer, 3)),
              kSchemaFile + ": " + path + " is 3, not an object")
        << pointer;
    EXPECT_EQ(SchemaError(WithValue(pointer, json::array())),
              kSchemaFile + ": " + path + " is a list, not an object")
        << pointer;
  }
}

TEST(SummarySchemaTest, ListsStringsAndCountsWhereTheyBelong) {
  const std::vector<std::tuple<std::string, json, std::string>> cases = {
      {"/comparisons", json::object(), "comparisons is an object, not a list"},
      {"/phases/learning/tadell/curve/se", 0.5,
       "phases.learning.tadell.curve.se is 0.5, not a list"},
      {"/phases/learning/tadell/auc/ci", json::array({1, 2, 3}),
       "phases.learning.tadell.auc.ci is a list of 3, not a list of two numbers or nulls [lo, hi]"},
      {"/zero_shot/tadell/reward/iqm_ci", 0.1,
       "zero_shot.tadell.reward.iqm_ci is 0.1, not a list of two numbers or nulls [lo, hi]"},
      {"/domain", 1, "domain is 1, not a string"},
      {"/comparisons/0/a", nullptr, "comparisons[0].a is null, not a string"},
      {"/trials", 2.5, "trials is 2.5, not an integer from 0 to 2147483647"},
      {"/trials", -1, "trials is -1, not an integer from 0 to 2147483647"},
      {"/trials", "2", "trials is a string, not an integer from 0 to 2147483647"},
      {"/comparisons/0/wins", 3000000000LL,
       "comparisons[0].wins is 3000000000, not an integer from 0 to 2147483647"},
      {"/phases/learning/tadell/auc/n", 2.0,
       "phases.learning.tadell.auc.n is 2.0, not an integer from 0 to 2147483647"},
      {"/comparisons/0/iteration", "0",
       "comparisons[0].iteration is a string, not an integer from 0 to 2147483647"},
      {"/bootstrap/seed", -3, "bootstrap.seed is -3, not an integer from 0 to 2^64 - 1"},
      {"/aggregates/iqm", 1, "aggregates.iqm is 1, not a string"},
  };
  for (const auto& [pointer, value, message] : cases)
    EXPECT_EQ(SchemaError(WithValue(pointer, value)), kSchemaFile + ": " + message) << pointer;
  EXPECT_EQ(SchemaError(WithValue("/comparisons/0/iteration", nullptr)), "");
}

TEST(SummarySchemaTest, AMissingRequiredKeyIsNamed) {
  for (const char* key :
       {"name", "domain", "trials", "statistic", "phases", "zero_shot", "bootstrap", "comparisons"})
    EXPECT_EQ(SchemaError(Without(std::string("/") + key)),
              kSchemaFile + ": " + key + " is missing");
  const std::vector<std::pair<std::string, std::string>> nested = {
      {"/phases/learning/tadell/iterations", "phases.learning.tadell.iterations"},
      {"/phases/learning/tadell/auc/mean", "phases.learning.tadell.auc.mean"},
      {"/phases/learning/tadell/last/ci", "phases.learning.tadell.last.ci"},
      {"/phases/learning/tadell/curve/ci_hi", "phases.learning.tadell.curve.ci_hi"},
      {"/zero_shot/tadell/jumpstart", "zero_shot.tadell.jumpstart"},
      {"/zero_shot/pg/reward/n", "zero_shot.pg.reward.n"},
      {"/comparisons/0/n", "comparisons[0].n"},
      {"/study_comparisons/0/study", "study_comparisons[0].study"},
      {"/probability_of_improvement/0/ci", "probability_of_improvement[0].ci"},
      {"/bootstrap/seed", "bootstrap.seed"},
      {"/coherence/tadell/0/L", "coherence.tadell[0].L"},
      {"/studies/train_tasks/2/tadell/jumpstart", "studies.train_tasks.2.tadell.jumpstart"},
  };
  for (const auto& [pointer, path] : nested)
    EXPECT_EQ(SchemaError(Without(pointer)), kSchemaFile + ": " + path + " is missing") << pointer;
}

// What only some runs have, and what earlier versions did not write, may be
// absent; a key the schema does not know is left alone.
TEST(SummarySchemaTest, OptionalAndUnknownKeysPass) {
  for (const char* key :
       {"/zero_shot_vs_trained", "/probability_of_improvement", "/aggregates", "/coherence",
        "/studies", "/study_comparisons", "/zero_shot/tadell/unstable_fraction",
        "/zero_shot/tadell/reward/iqm", "/phases/learning/tadell/auc",
        "/phases/learning/tadell/curve", "/phases/learning/tadell/first/values"})
    EXPECT_EQ(SchemaError(Without(key)), "") << key;
  json s = GoldenSummary();
  s["notes"] = {1, "two"};
  s["phases"]["learning"]["tadell"]["auc"]["note"] = "hand-written";
  EXPECT_EQ(SchemaError(s), "");
  // A run with nothing in it (the runtime study's): empty maps and lists.
  EXPECT_EQ(SchemaError(Summary("empty", "sm", 1, {}, {}, 3)), "");
}

// The format before the bootstrap intervals and the paired tests
// (results/runtime/summary.json as first committed): no bootstrap, no
// comparisons, cells of mean, se and n, curves of mean and se. It passes;
// any one of its intervals' keys missing from a summary with them does not.
TEST(SummarySchemaTest, TheFormatBeforeTheIntervalsPasses) {
  json s = GoldenSummary();
  for (const char* key : {"bootstrap", "comparisons", "zero_shot_vs_trained", "study_comparisons",
                          "probability_of_improvement", "aggregates", "studies"})
    s.erase(key);
  auto strip = [](json& cell) {
    for (const char* key : {"ci", "values", "iqm", "iqm_ci", "median", "n_scores"}) cell.erase(key);
  };
  for (auto& [phase, methods] : s["phases"].items())
    for (auto& [method, entry] : methods.items()) {
      entry.erase("auc");
      for (const char* cell : {"first", "last"})
        if (entry.contains(cell)) strip(entry[cell]);
      if (entry.contains("curve"))
        entry["curve"] = {{"mean", entry["curve"]["mean"]}, {"se", entry["curve"]["se"]}};
    }
  for (auto& [method, entry] : s["zero_shot"].items()) {
    entry.erase("unstable_fraction");
    strip(entry["reward"]);
    strip(entry["jumpstart"]);
  }
  EXPECT_EQ(SchemaError(s), "");
  s["comparisons"] = json::array();  // one of the keys that came with the intervals
  EXPECT_EQ(SchemaError(s), kSchemaFile + ": bootstrap is missing");
}

// ReadRunSummary checks the file for every reader: `tadell report` and the
// headline `tadell run` ends with.
TEST(SummarySchemaTest, TheReportAndTheHeadlineRefuseAMalformedSummary) {
  const fs::path dir = fs::temp_directory_path() / ("summary_schema_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  WriteFileAtomic(dir / "summary.json",
                  DumpJson(WithValue("/phases/learning/tadell/curve/mean/3", "x")));
  const std::string expected = "report: " + (dir / "summary.json").string() +
                               ": phases.learning.tadell.curve.mean[3] is a string, not a number "
                               "or null";
  for (int reader = 0; reader < 3; ++reader) {
    try {
      if (reader == 0) Report({dir.string()}, ReportFormat::kText);
      if (reader == 1) Report({dir.string()}, ReportFormat::kJson);
      if (reader == 2) HeadlineReport(dir.string());
      ADD_FAILURE() << "reader " << reader << " accepted it";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
  WriteFileAtomic(dir / "summary.json", "{}\n");
  EXPECT_THROW(ReadRunSummary(dir.string()), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tadell
