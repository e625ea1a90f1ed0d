// Finite or flagged (docs/results.md, "Finite results"): settings
// that make PG or a learner overflow fail the run with a message naming the
// method, the trial, what went non-finite and the setting that likely caused
// it, and leave no nan in any file; the basis size is bounded by 4 d.
#include "rl/family.h"
#include "core/finite.h"

#include <unistd.h>

#include <atomic>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/check.h"
#include "core/files.h"
#include "domains/domain.h"
#include "rl/config.h"
#include "rl/rows.h"
#include "runs/runner.h"
#include "rl/trial.h"
#include "learners/batch_dictionary.h"
#include "learners/dictionary.h"
#include "learners/method_options.h"
#include "learners/sinapov.h"
#include "pg/policy_gradient.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;

const std::string kFiniteSmokeConfig = std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml";

::testing::AssertionResult FiniteHas(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in: " << text;
}

// The message of the InputError `f` throws ("" and a failure if none).
template <class F>
std::string FiniteInputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

class FiniteScratchDir {
 public:
  explicit FiniteScratchDir(const std::string& label) {
    static std::atomic<int> counter{0};
    path_ =
        fs::temp_directory_path() / ("tadell_finite_" + label + "_" + std::to_string(::getpid()) +
                                     "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~FiniteScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  FiniteScratchDir(const FiniteScratchDir&) = delete;
  FiniteScratchDir& operator=(const FiniteScratchDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Every file under dir whose text holds a non-finite number: "nan" or
// "inf" as a CSV cell or unit-file string, or a JSON null outside
// Sinapov's documented markers.
std::vector<std::string> FilesWithNonFinite(const fs::path& dir) {
  std::vector<std::string> bad;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    const std::string ext = entry.path().extension().string();
    if (!entry.is_regular_file() || entry.path().filename() == "meta.json" ||
        (ext != ".csv" && ext != ".json"))
      continue;
    const std::string text = ReadFile(entry.path());
    const bool sinapov = entry.path().filename().string().rfind("sinapov", 0) == 0;
    for (const char* word : {",nan", "nan,", "\"nan\"", ",inf", "\"inf\"", "\"-inf\""})
      if (text.find(word) != std::string::npos) bad.push_back(entry.path().string() + ": " + word);
    if (!sinapov && entry.path().parent_path().filename() == "models" &&
        text.find("null") != std::string::npos)
      bad.push_back(entry.path().string() + ": null");
  }
  return bad;
}

// A run of the smoke config with `overrides` into a scratch directory: its
// error message ("" if it completed) and the non-finite numbers it left.
struct RunOutcome {
  std::string error;
  std::string status;
  std::vector<std::string> non_finite;
};

RunOutcome RunSmoke(const std::vector<std::string>& overrides, const std::string& label) {
  FiniteScratchDir dir(label);
  RunOptions options;
  options.out_dir = (dir.path() / "run").string();
  options.progress = false;
  RunOutcome out;
  try {
    RunExperiment(LoadExperimentConfig(kFiniteSmokeConfig, overrides), options);
  } catch (const InputError& e) {
    out.error = e.what();
  }
  const nlohmann::json meta =
      nlohmann::json::parse(ReadFile(fs::path(options.out_dir) / "meta.json"));
  out.status = meta.at("status").get<std::string>();
  out.non_finite = FilesWithNonFinite(options.out_dir);
  return out;
}

// --- Whole runs -------------------------------------------------------------

TEST(FiniteRun, AHugeLearningRateFailsNamingItTheMethodAndTrialAndLeavesNoNan) {
  // In version 0.2.1 this run completed with nan in policies.csv and null in
  // the models.
  const RunOutcome r = RunSmoke({"pg.learning_rate=1e100"}, "eta");
  EXPECT_EQ(r.status, "failed");
  EXPECT_TRUE(FiniteHas(r.error, "pg.learning_rate=1e+100 likely made "));
  EXPECT_TRUE(FiniteHas(r.error, " diverge on trial "));
  EXPECT_TRUE(FiniteHas(r.error, "is non-finite"));
  EXPECT_TRUE(FiniteHas(r.error, "training task "));
  // It names the method whose learner overflowed (the first in the
  // config's order that does).
  bool names_method = false;
  for (const char* m : {"pg_ella", "tadell", "go_mtl", "tademtl", "sinapov"})
    names_method = names_method || FiniteHas(r.error, std::string("made ") + m + " diverge");
  EXPECT_TRUE(names_method) << r.error;
  EXPECT_TRUE(r.non_finite.empty()) << r.non_finite.front();
}

TEST(FiniteRun, ALearningRateThatOverflowsThetaFailsInTheSessionNamingTheIteration) {
  const RunOutcome r = RunSmoke({"pg.learning_rate=1e308", "methods=[pg]"}, "eta308");
  EXPECT_EQ(r.status, "failed");
  EXPECT_TRUE(
      FiniteHas(r.error, "pg.learning_rate=1e+308 likely made PG diverge on trial 0 in session "));
  EXPECT_TRUE(FiniteHas(r.error, ", PG iteration "));
  EXPECT_TRUE(FiniteHas(r.error, "theta is non-finite after the step"));
  EXPECT_TRUE(r.non_finite.empty()) << r.non_finite.front();
}

TEST(FiniteRun, HugeStartNoiseAndThetaInitNameTheirKeys) {
  const RunOutcome noise = RunSmoke({"domain.start_noise=1e200"}, "noise");
  EXPECT_EQ(noise.status, "failed");
  EXPECT_TRUE(FiniteHas(noise.error, "domain.start_noise=1e+200 likely made "));
  EXPECT_TRUE(noise.non_finite.empty()) << noise.non_finite.front();
  const RunOutcome init = RunSmoke({"pg.theta_init=[1e200,1e200]"}, "init");
  EXPECT_EQ(init.status, "failed");
  EXPECT_TRUE(FiniteHas(init.error, "pg.theta_init (an entry of 1e+200) likely made "));
  EXPECT_TRUE(init.non_finite.empty()) << init.non_finite.front();
}

// Both limits are checked when the config is read (experiment/config.cc),
// so nothing is written; the trial checks them again (the pieces below).
std::string LoadError(const std::vector<std::string>& overrides) {
  try {
    LoadExperimentConfig(kFiniteSmokeConfig, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FiniteRun, ATinySigmaIsRefusedBeforeAnyWork) {
  const std::string e = LoadError({"pg.sigma=1e-100"});
  EXPECT_TRUE(FiniteHas(e, "override 'pg.sigma=1e-100': 'pg.sigma' must be >= 1e-06, got 1e-100"))
      << e;
}

TEST(FiniteRun, ABasisAboveFourTimesThePolicyDimensionIsAnInputErrorNamingTheKey) {
  for (const char* k : {"300", "2147483647"}) {
    const std::string e = LoadError({std::string("tadell.k=") + k});
    EXPECT_TRUE(FiniteHas(e, std::string("tadell.k = ") + k +
                                 " exceeds the limit 4 d = 8 for the policy dimension d = 2 of "
                                 "domain sm"))
        << e;
  }
  EXPECT_TRUE(FiniteHas(LoadError({"tune.k=[1, 9]"}), "'tune.k' entry 9 exceeds the limit 4 d = 8"));
  EXPECT_EQ(LoadError({"tadell.k=8"}), "");
}

// --- The pieces -------------------------------------------------------------

TEST(Finite, PgSigmaHasADocumentedMinimum) {
  PgOptions pg;
  std::string error;
  EXPECT_TRUE(pg.IsValid(&error)) << "the default is valid";
  pg.sigma = kMinPgSigma;
  EXPECT_TRUE(pg.IsValid(&error));
  pg.sigma = 0.99 * kMinPgSigma;
  EXPECT_FALSE(pg.IsValid(&error));
  EXPECT_TRUE(FiniteHas(error, "'pg.sigma' must be >= 1e-06"));
  const Domain& sm = GetDomain("sm");
  Rng rng(1);
  const Task task = SampleTask(sm.spec(), sm.spec().start_box, rng);
  EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] { PolicyGradient(sm, task, pg, RolloutOptions()); }),
                        "'pg.sigma' must be >= 1e-06"));
}

TEST(Finite, PolicyGradientThrowsWhenThetaOrTheRewardIsNonFinite) {
  const Domain& sm = GetDomain("sm");
  Rng task_rng(1);
  const Task task = SampleTask(sm.spec(), sm.spec().start_box, task_rng);
  // REINFORCE's raw gradient scales as 1/sigma: with sigma = 1e-3 its
  // entries are far above 1, and eta = DBL_MAX times them overflows.
  PgOptions pg;
  pg.learner = "reinforce";
  pg.sigma = 1e-3;
  pg.learning_rate = std::numeric_limits<double>::max();
  pg.normalize_step = false;
  const PolicyGradient learner(sm, task, pg, RolloutOptions());
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(2);
  Rng rng(2);
  EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] { learner.Iterate(theta, rng); }),
                        "theta is non-finite after the step (eta = 1.7976931348623157e+308 times a "
                        "step of norm "));
  Eigen::VectorXd bad(2);
  bad << 0, std::nan("");
  EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] { learner.Iterate(bad, rng); }),
                        "theta is non-finite at the start of the iteration"));
  EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] { learner.Evaluate(bad, 3, rng); }),
                        "theta is non-finite where its reward is measured"));
  RolloutOptions inf_cost;
  inf_cost.reward.action_cost = std::numeric_limits<double>::max();
  const PolicyGradient costly(sm, task, PgOptions(), inf_cost);
  // c_u ||a|| = DBL_MAX |noise| per step: the sum overflows to -inf.
  EXPECT_TRUE(
      FiniteHas(FiniteInputErrorOf([&] { costly.Evaluate(Eigen::VectorXd::Zero(2), 3, rng); }),
                "the mean per-step reward of the batch is -inf"));
}

TEST(Finite, DivergenceMessagesComposeFromTheLayers) {
  DivergenceError e("theta is non-finite after the step");
  e.AddWhere("PG iteration 2");
  e.AddWhere("session 5 (training task 3, visit 0)");
  e.SetSubject("PG");
  e.SetSubject("tadell");  // the innermost subject wins
  e.SetTrial(1);
  e.SetCauses({"pg.learning_rate=1e+100"}, "unused");
  EXPECT_STREQ(e.what(),
               "pg.learning_rate=1e+100 likely made PG diverge on trial 1 in session 5 (training "
               "task 3, visit 0), PG iteration 2: theta is non-finite after the step");
  e.SetCauses({}, "no setting stands out");
  EXPECT_STREQ(e.what(),
               "PG diverged on trial 1 in session 5 (training task 3, visit 0), PG iteration 2: "
               "theta is non-finite after the step (no setting stands out)");
  e.SetCauses({"a=1", "b=2", "c=3"}, "");
  EXPECT_TRUE(FiniteHas(e.what(), "a=1, b=2 and c=3 likely made PG diverge"));
  // An InputError: exit status 2.
  const InputError& as_input = e;
  EXPECT_STREQ(as_input.what(), e.what());
}

TEST(Finite, LikelyCausesAreTheExtremeSettingsOnly) {
  ExperimentConfig c = LoadExperimentConfig(kFiniteSmokeConfig, {});
  EXPECT_TRUE(LikelyDivergenceCauses(c, "tadell").empty());
  c.pg.learning_rate = 1e100;
  c.pg.sigma = 1e-5;
  c.method_options.tadell.init_scale = 1e10;
  const std::vector<std::string> causes = LikelyDivergenceCauses(c, "tadell");
  ASSERT_EQ(causes.size(), 3u);
  EXPECT_EQ(causes[0], "pg.sigma=1e-05");
  EXPECT_EQ(causes[1], "pg.learning_rate=1e+100");
  EXPECT_EQ(causes[2], "tadell.init_scale=1e+10");
  c.method_options.tadell.rho = {/*is_auto=*/false, 1e300};
  EXPECT_EQ(LikelyDivergenceCauses(c, "tadell").back(), "tadell.rho=1e+300");
  EXPECT_EQ(LikelyDivergenceCauses(c, "PG").size(), 2u) << "method options only for a method";
}

LearnerContext FiniteContext(int d, int dm) {
  LearnerContext ctx;
  ctx.policy_dim = d;
  ctx.descriptor_dim = dm;
  ctx.theta_init = Eigen::VectorXd::Zero(d);
  ctx.seed = 3;
  return ctx;
}

TEST(Finite, OnlineDictionaryRefusesNonFiniteInputsAndOverflowingBases) {
  const Eigen::VectorXd phi = Eigen::VectorXd::Constant(2, 0.5);
  const Eigen::MatrixXd gamma = Eigen::MatrixXd::Identity(2, 2);
  {
    LifelongDictionary tadell(FiniteContext(2, 2), DictionaryOptions(), /*use_descriptors=*/true);
    const Eigen::VectorXd alpha = Eigen::VectorXd::Constant(2, std::nan(""));
    EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] {
                            tadell.Observe({0, alpha, gamma, phi});
                          }),
                          "the observed alpha is non-finite (|alpha| up to nan, |Gamma| up to 1)"));
  }
  {
    // Gamma alpha overflows: the code cannot be finite.
    LifelongDictionary pg_ella(FiniteContext(2, 2), DictionaryOptions(), /*use_descriptors=*/false);
    const Eigen::VectorXd alpha = Eigen::VectorXd::Constant(2, 1e300);
    const Eigen::MatrixXd huge = 1e300 * gamma;
    const std::string error = FiniteInputErrorOf([&] { pg_ella.Observe({0, alpha, huge, phi}); });
    EXPECT_TRUE(FiniteHas(error, "is non-finite (|alpha| up to 1e+300, |Gamma| up to 1e+300)"));
  }
  {
    LifelongDictionary fine(FiniteContext(2, 2), DictionaryOptions(), /*use_descriptors=*/true);
    fine.Observe({0, Eigen::Vector2d(-1, -0.5), 100 * gamma, phi});
    EXPECT_TRUE(fine.Policy(0).allFinite());
    EXPECT_TRUE(fine.ZeroShot(phi)->theta.allFinite());
    EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] { fine.ZeroShot(Eigen::Vector2d(0, INFINITY)); }),
                          "the descriptor phi is non-finite"));
  }
}

TEST(Finite, BatchDictionaryRefusesAnOverflowingFit) {
  BatchDictionary go_mtl(FiniteContext(2, 2), BatchOptions(), /*use_descriptors=*/false);
  const Eigen::MatrixXd huge = 1e300 * Eigen::MatrixXd::Identity(2, 2);
  go_mtl.Observe({0, Eigen::VectorXd::Constant(2, 1e300), huge, Eigen::VectorXd::Zero(2)});
  const std::string error = FiniteInputErrorOf([&] { go_mtl.Finish(); });
  EXPECT_TRUE(FiniteHas(error,
                        "diverged in alternation 0 (the code of training task 0): the linear "
                        "term L' Gamma alpha of the code's LASSO is non-finite (|alpha| up to "
                        "1e+300, |Gamma| up to 1e+300)"));
  BatchDictionary other(FiniteContext(2, 2), BatchOptions(), /*use_descriptors=*/false);
  EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] {
                          other.Observe({0, Eigen::Vector2d(1, 2),
                                         Eigen::Matrix2d::Constant(INFINITY),
                                         Eigen::VectorXd::Zero(2)});
                        }),
                        "the observed Gamma is non-finite"));
}

TEST(Finite, SinapovRefusesANonFiniteTransferabilityButKeepsItsNullDiagonal) {
  LearnerContext ctx = FiniteContext(2, 2);
  ctx.transfer_probe = [](int target, const Eigen::VectorXd& theta, int) {
    return target == 1 && theta.isZero() ? -std::numeric_limits<double>::infinity() : -1.0;
  };
  Sinapov sinapov(ctx, SinapovOptions());
  for (int t = 0; t < 3; ++t)
    sinapov.Observe({t, Eigen::Vector2d(t, 1), Eigen::Matrix2d::Identity(), Eigen::Vector2d(t, 0)});
  EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] { sinapov.Finish(); }),
                        "the scratch reward of training task 1 is -inf"));
}

TEST(Finite, TheBasisLimitIsFourTimesThePolicyDimension) {
  EXPECT_EQ(BasisSizeError("tadell.k", 8, 2, "sm"), "");
  EXPECT_EQ(BasisSizeError("tadell.k", 300, 2, "sm"),
            "tadell.k = 300 exceeds the limit 4 d = 8 for the policy dimension d = 2 of domain sm "
            "(a basis update costs O(k^2 d^3) time and O(k^2 d^2) memory)");
  EXPECT_TRUE(FiniteHas(BasisSizeError("go_mtl.k", INT_MAX, 18, ""),
                        "go_mtl.k = 2147483647 exceeds the limit 4 d = 72 for the policy dimension "
                        "d = 18 ("));
  EXPECT_EQ(BasisSizeWarning("tadell.k", 2, 2, "sm"), "");
  EXPECT_TRUE(FiniteHas(BasisSizeWarning("tadell.k", 3, 2, "sm"),
                        "tadell.k = 3 is above the policy dimension d = 2 of domain sm"));
  // The shipped configs are within it (CheckBasisSizes throws otherwise).
  for (const char* name : {"sm", "cartpole", "bicycle", "quadrotor", "runtime", "smoke"})
    EXPECT_NO_THROW(CheckBasisSizes(
        LoadExperimentConfig(std::string(TADELL_SOURCE_DIR) + "/configs/" + name + ".yaml", {})))
        << name;
}

TEST(Finite, MakeLearnersChecksTheBasisOfEveryLearnerItBuilds) {
  LearnerSetup setup;
  setup.policy_dim = 2;
  setup.descriptor_dim = 2;
  setup.train_tasks = 1;
  setup.theta_init = Eigen::VectorXd::Zero(2);
  setup.seed = [](const std::string&) { return 1; };
  MethodOptions options;
  options.tademtl.k = 9;
  EXPECT_TRUE(
      FiniteHas(FiniteInputErrorOf([&] { MakeLearners({"tademtl"}, setup, options, {}, {}); }),
                "tademtl.k = 9 exceeds the limit 4 d = 8 for the policy dimension d = 2 ("));
}

TEST(Finite, MakeLearnersNamesTheMethodAndPresentationOfADivergence) {
  LearnerSetup setup;
  setup.policy_dim = 2;
  setup.descriptor_dim = 2;
  setup.train_tasks = 2;
  setup.theta_init = Eigen::VectorXd::Zero(2);
  setup.seed = [](const std::string&) { return 1; };
  std::vector<Presentation> stream(2);
  stream[0] = {0, 0, Eigen::Vector2d(-1, -0.5), 100 * Eigen::Matrix2d::Identity(), 0, 0};
  stream[1] = {1, 0, Eigen::Vector2d(-1, std::nan("")), 100 * Eigen::Matrix2d::Identity(), 0, 0};
  const std::vector<Eigen::VectorXd> phi(2, Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(
      FiniteInputErrorOf([&] { MakeLearners({"tadell"}, setup, MethodOptions(), stream, phi); }),
      "tadell diverged in presentation 1 (training task 1, visit 0): the observed alpha is "
      "non-finite (|alpha| up to nan, |Gamma| up to 100)");
}

TEST(Finite, TheLastGuardNamesTheFileRowAndColumnOfANonFiniteResult) {
  TrialResult r;
  r.tables.curves = {{"learning", "tadell", 0, 3, 0, -1.0},
                     {"learning", "tadell", 0, 3, 1, std::nan("")}};
  EXPECT_TRUE(
      FiniteHas(FiniteInputErrorOf([&] { RequireFiniteResults(r); }),
                "curves.csv diverged: data row 2 (phase learning, method tadell, trial 0, task "
                "3, iteration 1): reward is nan"));
  r.tables.curves.pop_back();
  r.tables.policies = {{0, "train", 1, "tadell", {0.5, -INFINITY}}};
  EXPECT_TRUE(
      FiniteHas(FiniteInputErrorOf([&] { RequireFiniteResults(r); }), "theta entry 1 is -inf"));
  r.tables.policies.clear();
  EXPECT_NO_THROW(RequireFiniteResults(r));
  // Sinapov's documented markers are nulls, not numbers: allowed.
  r.models.emplace_back("sinapov_trial0.json",
                        nlohmann::json{{"transferability", {{nullptr, 1.0}, {2.0, nullptr}}},
                                       {"r2_heldout", nullptr}});
  EXPECT_NO_THROW(RequireFiniteResults(r));
  r.models.emplace_back("tadell_trial0.json",
                        nlohmann::json{{"train", {{{"s", {1.0, std::nan("")}}}}}});
  EXPECT_TRUE(FiniteHas(FiniteInputErrorOf([&] { RequireFiniteResults(r); }),
                        "models/tadell_trial0.json diverged: train[0].s[1] = nan"));
}

}  // namespace
}  // namespace tadell
