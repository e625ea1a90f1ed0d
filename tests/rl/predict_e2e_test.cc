// `tadell predict` (lib/rl/predict.h): on a finished smoke run, the
// prediction for each of its test tasks, from the task's parameters alone,
// is the model's saved zero-shot policy to the last bit; bad requests are
// errors naming what is wrong.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rl/family.h"
#include "core/check.h"
#include "core/files.h"
#include "domains/domain.h"
#include "rl/config.h"
#include "rl/predict.h"
#include "rl/protocol.h"
#include "runs/runner.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// One smoke run for the whole file: trial 0 of configs/smoke.yaml.
class PredictTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("tadell_predict_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    config_ = new ExperimentConfig(LoadExperimentConfig(
        std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml",
        {"trials=1", "experiments=[learning, zero_shot]"}));
    RunOptions options;
    options.out_dir = dir_->string();
    options.threads = 2;
    options.progress = false;
    RunExperiment(*config_, options);
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*dir_, ec);
    delete dir_;
    delete config_;
  }
  static std::string Model(const std::string& method) {
    return (*dir_ / "models" / (method + "_trial0.json")).string();
  }
  // "m=...,d=...,k=..." with every digit needed to read the number back.
  static std::string TaskText(const Task& task) {
    const DomainSpec& spec = GetDomain(config_->domain.name).spec();
    std::string text;
    for (std::size_t i = 0; i < task.params.size(); ++i) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%s=%.17g", i ? "," : "", spec.params[i].name.c_str(),
                    task.params[i]);
      text += buf;
    }
    return text;
  }
  static std::string ErrorOf(const PredictRequest& r) {
    try {
      Predict(r);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  static fs::path* dir_;
  static ExperimentConfig* config_;
};
fs::path* PredictTest::dir_ = nullptr;
ExperimentConfig* PredictTest::config_ = nullptr;

TEST_F(PredictTest, ReproducesTheSavedZeroShotPolicyOfEveryTestTaskBitForBit) {
  const TrialTasks tasks = SampleTrialTasks(EffectiveConfig(*config_), 0);
  for (const std::string method : {"tadell", "tademtl"}) {
    const json model = json::parse(ReadFile(Model(method)));
    ASSERT_EQ(model["test"].size(), tasks.test.size()) << method;
    for (std::size_t t = 0; t < tasks.test.size(); ++t) {
      PredictRequest r;
      r.model = Model(method);
      r.task = TaskText(tasks.test[t]);
      const json p = Predict(r);
      const json& saved = model["test"][t];
      ASSERT_EQ(p["theta"].size(), saved["theta"].size());
      for (std::size_t i = 0; i < saved["theta"].size(); ++i)
        EXPECT_EQ(p["theta"][i].get<double>(), saved["theta"][i].get<double>())
            << method << " task " << t << " entry " << i;
      for (std::size_t i = 0; i < saved["s"].size(); ++i)
        EXPECT_EQ(p["code"][i].get<double>(), saved["s"][i].get<double>()) << method << " " << t;
      for (std::size_t i = 0; i < saved["phi"].size(); ++i)
        EXPECT_EQ(p["phi"][i].get<double>(), saved["phi"][i].get<double>()) << method << " " << t;
      EXPECT_EQ(p["method"], method);
      EXPECT_EQ(p["trial"], 0);
    }
  }
}

// With descriptor.constant (and a descriptor weight), predict rebuilds phi
// with the constant from the run's config.yaml, exactly as training did:
// still the saved zero-shot policy to the last bit.
TEST_F(PredictTest, ReproducesTheSavedZeroShotPolicyWithADescriptorConstant) {
  const fs::path dir = dir_->string() + "_constant";
  fs::remove_all(dir);
  const ExperimentConfig config = LoadExperimentConfig(
      std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml",
      {"trials=1", "experiments=[zero_shot]", "descriptor.constant=30", "tadell.rho_scale=900",
       "tademtl.rho_scale=900", "pg.gamma_weight=normalized", "name=smoke_constant"});
  RunOptions options;
  options.out_dir = dir.string();
  options.threads = 2;
  options.progress = false;
  RunExperiment(config, options);
  const TrialTasks tasks = SampleTrialTasks(EffectiveConfig(config), 0);
  for (const std::string method : {"tadell", "tademtl"}) {
    const std::string file = (dir / "models" / (method + "_trial0.json")).string();
    const json model = json::parse(ReadFile(file));
    ASSERT_EQ(model["test"].size(), tasks.test.size()) << method;
    for (std::size_t t = 0; t < tasks.test.size(); ++t) {
      PredictRequest r;
      r.model = file;
      r.task = TaskText(tasks.test[t]);
      const json p = Predict(r);
      const json& saved = model["test"][t];
      ASSERT_EQ(p["phi"].size(), 4u) << method;
      EXPECT_EQ(p["phi"][3], 30.0) << method;
      EXPECT_EQ(p["phi"], saved["phi"]) << method << " " << t;
      EXPECT_EQ(p["code"], saved["s"]) << method << " " << t;
      EXPECT_EQ(p["theta"], saved["theta"]) << method << " " << t;
    }
  }
  // A config.yaml whose constant no longer matches the model's is refused.
  std::string yaml = ReadFile(dir / "config.yaml");
  const auto at = yaml.find("constant: 30");
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, 12, "constant: 20");
  std::ofstream(dir / "config.yaml") << yaml;
  PredictRequest r;
  r.model = (dir / "models" / "tadell_trial0.json").string();
  r.task = TaskText(tasks.test[0]);
  EXPECT_NE(ErrorOf(r).find("trained with descriptor_constant 30.0, the run's"), std::string::npos)
      << ErrorOf(r);
  fs::remove_all(dir);
}

// With a zero-shot guard (docs/method.md, section 5.4), predict guards the
// code with the model's saved training codes, as the run did: the saved
// guarded code and policy to the last bit, and at least one code moved.
TEST_F(PredictTest, ReproducesTheSavedZeroShotPolicyWithAGuard) {
  const fs::path dir = dir_->string() + "_guard";
  fs::remove_all(dir);
  const ExperimentConfig config = LoadExperimentConfig(
      std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml",
      {"trials=1", "experiments=[zero_shot]", "tadell.zero_shot_guard=clip",
       "tademtl.zero_shot_guard=shrink", "name=smoke_guard"});
  RunOptions options;
  options.out_dir = dir.string();
  options.threads = 2;
  options.progress = false;
  RunExperiment(config, options);
  const TrialTasks tasks = SampleTrialTasks(EffectiveConfig(config), 0);
  int moved = 0;
  for (const std::string method : {"tadell", "tademtl"}) {
    const json model = json::parse(ReadFile(dir / "models" / (method + "_trial0.json")));
    EXPECT_EQ(model["zero_shot_guard"], method == "tadell" ? "clip" : "shrink");
    for (std::size_t t = 0; t < tasks.test.size(); ++t) {
      PredictRequest r;
      r.model = (dir / "models" / (method + "_trial0.json")).string();
      r.task = TaskText(tasks.test[t]);
      const json p = Predict(r);
      const json& saved = model["test"][t];
      EXPECT_EQ(p["code"], saved["s"]) << method << " " << t;
      EXPECT_EQ(p["theta"], saved["theta"]) << method << " " << t;
      moved += saved["s"] != saved["s_unguarded"];
    }
  }
  EXPECT_GT(moved, 0) << "no guard moved a code: the test shows nothing";
  fs::remove_all(dir);
}

TEST_F(PredictTest, SimulateReportsTheAverageRewardOfTheRollout) {
  const TrialTasks tasks = SampleTrialTasks(EffectiveConfig(*config_), 0);
  PredictRequest r;
  r.model = Model("tadell");
  r.task = TaskText(tasks.test[0]);
  r.simulate = true;
  r.x0 = "1,0.5";
  r.steps = 20;
  const json p = Predict(r);
  // The same rollout through the domain directly.
  const Domain& domain = GetDomain(config_->domain.name);
  Task task = tasks.test[0];
  Eigen::VectorXd x0(2), theta(2);
  x0 << 1, 0.5;
  for (int i = 0; i < 2; ++i) theta[i] = p["theta"][static_cast<std::size_t>(i)].get<double>();
  task.x0 = x0;
  RewardOptions reward;
  reward.action_cost = config_->domain.action_cost;
  reward.fail_reward = config_->domain.fail_reward;
  Rng rng(1);
  const Trajectory t = domain.SimulatePolicy(task, x0, theta, 0.0, 20, reward, rng);
  EXPECT_EQ(p["simulate"]["average_reward"].get<double>(), t.rewards.mean());
  EXPECT_EQ(p["simulate"]["steps"], 20);
  EXPECT_TRUE(std::isfinite(p["simulate"]["average_reward"].get<double>()));
}

TEST_F(PredictTest, BadRequestsNameWhatIsWrong) {
  PredictRequest r;
  r.model = Model("tadell");
  r.task = "m=1,d=0.1";
  EXPECT_NE(ErrorOf(r).find("missing parameter(s) of domain 'sm': k"), std::string::npos)
      << ErrorOf(r);
  r.task = "m=1,d=0.1,k=2,q=3";
  EXPECT_NE(ErrorOf(r).find("no parameter 'q'"), std::string::npos) << ErrorOf(r);
  r.task = "m=1,d=0.1,k=200";
  EXPECT_NE(ErrorOf(r).find("k = 200 is outside the domain's range [1, 10]"), std::string::npos)
      << ErrorOf(r);
  r.task = "m=1,d=0.1,k=2,k=3";
  EXPECT_NE(ErrorOf(r).find("'k' is given twice"), std::string::npos) << ErrorOf(r);
  r.task = "m=1,d=0.1,k=2";
  r.model = Model("pg_ella");
  EXPECT_NE(ErrorOf(r).find("has no descriptor basis D"), std::string::npos) << ErrorOf(r);
  r.model = (*dir_ / "config.yaml").string();
  EXPECT_NE(ErrorOf(r).find("not in the models/ directory"), std::string::npos) << ErrorOf(r);
  r.model = (*dir_ / "models" / "nothing.json").string();
  EXPECT_NE(ErrorOf(r).find("no such file"), std::string::npos) << ErrorOf(r);
  r.model = Model("tadell");
  r.simulate = true;
  r.x0 = "1";
  EXPECT_NE(ErrorOf(r).find("--x0: 1 numbers"), std::string::npos) << ErrorOf(r);
}

}  // namespace
}  // namespace tadell
