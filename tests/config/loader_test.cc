// The YAML loader (lib/config/loader.h) on small options structs defined
// here, whose error messages can be checked exactly, and on the real
// ExperimentConfig. The positions are those of the files each test writes,
// so every line:column below can be counted by eye.
#include "config/loader.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/files.h"
#include "rl/config.h"

namespace tadell::config {
namespace {

namespace fs = std::filesystem;

// gmock is not linked into tadell_tests, so substring checks are spelled out;
// the message shows the whole text on failure.
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in:\n" << text;
}
::testing::AssertionResult StartsWith(const std::string& text, const std::string& prefix) {
  if (text.starts_with(prefix)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << prefix << "' does not start:\n" << text;
}

struct Inner {
  double rate = 0.5;
  int count = 3;

  template <class V>
  void Visit(V& v) {
    v("rate", rate, "a rate", Positive());
    v("count", count, "a count", AtLeast(1));
  }
};

struct Outer {
  int trials = 1;
  std::string mode = "fast";
  bool flag = false;
  std::vector<double> weights;
  Inner inner;

  template <class V>
  void Visit(V& v) {
    v("trials", trials, "trials", AtLeast(1));
    v("mode", mode, "mode", OneOf{{"fast", "slow"}});
    v("flag", flag, "a flag");
    v("weights", weights, "weights", Between(-1.0, 1.0));
    v("inner", inner, "nested options");
  }
};

void NoValidation(const Outer&, Context&) {}

// A fresh directory per test (tests may run in parallel under ctest).
class LoaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        fs::temp_directory_path() / ("tadell_loader_" + std::string(info->name()) + "_" +
                                     std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << content;
    return path;
  }

  // The errors of loading `file`; empty when it loads.
  static std::vector<std::string> OuterErrors(const std::string& file,
                                              const std::vector<std::string>& overrides = {}) {
    Outer o;
    try {
      Load(file, overrides, o, NoValidation);
    } catch (const ConfigError& e) {
      return e.errors();
    }
    return {};
  }
  static std::vector<std::string> ExperimentErrors(const std::string& file,
                                                   const std::vector<std::string>& overrides = {}) {
    try {
      LoadExperimentConfig(file, overrides);
    } catch (const ConfigError& e) {
      return e.errors();
    }
    return {};
  }

  fs::path dir_;
};

TEST_F(LoaderTest, AnEmptyMappingGivesValidExperimentDefaults) {
  const std::string file = Write("braces.yaml", "{}\n");
  ExperimentConfig loaded;
  ASSERT_NO_THROW(loaded = LoadExperimentConfig(file, {}));
  ExperimentConfig defaults;
  // Every field keeps its in-class default and passes the cross-field checks.
  EXPECT_EQ(ToYaml(loaded, false), ToYaml(defaults, false));
}

// A file with no document at all would run every default silently: the
// wrong file, most likely (or CR-only line endings, which read as one line).
TEST_F(LoaderTest, AFileWithoutKeysIsRefusedUnlessOverridesGiveThem) {
  for (const std::string text : {"", "# nothing set\n", "\n\n", "  \n\t\n", "~\n", "---\n...\n"}) {
    const std::string file = Write("nothing.yaml", text);
    Outer o;
    const std::vector<std::string> errors = OuterErrors(file, {});
    ASSERT_EQ(errors.size(), 1u) << text;
    EXPECT_EQ(errors[0], file + ": no keys: is this the right file? (it is empty or only "
                                "comments; for every default write {})");
    EXPECT_NO_THROW(Load(file, {"trials=2"}, o, NoValidation));
    EXPECT_EQ(o.trials, 2);
  }
}

TEST_F(LoaderTest, CarriageReturnsAloneAreRefusedWithTheirLine) {
  const std::string file = Write("cr.yaml", "# a comment\ntrials: 2\rseed: 3\r");
  Outer o;
  const std::vector<std::string> errors = OuterErrors(file, {});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].rfind(file + ":2:10: a line ends in a carriage return alone", 0), 0u)
      << errors[0];
  // CRLF is a line break.
  EXPECT_NO_THROW(Load(Write("crlf.yaml", "trials: 2\r\n"), {}, o, NoValidation));
  EXPECT_EQ(o.trials, 2);
}

TEST_F(LoaderTest, AFileLargerThanAnyConfigIsRefusedBeforeParsing) {
  // A list of a million entries: parsing it would take over a GiB.
  std::string big = "trials: [";
  while (big.size() <= kMaxConfigBytes) big += "1, 1, 1, 1, 1, 1, 1, 1, ";
  const std::string file = Write("big.yaml", big + "1]\n");
  const std::vector<std::string> errors = OuterErrors(file, {});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ": more than 1 MiB, larger than any config: is this the right file?");
}

struct NamedRun {
  std::string name = "run";
  template <class V>
  void Visit(V& v) {
    v("name", name, "run name", RunName{});
  }
};
void NoNameValidation(const NamedRun&, Context&) {}

TEST_F(LoaderTest, ARunNameIsCheckedWhereItIsRead) {
  NamedRun n;
  std::vector<std::string> errors;
  try {
    Load(Write("name.yaml", "name: " + std::string(300, 'n') + "\n"), {}, n, NoNameValidation);
  } catch (const ConfigError& e) {
    errors = e.errors();
  }
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find(":1:1: 'name' = 'nnnn"), std::string::npos) << errors[0];
  EXPECT_NE(errors[0].find("is 300 bytes long, more than 255"), std::string::npos) << errors[0];
  for (const std::string bad : {"", ".", "..", "a/b", "a\x01"}) EXPECT_NE(RunNameProblem(bad), "");
  EXPECT_EQ(RunNameProblem(std::string(255, 'n')), "");
  EXPECT_NO_THROW(Load(Write("ok.yaml", "name: fine\n"), {}, n, NoNameValidation));
  EXPECT_EQ(n.name, "fine");
}

TEST_F(LoaderTest, CommentsBesideKeysGiveDefaultsForTheRest) {
  const std::string file = Write("comment.yaml", "# nothing else set\nflag: false\n");
  Outer o;
  ASSERT_NO_THROW(Load(file, {}, o, NoValidation));
  EXPECT_EQ(o.trials, 1);
  EXPECT_EQ(o.inner.count, 3);
}

TEST_F(LoaderTest, ReadsEveryKind) {
  const std::string file = Write("ok.yaml",
                                 "trials: 4\n"
                                 "mode: slow\n"
                                 "flag: true\n"
                                 "weights: [0.25, -1, 1]\n"
                                 "inner: {rate: 2.5, count: 9}\n");
  Outer o;
  ASSERT_NO_THROW(Load(file, {}, o, NoValidation));
  EXPECT_EQ(o.trials, 4);
  EXPECT_EQ(o.mode, "slow");
  EXPECT_TRUE(o.flag);
  EXPECT_EQ(o.weights, (std::vector<double>{0.25, -1, 1}));
  EXPECT_EQ(o.inner.rate, 2.5);
  EXPECT_EQ(o.inner.count, 9);
}

TEST_F(LoaderTest, UnknownNestedKeyNamesPositionKeyAllowedAndSuggestion) {
  const std::string file = Write("unknown.yaml",
                                 "trials: 2\n"
                                 "inner:\n"
                                 "  rate: 0.1\n"
                                 "  cuont: 4\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file +
                           ":4:3: unknown key 'inner.cuont' (did you mean 'inner.count'?); "
                           "allowed keys in 'inner': rate, count");
}

TEST_F(LoaderTest, UnknownTopLevelKeyListsTopLevelKeys) {
  const std::string top = Write("top.yaml", "trials: 2\nmdoe: fast\n");
  const auto top_errors = OuterErrors(top);
  ASSERT_EQ(top_errors.size(), 1u);
  EXPECT_EQ(top_errors[0], top +
                               ":2:1: unknown key 'mdoe' (did you mean 'mode'?); allowed "
                               "top-level keys: trials, mode, flag, weights, inner");
}

TEST_F(LoaderTest, UnknownKeyFarFromEveryNameHasNoSuggestion) {
  const std::string file = Write("unknown.yaml", "zzzzzzzz: 1\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0], ":1:1: unknown key 'zzzzzzzz'"));
  EXPECT_FALSE(Contains(errors[0], "did you mean"));
}

TEST_F(LoaderTest, UnknownExperimentKeyListsRealKeys) {
  const std::string file = Write("exp.yaml",
                                 "name: x\n"
                                 "pg:\n"
                                 "  sigma: 0.5\n"
                                 "  lerning_rate: 0.3\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0], file + ":4:3: unknown key 'pg.lerning_rate'"));
  EXPECT_TRUE(Contains(errors[0], "did you mean 'pg.learning_rate'?"));
  // The list follows PgOptions::Visit; check its start and a few members
  // rather than every key, so adding an option does not break this test.
  EXPECT_TRUE(Contains(errors[0], "allowed keys in 'pg': learner, sigma, learning_rate, "));
  for (const char* key : {"trajectories", "gamma", "theta_init"})
    EXPECT_TRUE(Contains(errors[0], key));
}

TEST_F(LoaderTest, StringWhereIntegerExpected) {
  const std::string file = Write("type.yaml", "mode: fast\ntrials: two\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":2:1: 'trials' must be an integer, got 'two'");
}

TEST_F(LoaderTest, FractionWhereIntegerExpected) {
  const std::string file = Write("type.yaml", "trials: 2.5\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":1:1: 'trials' must be an integer, got '2.5'");
}

TEST_F(LoaderTest, ListWhereNumberExpected) {
  const std::string file = Write("type.yaml", "inner:\n  rate: [1, 2]\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":2:3: 'inner.rate' must be a number, got a list");
}

TEST_F(LoaderTest, MappingWhereScalarExpected) {
  const std::string file = Write("type.yaml", "trials:\n  a: 1\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":1:1: 'trials' must be an integer, got a mapping");
}

TEST_F(LoaderTest, ScalarWhereMappingExpected) {
  const std::string file = Write("type.yaml", "trials: 1\ninner: 3\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":2:1: 'inner' must be a mapping of keys, got '3'");
}

TEST_F(LoaderTest, OtherWrongTypes) {
  const std::string file = Write("type.yaml",
                                 "flag: yes please\n"
                                 "weights: 0.5\n"
                                 "mode: [fast]\n"
                                 "inner: {rate: abc}\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0], file + ":3:1: 'mode' must be a string, got a list");
  EXPECT_EQ(errors[1], file + ":1:1: 'flag' must be true or false, got 'yes please'");
  EXPECT_EQ(errors[2], file + ":2:1: 'weights' must be a list of numbers, got '0.5'");
  EXPECT_EQ(errors[3], file + ":4:9: 'inner.rate' must be a number, got 'abc'");
}

TEST_F(LoaderTest, NonFiniteNumbersAreRejected) {
  const std::string file = Write("type.yaml", "inner: {rate: nan}\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0], "'inner.rate' must be a number, got 'nan'"));
}

TEST_F(LoaderTest, NegativeSeedIsNotANonNegativeInteger) {
  const std::string file = Write("seed.yaml", "seed: -1\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":1:1: 'seed' must be a non-negative integer, got '-1'");
}

TEST_F(LoaderTest, ZeroTrialsIsOutOfRange) {
  const std::string file = Write("range.yaml", "name: r\ntrials: 0\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":2:1: 'trials' must be >= 1, got 0");
}

TEST_F(LoaderTest, NegativeSigmaIsOutOfRange) {
  const std::string file = Write("range.yaml", "pg:\n  sigma: -0.5\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":2:3: 'pg.sigma' must be > 0, got -0.5");
}

TEST_F(LoaderTest, ClosedIntervalAndListEntriesNameTheRange) {
  const std::string file = Write("range.yaml", "pg: {gamma: 1.5}\nweights: [0, 2]\n");
  const auto gamma = ExperimentErrors(file);
  // ExperimentConfig has no 'weights': the range error and the unknown key
  // are both reported.
  ASSERT_EQ(gamma.size(), 2u);
  EXPECT_EQ(gamma[0], file + ":1:6: 'pg.gamma' must be in [0, 1], got 1.5");
  EXPECT_TRUE(Contains(gamma[1], ":2:1: unknown key 'weights'"));

  const std::string outer = Write("weights.yaml", "weights: [0, 2]\n");
  const auto errors = OuterErrors(outer);
  ASSERT_EQ(errors.size(), 1u);
  // A list entry's error points at the entry.
  EXPECT_EQ(errors[0], outer + ":1:14: 'weights' entry 1 must be in [-1, 1], got 2");
}

TEST_F(LoaderTest, UnknownChoiceListsAllowedValues) {
  const std::string file = Write("choice.yaml",
                                 "domain: {name: cartpoel}\n"
                                 "methods: [pgg]\n"
                                 "experiments: [learning, learning]\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_TRUE(Contains(errors[0], file + ":1:10: 'domain.name' is 'cartpoel'; allowed: "));
  EXPECT_TRUE(Contains(errors[0], "sm"));
  EXPECT_TRUE(Contains(errors[0], "(did you mean 'cartpole'?)"));
  EXPECT_TRUE(Contains(errors[1], file + ":2:11: 'methods' entry 'pgg' is unknown; allowed: "));
  EXPECT_TRUE(Contains(errors[1], "(did you mean 'pg'?)"));
  EXPECT_EQ(errors[2], file + ":3:25: 'experiments' lists 'learning' twice");
}

TEST_F(LoaderTest, SeveralErrorsAreReportedTogether) {
  const std::string file = Write("many.yaml",
                                 "trials: 0\n"
                                 "mode: medium\n"
                                 "extra: 1\n"
                                 "inner:\n"
                                 "  rate: -1\n"
                                 "  count: x\n");
  Outer o;
  try {
    Load(file, {}, o, NoValidation);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    ASSERT_EQ(e.errors().size(), 5u);
    EXPECT_EQ(e.errors()[0], file + ":1:1: 'trials' must be >= 1, got 0");
    EXPECT_EQ(e.errors()[1], file + ":2:1: 'mode' is 'medium'; allowed: fast, slow");
    EXPECT_EQ(e.errors()[2], file + ":5:3: 'inner.rate' must be > 0, got -1");
    EXPECT_EQ(e.errors()[3], file + ":6:3: 'inner.count' must be an integer, got 'x'");
    EXPECT_TRUE(Contains(e.errors()[4], file + ":3:1: unknown key 'extra'"));
    // what() is what the CLI prints: every error, one per line.
    const std::string what = e.what();
    for (const auto& line : e.errors()) EXPECT_TRUE(Contains(what, line));
    EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 4);
  }
  // Nothing half-read is left behind for a caller that ignores the error.
  EXPECT_EQ(o.trials, 1);
}

TEST_F(LoaderTest, OverridesSetScalarsAndNestedKeys) {
  const std::string file = Write("base.yaml", "name: base\ntrials: 5\npg: {sigma: 0.5}\n");
  const ExperimentConfig c =
      LoadExperimentConfig(file, {"trials=2", "pg.learning_rate=0.3", "methods=[pg]"});
  EXPECT_EQ(c.trials, 2);
  EXPECT_EQ(c.pg.learning_rate, 0.3);
  EXPECT_EQ(c.pg.sigma, 0.5);  // siblings in the file are kept
  EXPECT_EQ(c.methods, std::vector<std::string>{"pg"});
}

TEST_F(LoaderTest, OverridesCreateMissingMappings) {
  const std::string file = Write("empty.yaml", "");
  const ExperimentConfig c =
      LoadExperimentConfig(file, {"domain.horizon=3", "evaluation.iterations=0"});
  EXPECT_EQ(c.domain.horizon, 3);
  EXPECT_EQ(c.domain.name, "sm");  // the rest of the created mapping is defaulted
  EXPECT_EQ(c.evaluation.iterations, 0);
}

TEST_F(LoaderTest, LaterOverrideWins) {
  const std::string file = Write("empty.yaml", "");
  const ExperimentConfig c = LoadExperimentConfig(file, {"trials=2", "trials=3"});
  EXPECT_EQ(c.trials, 3);
}

TEST_F(LoaderTest, OverrideThroughAScalarIsAnError) {
  const std::string file = Write("base.yaml", "trials: 2\n");
  const auto through_file = ExperimentErrors(file, {"trials.x=1"});
  ASSERT_EQ(through_file.size(), 1u);
  EXPECT_TRUE(Contains(through_file[0], "command-line override 'trials.x=1'"));
  EXPECT_TRUE(Contains(through_file[0], "'trials' is not a mapping"));

  const auto through_override = ExperimentErrors(file, {"domain=sm", "domain.horizon=3"});
  ASSERT_EQ(through_override.size(), 1u);
  EXPECT_TRUE(Contains(through_override[0], "command-line override 'domain.horizon=3'"));
  EXPECT_TRUE(Contains(through_override[0], "'domain' is not a mapping"));
}

TEST_F(LoaderTest, ErrorsInOverriddenKeysNameTheOverride) {
  const std::string file = Write("base.yaml", "name: base\ntrials: 2\n");
  const auto errors = ExperimentErrors(file, {"trials=0", "pg.lerning_rate=0.3", "pg.sigma=abc"});
  ASSERT_EQ(errors.size(), 3u);
  // The file's trials: 2 at 2:1 is not where the bad value came from.
  EXPECT_EQ(errors[0], "command-line override 'trials=0': 'trials' must be >= 1, got 0");
  EXPECT_EQ(errors[1],
            "command-line override 'pg.sigma=abc': 'pg.sigma' must be a number, got 'abc'");
  EXPECT_TRUE(Contains(errors[2],
                       "command-line override 'pg.lerning_rate=0.3': unknown key "
                       "'pg.lerning_rate' (did you mean 'pg.learning_rate'?)"));
  for (const auto& e : errors) EXPECT_FALSE(Contains(e, file));
}

TEST_F(LoaderTest, OverrideOfAWholeMappingCoversItsKeys) {
  const std::string file = Write("base.yaml", "pg:\n  sigma: 0.5\n");
  const auto errors = ExperimentErrors(file, {"pg={sigma: -1}"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "command-line override 'pg={sigma: -1}': 'pg.sigma' must be > 0, got -1");
}

TEST_F(LoaderTest, MalformedOverrides) {
  const std::string file = Write("base.yaml", "trials: 2\n");
  const auto errors = ExperimentErrors(file, {"trials", "=3", "pg..sigma=1", "trials=[1,"});
  ASSERT_EQ(errors.size(), 4u);
  EXPECT_EQ(errors[0], "command-line override 'trials': must look like key.path=value");
  EXPECT_EQ(errors[1], "command-line override '=3': must look like key.path=value");
  EXPECT_EQ(errors[2], "command-line override 'pg..sigma=1': empty key in 'pg..sigma'");
  EXPECT_TRUE(StartsWith(errors[3], "command-line override 'trials=[1,': bad YAML value"));
  // None of them is the file's fault.
  for (const auto& e : errors) EXPECT_FALSE(Contains(e, file));
}

TEST_F(LoaderTest, YamlSyntaxErrorNamesLine) {
  const std::string file = Write("syntax.yaml",
                                 "trials: 2\n"
                                 "inner: {rate: 1\n"
                                 "mode: fast\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0], "YAML syntax error"));
  // The unclosed flow mapping opened on line 2 is detected on line 3.
  EXPECT_TRUE(StartsWith(errors[0], file + ":3:"));
}

TEST_F(LoaderTest, TabIndentationIsASyntaxErrorWithLine) {
  const std::string file = Write("tab.yaml", "inner:\n\trate: 1\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0], "YAML syntax error"));
  EXPECT_TRUE(StartsWith(errors[0], file + ":2:"));
}

TEST_F(LoaderTest, TopLevelMustBeAMapping) {
  const std::string file = Write("list.yaml", "- trials: 2\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":1:1: a config must be a mapping of keys, got a list");
}

TEST_F(LoaderTest, MissingFile) {
  const std::string file = (dir_ / "does_not_exist.yaml").string();
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ": cannot open config file");
  // The CLI maps InputError to exit status 2.
  EXPECT_THROW(LoadExperimentConfig(file, {}), InputError);
}

TEST_F(LoaderTest, CrossFieldThetaInitLength) {
  // sm has ds = 2, da = 1, so d = 2.
  const std::string file = Write("theta.yaml",
                                 "domain: {name: sm}\n"
                                 "pg:\n"
                                 "  theta_init: [0.1, 0.2, 0.3]\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file +
                           ":3:3: 'pg.theta_init' has 3 entries; domain 'sm' needs d = ds * da = "
                           "2 (or [] for zeros)");
  EXPECT_NO_THROW(LoadExperimentConfig(file, {"pg.theta_init=[0.1, 0.2]"}));
  EXPECT_NO_THROW(LoadExperimentConfig(file, {"pg.theta_init=[]"}));
  // The same length is right for cartpole (ds = 4).
  EXPECT_NO_THROW(
      LoadExperimentConfig(file, {"pg.theta_init=[1, 2, 3, 4]", "domain.name=cartpole"}));
}

TEST_F(LoaderTest, CrossFieldStartBoxSize) {
  const std::string file = Write("box.yaml",
                                 "domain:\n"
                                 "  name: sm\n"
                                 "  start_box: [[-1, 1]]\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file +
                           ":3:3: 'domain.start_box' has 1 rows; domain 'sm' has 2 state "
                           "coordinates");
  const ExperimentConfig ok = LoadExperimentConfig(file, {"domain.start_box=[[-1, 1], [0, 0.5]]"});
  ASSERT_EQ(ok.StartBox().size(), 2u);
  EXPECT_EQ(ok.StartBox()[1].hi, 0.5);
}

TEST_F(LoaderTest, StartBoxRowsMustBeOrderedPairs) {
  const std::string file = Write("box.yaml", "domain: {start_box: [[1, -1], [0, 1]]}\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0],
                       ":1:22: 'domain.start_box' must be a list of [lo, hi] pairs "
                       "with lo <= hi, each finite; entry 0 is [1, -1]"));
  const std::string triple = Write("triple.yaml", "domain: {start_box: [[1, 2, 3], [0, 1]]}\n");
  const auto triple_errors = ExperimentErrors(triple);
  ASSERT_EQ(triple_errors.size(), 1u);
  EXPECT_TRUE(Contains(triple_errors[0], "entry 0 is a list"));
}

TEST_F(LoaderTest, CrossFieldChecksWaitForPerKeyErrors) {
  // With a bad domain name the theta_init length cannot be judged; only the
  // per-key error is reported, not a confusing second one.
  const std::string file =
      Write("both.yaml", "domain: {name: nope}\npg: {theta_init: [1, 2, 3]}\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0], "'domain.name' is 'nope'"));
}

TEST_F(LoaderTest, OtherCrossFieldChecks) {
  const std::string file = Write("x.yaml", "name: a/b\nmethods: []\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], file + ":2:1: 'methods' must name at least one method");
  EXPECT_EQ(errors[1], file + ":1:1: 'name' must be a non-empty name without '/'");
}

// --- Strict reading: repeated keys, documents, list entries, overrides ---

TEST_F(LoaderTest, DuplicateTopLevelKeyNamesBothLines) {
  // yaml-cpp would give trials = 2 (the first) without a word.
  const std::string file = Write("dup.yaml", "trials: 2\nmode: fast\ntrials: 5\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":3:1: duplicate key 'trials' (first at line 1)");
}

TEST_F(LoaderTest, DuplicateSectionIsNotDropped) {
  // A second `pg:` would drop the whole first section (or the second).
  const std::string file = Write("dup.yaml",
                                 "name: x\n"
                                 "pg:\n"
                                 "  sigma: 0.5\n"
                                 "trials: 1\n"
                                 "pg:\n"
                                 "  gamma: 0.9\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":5:1: duplicate key 'pg' (first at line 2)");
}

TEST_F(LoaderTest, DuplicateKeysAreFoundAtEveryLevel) {
  const std::string file = Write("dup.yaml",
                                 "inner:\n"
                                 "  rate: 1\n"
                                 "  count: 2\n"
                                 "  rate: 3\n"
                                 "flag: true\n"
                                 "\"flag\": false\n"
                                 "extra:\n"
                                 "  - {a: 1, a: 2}\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0], file + ":4:3: duplicate key 'inner.rate' (first at line 2)");
  // Quoting does not make a key another key.
  EXPECT_EQ(errors[1], file + ":6:1: duplicate key 'flag' (first at line 5)");
  // Inside a list, and under a key the schema does not know.
  EXPECT_EQ(errors[2], file + ":8:12: duplicate key 'extra[0].a' (first at line 8)");

  const std::string flow = Write("flow.yaml", "inner: {rate: 1, rate: 2}\n");
  const auto flow_errors = OuterErrors(flow);
  ASSERT_EQ(flow_errors.size(), 1u);
  EXPECT_EQ(flow_errors[0], flow + ":1:18: duplicate key 'inner.rate' (first at line 1)");
}

TEST_F(LoaderTest, DuplicateKeyInAnOverrideValueNamesTheOverride) {
  const std::string file = Write("base.yaml", "trials: 2\n");
  const auto errors = ExperimentErrors(file, {"pg={sigma: 1, sigma: 2}"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "command-line override 'pg={sigma: 1, sigma: 2}': duplicate key 'pg.sigma'");
}

TEST_F(LoaderTest, NonScalarKeyIsAnError) {
  const std::string file = Write("key.yaml", "trials: 1\n? [a, b]\n: 1\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], file + ":2:3: a key must be a name, got a list");
}

TEST_F(LoaderTest, SecondDocumentIsAnErrorNamingItsLine) {
  // YAML::Load would read only the first document: trials = 2.
  const std::string file = Write("two.yaml", "trials: 2\n---\ntrials: 5\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0],
            file + ":3:1: a second YAML document (after '---'); a config is one document");
  // An empty first document does not hide a second either.
  const std::string empty_first = Write("empty_first.yaml", "---\n---\ntrials: 5\n");
  const auto more = OuterErrors(empty_first);
  ASSERT_EQ(more.size(), 1u);
  EXPECT_TRUE(StartsWith(more[0], empty_first + ":3:1: a second YAML document"));
}

TEST_F(LoaderTest, LeadingOrTrailingDocumentMarkersAreFine) {
  const std::string file = Write("markers.yaml", "---\ntrials: 4\n---\n");
  Outer o;
  ASSERT_NO_THROW(Load(file, {}, o, NoValidation));
  EXPECT_EQ(o.trials, 4);
}

TEST_F(LoaderTest, RecursiveAliasIsAnErrorNotAHang) {
  const std::string file = Write("alias.yaml", "trials: 1\nextra: &a [*a]\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0], "'extra' is nested too deeply or too large")) << errors[0];
  EXPECT_TRUE(Contains(errors[0], "a recursive alias?")) << errors[0];
  EXPECT_TRUE(StartsWith(errors[0], file + ":2:"));
  // Ten levels of ten aliases each would be 10^10 nodes to walk.
  std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 10; ++level) {
    const std::string prev = "*a" + std::to_string(level - 1);
    bomb += "a" + std::to_string(level) + ": &a" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) bomb += (i ? ", " : "") + prev;
    bomb += "]\n";
  }
  const auto bomb_errors = OuterErrors(Write("bomb.yaml", bomb));
  ASSERT_FALSE(bomb_errors.empty());
  EXPECT_TRUE(Contains(bomb_errors[0], "is nested too deeply or too large"));
}

TEST_F(LoaderTest, EveryUnknownNameOfAListIsReported) {
  const std::string file = Write("names.yaml",
                                 "methods: [pg, tadel, pgella]\n"
                                 "experiments:\n"
                                 "  - learnin\n"
                                 "  - zero_shot\n"
                                 "  - zero_sht\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 4u);
  // Each at its own entry, each with its suggestion.
  EXPECT_TRUE(StartsWith(errors[0], file + ":1:15: 'methods' entry 'tadel' is unknown; allowed: "));
  EXPECT_TRUE(Contains(errors[0], "(did you mean 'tadell'?)"));
  EXPECT_TRUE(StartsWith(errors[1], file + ":1:22: 'methods' entry 'pgella' is unknown"));
  EXPECT_TRUE(Contains(errors[1], "(did you mean 'pg_ella'?)"));
  EXPECT_TRUE(StartsWith(errors[2], file + ":3:5: 'experiments' entry 'learnin' is unknown"));
  EXPECT_TRUE(Contains(errors[2], "(did you mean 'learning'?)"));
  EXPECT_TRUE(StartsWith(errors[3], file + ":5:5: 'experiments' entry 'zero_sht' is unknown"));
  EXPECT_TRUE(Contains(errors[3], "(did you mean 'zero_shot'?)"));
}

TEST_F(LoaderTest, EveryBadNumberOfAListIsReported) {
  const std::string file = Write("numbers.yaml", "weights: [2, x, 0.5, -3]\n");
  const auto errors = OuterErrors(file);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0], file + ":1:11: 'weights' entry 0 must be in [-1, 1], got 2");
  EXPECT_EQ(errors[1], file + ":1:14: 'weights' entry 1 must be a number, got 'x'");
  EXPECT_EQ(errors[2], file + ":1:22: 'weights' entry 3 must be in [-1, 1], got -3");
}

TEST_F(LoaderTest, BadListEntriesOfAnOverrideNameTheOverride) {
  const std::string file = Write("base.yaml", "methods: [pg]\n");
  const auto errors = ExperimentErrors(file, {"methods=[tadel, pg, pgella]"});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_TRUE(StartsWith(errors[0],
                         "command-line override 'methods=[tadel, pg, pgella]': "
                         "'methods' entry 'tadel' is unknown"));
  EXPECT_TRUE(StartsWith(errors[1],
                         "command-line override 'methods=[tadel, pg, pgella]': "
                         "'methods' entry 'pgella' is unknown"));
}

TEST_F(LoaderTest, UnknownKeyCreatedByAnOverrideNamesTheOverride) {
  const std::string file = Write("base.yaml", "name: base\ntrials: 2\n");
  const auto errors = ExperimentErrors(file, {"foo.bar=1", "pgg.sigma=1"});
  ASSERT_EQ(errors.size(), 2u);
  // Not "base.yaml: unknown key 'foo'": the file has no foo.
  EXPECT_TRUE(StartsWith(errors[0],
                         "command-line override 'foo.bar=1': unknown key 'foo.bar'; "
                         "allowed top-level keys: name, "));
  EXPECT_TRUE(StartsWith(errors[1],
                         "command-line override 'pgg.sigma=1': unknown key "
                         "'pgg.sigma' (did you mean 'pg.sigma'?)"));
  for (const auto& e : errors) EXPECT_FALSE(Contains(e, file));
}

TEST_F(LoaderTest, CrossFieldErrorOfAnOverriddenKeyNamesTheOverride) {
  const std::string file = Write("base.yaml", "name: base\ntune:\n  mu: [1, 10]\n");
  const auto errors = ExperimentErrors(file, {"tune.k=[1,1]"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0], "command-line override 'tune.k=[1,1]': 'tune.k' repeats a value");
  // The same value in the file is the file's, at the key itself.
  const std::string in_file = Write("tune.yaml", "name: base\ntune:\n  k: [1, 1]\n");
  const auto file_errors = ExperimentErrors(in_file);
  ASSERT_EQ(file_errors.size(), 1u);
  EXPECT_EQ(file_errors[0], in_file + ":3:3: 'tune.k' repeats a value");
}

TEST_F(LoaderTest, ExperimentKeysAreCheckedOnlyWhenTheExperimentRuns) {
  // runtime.tasks beyond tasks.train is harmless while `runtime` is not run.
  const std::string file = Write("runtime.yaml",
                                 "tasks: {train: 3}\n"
                                 "runtime: {tasks: [5, 10]}\n"
                                 "experiments: [learning]\n");
  EXPECT_TRUE(ExperimentErrors(file).empty());
  const auto errors = ExperimentErrors(file, {"experiments=[learning, runtime]"});
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], file +
                           ":2:11: 'runtime.tasks' entries must be whole numbers <= tasks.train "
                           "(3), got 5");
  EXPECT_TRUE(Contains(errors[1], "got 10"));
  // Their types and ranges are always checked.
  EXPECT_EQ(ExperimentErrors(file, {"runtime.tasks=[2.5]"}),
            std::vector<std::string>{
                "command-line override 'runtime.tasks=[2.5]': 'runtime.tasks' entries must be "
                "whole numbers <= tasks.train (3), got 2.5"});
  EXPECT_EQ(ExperimentErrors(file, {"runtime.tasks=[1]"}).size(), 1u);
}

TEST_F(LoaderTest, RuntimeTasksAreBoundedByTheTuningHalf) {
  // With tuning: true a run trains on (tune + 1) / 2 = 3 tasks, not on
  // tasks.train = 40: timing 4 of them would read past the task list.
  const std::string file = Write("tuning.yaml",
                                 "tuning: true\n"
                                 "tasks: {tune: 6}\n"
                                 "runtime: {tasks: [2, 4]}\n"
                                 "experiments: [runtime]\n");
  const auto errors = ExperimentErrors(file);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0], "<= the tuning run's training tasks (3, from tasks.tune), got 4"));
  EXPECT_TRUE(ExperimentErrors(file, {"runtime.tasks=[2, 3]"}).empty());
}

// The options of docs/method.md, section 8: read, defaulted, and each bad
// value an error naming file, line, column and key.
TEST_F(LoaderTest, DescriptorAndGammaWeightingOptions) {
  const ExperimentConfig defaults;
  EXPECT_EQ(defaults.descriptor.constant, 0.0);
  EXPECT_EQ(defaults.method_options.tadell.rho_scale, 1.0);
  EXPECT_EQ(defaults.method_options.tademtl.rho_scale, 1.0);
  EXPECT_EQ(defaults.pg.gamma_weight, GammaWeight::kCost);
  EXPECT_EQ(defaults.pg.hessian_horizon, 0);
  EXPECT_EQ(defaults.studies.subset_k, SubsetKRule::kAuto);

  const std::string file = Write("faithful.yaml",
                                 "descriptor: {constant: 30}\n"
                                 "tadell: {rho_scale: 900}\n"
                                 "tademtl: {rho_scale: 0.5}\n"
                                 "pg: {gamma_weight: normalized, hessian_horizon: 5}\n"
                                 "studies: {subset_k: keep}\n");
  const ExperimentConfig c = LoadExperimentConfig(file, {});
  EXPECT_EQ(c.descriptor.constant, 30.0);
  EXPECT_EQ(c.method_options.tadell.rho_scale, 900.0);
  EXPECT_EQ(c.method_options.tademtl.rho_scale, 0.5);
  EXPECT_EQ(c.pg.gamma_weight, GammaWeight::kNormalized);
  EXPECT_EQ(c.pg.hessian_horizon, 5);
  EXPECT_EQ(c.studies.subset_k, SubsetKRule::kKeep);
  EXPECT_EQ(c.studies.SubsetK(2, 4), 4);
  EXPECT_EQ(defaults.studies.SubsetK(2, 4), 3);

  const std::string bad = Write("bad.yaml",
                                "descriptor: {constant: many}\n"
                                "tadell: {rho_scale: 0}\n"
                                "tademtl: {rho_scale: -1}\n"
                                "pg: {gamma_weight: equal, hessian_horizon: -1}\n"
                                "studies: {subset_k: 3}\n"
                                "pg_ella: {rho_scale: 2}\n");
  const auto errors = ExperimentErrors(bad);
  const auto has = [&errors](const std::string& part) {
    return std::any_of(errors.begin(), errors.end(),
                       [&](const std::string& e) { return e.find(part) != std::string::npos; });
  };
  std::string all;
  for (const auto& e : errors) all += e + "\n";
  SCOPED_TRACE(all);
  EXPECT_EQ(errors.size(), 7u);
  EXPECT_TRUE(has(bad + ":1:14: 'descriptor.constant' must be a number, got 'many'"));
  EXPECT_TRUE(has(bad + ":2:10: 'tadell.rho_scale' must be > 0, got 0"));
  EXPECT_TRUE(has(bad + ":3:11: 'tademtl.rho_scale' must be > 0, got -1"));
  EXPECT_TRUE(has(bad + ":4:6: 'pg.gamma_weight' is 'equal'; allowed: cost, normalized"));
  EXPECT_TRUE(has(bad + ":4:27: 'pg.hessian_horizon' must be >= 0, got -1"));
  EXPECT_TRUE(has(bad + ":5:11: 'studies.subset_k' is '3'; allowed: auto, keep"));
  // PG-ELLA has no descriptor, hence no rho_scale.
  EXPECT_TRUE(has(bad + ":6:11: unknown key 'pg_ella.rho_scale'"));
}

// studies.subset_k: auto gives the subset of every feature k = features + 1,
// which must be within the basis limit 4 d when feature_subsets runs
// (repeated features are the one way to exceed it on sm, d = 2).
TEST_F(LoaderTest, SubsetKAutoIsWithinTheBasisLimit) {
  const std::string file = Write("subsets.yaml",
                                 "methods: [tadell]\n"
                                 "descriptor: {features: [m, m, m, m, m, m, m, m]}\n"
                                 "experiments: [learning]\n");
  EXPECT_TRUE(ExperimentErrors(file).empty());
  const auto errors = ExperimentErrors(file, {"experiments=[learning, feature_subsets]"});
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_TRUE(Contains(errors[0],
                       "'studies.subset_k: auto' gives the subset of all 8 descriptor "
                       "features k = 9, above the limit 4 d = 8"));
  EXPECT_TRUE(
      ExperimentErrors(file, {"experiments=[learning, feature_subsets]", "studies.subset_k=keep"})
          .empty());
}

// ToYaml of a loaded config, read back, gives the same config: the
// config.yaml written beside the results reproduces the run.
TEST_F(LoaderTest, RoundTripOfSmokeConfig) {
  const std::string smoke = std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml";
  const ExperimentConfig c = LoadExperimentConfig(smoke, {});
  ExperimentConfig copy = c;
  for (const bool comments : {true, false}) {
    const std::string text = ToYaml(copy, comments);
    const std::string file = Write(comments ? "with.yaml" : "without.yaml", text);
    ExperimentConfig back = LoadExperimentConfig(file, {});
    EXPECT_EQ(ToYaml(back, comments), text) << "comments=" << comments;
    EXPECT_EQ(ToYaml(back, false), ToYaml(copy, false)) << "comments=" << comments;
  }
  EXPECT_EQ(ResolvedYaml(c), ToYaml(copy, true));
  EXPECT_TRUE(Contains(ResolvedYaml(c), "# "));
  EXPECT_FALSE(Contains(ToYaml(copy, false), "#"));
}

TEST_F(LoaderTest, RoundTripOfUnusualValues) {
  // Doubles that need every digit, the largest seed, a name YAML would
  // misread unquoted, non-empty lists and every non-default choice.
  const std::string file = Write("odd.yaml",
                                 "name: 'run: #1 \"x\"'\n"
                                 "seed: 18446744073709551615\n"
                                 "domain:\n"
                                 "  name: cartpole\n"
                                 "  start: box\n"
                                 "  fail_reward: -1e300\n"
                                 "  start_box: [[-0.1, 0.1], [-1e-9, 2.5e-7], [0, 0], [1, 3]]\n"
                                 "pg:\n"
                                 "  learner: reinforce\n"
                                 "  learning_rate: 0.1\n"
                                 "  sigma: 0.30000000000000004\n"
                                 "  normalize_step: false\n"
                                 "  theta_init: [0.1, -2, 3.141592653589793, 1e-300]\n"
                                 "  hessian: diagonal\n"
                                 "  hessian_ridge: 0\n"
                                 "methods: [pg]\n");
  ExperimentConfig c = LoadExperimentConfig(file, {});
  ASSERT_EQ(c.name, "run: #1 \"x\"");
  ASSERT_EQ(c.seed, UINT64_MAX);
  for (const bool comments : {true, false}) {
    const std::string text = ToYaml(c, comments);
    const std::string again = Write("again.yaml", text);
    ExperimentConfig back = LoadExperimentConfig(again, {});
    EXPECT_EQ(ToYaml(back, comments), text) << "comments=" << comments;
    EXPECT_EQ(back.name, c.name);
    EXPECT_EQ(back.seed, c.seed);
    EXPECT_EQ(back.pg.sigma, 0.30000000000000004);
    EXPECT_EQ(back.pg.theta_init, c.pg.theta_init);
    EXPECT_EQ(back.domain.start_box, c.domain.start_box);
    EXPECT_FALSE(back.pg.normalize_step);
  }
}

TEST_F(LoaderTest, RoundTripOfDefaults) {
  ExperimentConfig defaults;
  const std::string text = ToYaml(defaults, true);
  const std::string file = Write("defaults.yaml", text);
  ExperimentConfig back = LoadExperimentConfig(file, {});
  EXPECT_EQ(ToYaml(back, true), text);
}

TEST_F(LoaderTest, WriterEmitsEveryKey) {
  Outer o;
  const std::string text = ToYaml(o, false);
  const YAML::Node n = YAML::Load(text);
  for (const char* key : {"trials", "mode", "flag", "weights", "inner"})
    EXPECT_TRUE(n[key]) << key << " missing from\n" << text;
  EXPECT_EQ(n["inner"]["count"].as<int>(), 3);
  EXPECT_EQ(n["mode"].as<std::string>(), "fast");
}

TEST(ClosestMatchTest, SuggestsOnlyNearNames) {
  EXPECT_EQ(ClosestMatch("lerning_rate", {"learner", "learning_rate", "sigma"}), "learning_rate");
  EXPECT_EQ(ClosestMatch("sigam", {"learner", "learning_rate", "sigma"}), "sigma");
  EXPECT_EQ(ClosestMatch("qqqq", {"learner", "learning_rate", "sigma"}), "");
  EXPECT_EQ(ClosestMatch("x", {}), "");
}

TEST(RangeTest, DescribeAndContains) {
  EXPECT_EQ(Positive().Describe(), "> 0");
  EXPECT_EQ(NonNegative().Describe(), ">= 0");
  EXPECT_EQ(AtLeast(1).Describe(), ">= 1");
  EXPECT_EQ(Between(0, 1).Describe(), "in [0, 1]");
  EXPECT_EQ(AnyNumber().Describe(), "finite");
  EXPECT_FALSE(Positive().Contains(0));
  EXPECT_TRUE(NonNegative().Contains(0));
  EXPECT_TRUE(Between(0, 1).Contains(1));
  EXPECT_FALSE(Between(0, 1).Contains(1.0000001));
  EXPECT_FALSE(AnyNumber().Contains(std::nan("")));
}

}  // namespace
}  // namespace tadell::config
