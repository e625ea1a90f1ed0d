// The shared machinery's guards: saved models checked for numbers at merge
// (ModelNumbersProblem), configs compared after normalising (sweep points),
// the directories --force may not move (RefuseForceOn), where a number of a
// summary.json overflows, and the basis system's size checked before it is
// allocated.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/check.h"
#include "results/summary_schema.h"
#include "runs/run_dir.h"
#include "runs/units.h"
#include "sparse/basis.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json SavedModels() {
  return json::parse(R"([
    {"file": "tadell_trial0.json",
     "model": {"method": "tadell", "k": 2, "mu": 0.1, "rho_auto": true,
               "L": [[1.5, -2], [0, 3e-9]],
               "test": [{"task_name": "b", "theta": [1, 2]}],
               "table": [[null, 1], [2, null]]}}])");
}

TEST(ModelNumbers, EveryValueIsANumberUnlessItsKeyHoldsTextOrNull) {
  const std::vector<std::string> text = {"file", "method", "rho_auto", "task_name"};
  EXPECT_EQ(ModelNumbersProblem(SavedModels(), text, {"table"}), "");
  // The table's nulls are allowed only where declared.
  EXPECT_EQ(ModelNumbersProblem(SavedModels(), text, {}),
            "models[0].model.table[0][0] is null, where a number belongs");
  json m = SavedModels();
  m[0]["model"]["L"][1][1] = "x";
  EXPECT_EQ(ModelNumbersProblem(m, text, {"table"}),
            "models[0].model.L[1][1] is \"x\", where a number belongs");
  m = SavedModels();
  m[0]["model"]["mu"] = nullptr;
  EXPECT_EQ(ModelNumbersProblem(m, text, {"table"}),
            "models[0].model.mu is null, where a number belongs");
  m = SavedModels();
  m[0]["model"]["test"][0]["theta"][0] = true;
  EXPECT_EQ(ModelNumbersProblem(m, text, {"table"}),
            "models[0].model.test[0].theta[0] is true, where a number belongs");
  // A long value is cut.
  m = SavedModels();
  m[0]["model"]["k"] = std::string(1000, 'x');
  EXPECT_LT(ModelNumbersProblem(m, text, {"table"}).size(), 120u);
}

TEST(NormalizedConfig, EqualValuesGiveEqualTextsAndOthersDoNot) {
  EXPECT_EQ(NormalizedConfig("a: {b: -0, c: [0, -0.0]}\nd: 1\n"),
            NormalizedConfig("d: 1\na: {c: [0, 0], b: 0}\n"));
  EXPECT_NE(NormalizedConfig("a: -1\n"), NormalizedConfig("a: 1\n"));
  EXPECT_NE(NormalizedConfig("a: -0.5\n"), NormalizedConfig("a: 0.5\n"));
  EXPECT_NE(NormalizedConfig("a: \"-0x\"\n"), NormalizedConfig("a: \"0x\"\n"));
}

class ForceGuardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::weakly_canonical(fs::temp_directory_path()) /
           ("tadell_force_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_ / "work" / "sub");
    fs::create_directories(dir_ / "checkout" / ".git");
    fs::create_directories(dir_ / "data");
    fs::create_directories(dir_ / "old_run");
    std::ofstream(dir_ / "data" / "d.csv") << "x\n";
    cwd_ = fs::current_path();
    fs::current_path(dir_ / "work");
  }
  void TearDown() override {
    fs::current_path(cwd_);
    fs::remove_all(dir_);
  }
  std::string Refusal(const fs::path& d, const std::vector<std::string>& inputs = {}) {
    try {
      RefuseForceOn(d, d.string(), inputs);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_, cwd_;
};

TEST_F(ForceGuardTest, TheWorkingDirectoryItsAncestorsACheckoutAndTheInputsAreRefused) {
  EXPECT_NE(Refusal(dir_ / "work").find("it is the working directory"), std::string::npos);
  EXPECT_NE(Refusal(dir_ / "work" / "sub" / "..").find("it is the working directory"),
            std::string::npos);
  EXPECT_NE(Refusal(dir_).find("it holds the working directory"), std::string::npos);
  EXPECT_NE(Refusal("/").find("it holds the working directory"), std::string::npos);
  EXPECT_NE(Refusal(dir_ / "checkout").find("it holds .git"), std::string::npos);
  const std::string data = (dir_ / "data" / "d.csv").string();
  EXPECT_NE(Refusal(dir_ / "data", {"../data/d.csv"}).find("it holds ../data/d.csv"),
            std::string::npos);
  EXPECT_NE(Refusal(dir_ / "data", {data}).find("which this run reads"), std::string::npos);
  // What --force is for: an old run's directory, and a subdirectory of the
  // working directory.
  EXPECT_EQ(Refusal(dir_ / "old_run", {data}), "");
  EXPECT_EQ(Refusal("sub", {data}), "");
  // A sibling whose name starts like the data's directory is not it.
  fs::create_directories(dir_ / "dat");
  EXPECT_EQ(Refusal(dir_ / "dat", {data}), "");
}

TEST(JsonOverflowPlace, NamesTheLineColumnAndKeyOfTheFirstOverflow) {
  EXPECT_EQ(JsonOverflowPlace("{\n  \"a\": 1e300,\n  \"b\": [1, -1e400]\n}"),
            ":3:12, key 'b', -1e400");
  EXPECT_EQ(JsonOverflowPlace("{\"x\\\"y\": \"1e400\", \"n\": 2e999}"), ":1:24, key 'n', 2e999");
  EXPECT_EQ(JsonOverflowPlace("{\"a\": 1.7976931348623157e308}"), "");
}

TEST(BasisSystemSize, AProductBeyondAnyMachineIsACheckNotAnOverflow) {
  // 2^16 rows and k = 2^16: rows k = 2^32 overflows an int.
  EXPECT_THROW(OnlineBasis(1 << 16, 1 << 16, 1.0), CheckError);
  EXPECT_THROW(OnlineBasis(0, 2, 1.0), CheckError);
  const OnlineBasis small(3, 2, 1.0);
  EXPECT_EQ(small.Solve().rows(), 3);
  EXPECT_EQ(small.Solve().cols(), 2);
}

}  // namespace
}  // namespace tadell
