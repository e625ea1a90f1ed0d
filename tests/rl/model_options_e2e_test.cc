// The descriptor and Gamma-weighting options of docs/method.md, section 8
// on whole trials of configs/smoke.yaml, read from the saved models: each
// model records the Gamma, rho(t) and phi its learner used and the settings
// that made them; descriptor.constant appends c to every phi; rho_scale
// multiplies rho(t); gamma_weight: normalized gives every Gamma unit mean
// diagonal and leaves the sessions' alphas alone; hessian_horizon = H is the
// default bit for bit; and Sinapov and descriptor_ridge do not see the
// constant. (The closed
// form of L and D from a model file alone: scripts/check_models.py, CTest
// check_models_smoke and check_models_options.)
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/progress.h"
#include "rl/config.h"
#include "rl/trial.h"

namespace tadell {
namespace {

using nlohmann::json;

// Trial 0 of the smoke config with `overrides`, zero-shot only.
TrialResult SmokeTrial(const std::vector<std::string>& overrides) {
  std::vector<std::string> all = {"trials=1", "experiments=[zero_shot]",
                                  "methods=[pg, pg_ella, tadell, tademtl, sinapov, descriptor_ridge]"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  const ExperimentConfig config = EffectiveConfig(
      LoadExperimentConfig(std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml", all));
  Progress progress("test", 1, /*enabled=*/false);
  return RunTrial(config, 0, 2, Tick(), progress);
}

const json& ModelOf(const TrialResult& r, const std::string& method) {
  for (const auto& [file, model] : r.models)
    if (file == method + "_trial0.json") return model;
  ADD_FAILURE() << "no model of " << method;
  static const json kNone;
  return kNone;
}

Eigen::MatrixXd GammaOf(const json& task) {
  const json& g = task["gamma"];
  Eigen::MatrixXd m(g.size(), g.size());
  for (std::size_t i = 0; i < g.size(); ++i)
    for (std::size_t j = 0; j < g.size(); ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = g[i][j].get<double>();
  return m;
}

std::vector<double> ZeroShotRewards(const TrialResult& r, const std::string& method) {
  std::vector<double> out;
  for (const ZeroShotRow& row : r.tables.zero_shot)
    if (row.method == method) out.push_back(row.reward);
  return out;
}

class ModelOptionsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { defaults_ = new TrialResult(SmokeTrial({})); }
  static void TearDownTestSuite() { delete defaults_; }
  static TrialResult* defaults_;
};
TrialResult* ModelOptionsTest::defaults_ = nullptr;

TEST_F(ModelOptionsTest, ModelsRecordTheirSettings) {
  for (const std::string method : {"pg_ella", "tadell", "tademtl"}) {
    const json& m = ModelOf(*defaults_, method);
    EXPECT_EQ(m["gamma_weight"], "cost") << method;
    EXPECT_EQ(m["hessian_horizon"], 50) << method;  // smoke's domain.horizon
    EXPECT_EQ(m.contains("descriptor_constant"), method != "pg_ella");
    if (method == "pg_ella") continue;
    EXPECT_EQ(m["descriptor_constant"], 0.0);
    EXPECT_EQ(m["rho_auto"], true);
    EXPECT_EQ(m["rho_scale"], 1.0);
    for (const json& t : m["train"]) {
      EXPECT_EQ(t["phi"].size(), 3u);
      EXPECT_DOUBLE_EQ(t["rho"].get<double>(), GammaOf(t).diagonal().mean());
    }
  }
}

TEST_F(ModelOptionsTest, HessianHorizonEqualToTheHorizonIsTheDefaultBitForBit) {
  const TrialResult explicit_h = SmokeTrial({"pg.hessian_horizon=50"});
  ASSERT_EQ(explicit_h.models.size(), defaults_->models.size());
  for (std::size_t i = 0; i < explicit_h.models.size(); ++i)
    EXPECT_EQ(explicit_h.models[i].second.dump(), defaults_->models[i].second.dump())
        << explicit_h.models[i].first;
  for (const std::string method : {"pg", "tadell", "tademtl", "sinapov"})
    EXPECT_EQ(ZeroShotRewards(explicit_h, method), ZeroShotRewards(*defaults_, method));

  // A shorter Gamma batch changes Gamma only: the sessions' alphas stay.
  const TrialResult short_h = SmokeTrial({"pg.hessian_horizon=5"});
  const json& a = ModelOf(short_h, "tadell");
  const json& b = ModelOf(*defaults_, "tadell");
  EXPECT_EQ(a["hessian_horizon"], 5);
  for (std::size_t t = 0; t < b["train"].size(); ++t) {
    EXPECT_EQ(a["train"][t]["alpha"], b["train"][t]["alpha"]);
    EXPECT_NE(a["train"][t]["gamma"], b["train"][t]["gamma"]);
  }
}

TEST_F(ModelOptionsTest, ConstantAndRhoScaleReachTheLearnersAndTheModels) {
  const TrialResult r =
      SmokeTrial({"descriptor.constant=30", "tadell.rho_scale=900", "tademtl.rho_scale=0.25"});
  for (const auto& [method, scale] :
       std::vector<std::pair<std::string, double>>{{"tadell", 900.0}, {"tademtl", 0.25}}) {
    SCOPED_TRACE(method);
    const json& m = ModelOf(r, method);
    const json& plain = ModelOf(*defaults_, method);
    EXPECT_EQ(m["descriptor_constant"], 30.0);
    EXPECT_EQ(m["rho_scale"], scale);
    EXPECT_EQ(m["D"].size(), 4u);  // dm = 3 parameters + the constant
    for (std::size_t t = 0; t < m["train"].size(); ++t) {
      const json& task = m["train"][t];
      ASSERT_EQ(task["phi"].size(), 4u);
      EXPECT_EQ(task["phi"][3], 30.0);
      for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(task["phi"][i], plain["train"][t]["phi"][i]);
      // The stream does not depend on the descriptor: same alpha and Gamma.
      EXPECT_EQ(task["alpha"], plain["train"][t]["alpha"]);
      EXPECT_EQ(task["gamma"], plain["train"][t]["gamma"]);
      EXPECT_DOUBLE_EQ(task["rho"].get<double>(), scale * GammaOf(task).diagonal().mean());
    }
    for (const json& task : m["test"]) {
      ASSERT_EQ(task["phi"].size(), 4u);
      EXPECT_EQ(task["phi"][3], 30.0);
    }
    EXPECT_NE(ZeroShotRewards(r, method), ZeroShotRewards(*defaults_, method));
  }
  // Sinapov and descriptor_ridge drop the constant (learners/sinapov.h,
  // learners/descriptor_ridge.h): the same report (apart from the test
  // tasks' phi, which the report records as given) and zero-shot rewards as
  // without it.
  for (const std::string method : {"sinapov", "descriptor_ridge"}) {
    json with = ModelOf(r, method), without = ModelOf(*defaults_, method);
    for (json* m : {&with, &without})
      for (json& t : (*m)["test"]) t.erase("phi");
    with.erase("descriptor_constant_features");
    without.erase("descriptor_constant_features");
    EXPECT_EQ(with.dump(), without.dump()) << method;
    EXPECT_EQ(ZeroShotRewards(r, method), ZeroShotRewards(*defaults_, method)) << method;
  }
}

TEST_F(ModelOptionsTest, NormalizedGammaHasUnitMeanDiagonal) {
  const TrialResult r = SmokeTrial({"pg.gamma_weight=normalized", "tadell.rho_scale=3"});
  for (const std::string method : {"pg_ella", "tadell", "tademtl"}) {
    SCOPED_TRACE(method);
    const json& m = ModelOf(r, method);
    const json& cost = ModelOf(*defaults_, method);
    EXPECT_EQ(m["gamma_weight"], "normalized");
    for (std::size_t t = 0; t < m["train"].size(); ++t) {
      const json& task = m["train"][t];
      const Eigen::MatrixXd g = GammaOf(task), g_cost = GammaOf(cost["train"][t]);
      EXPECT_NEAR(g.diagonal().mean(), 1.0, 1e-12);
      // The same Gamma batch, rescaled; the sessions are untouched.
      EXPECT_LT((g - g_cost / g_cost.diagonal().mean()).cwiseAbs().maxCoeff(), 1e-15);
      EXPECT_EQ(task["alpha"], cost["train"][t]["alpha"]);
      if (method != "pg_ella") {
        EXPECT_NEAR(task["rho"].get<double>(), method == "tadell" ? 3.0 : 1.0, 1e-12);
      }
    }
  }
}

}  // namespace
}  // namespace tadell
