// The config section `descriptor_ridge:` and TaDeLL's and TaDeMTL's
// `zero_shot_guard`: defaults as documented (the guard off, Alg. 2), and
// bad values refused naming the key, through the real loader.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config/loader.h"
#include "rl/config.h"

namespace tadell {
namespace {

const std::string kSmoke = std::string(TADELL_SOURCE_DIR) + "/configs/smoke.yaml";

std::vector<std::string> Errors(const std::vector<std::string>& overrides) {
  try {
    LoadExperimentConfig(kSmoke, overrides);
  } catch (const config::ConfigError& e) {
    return e.errors();
  }
  return {};
}

TEST(DescriptorRidgeConfig, DefaultsAreValidAndTheGuardIsOff) {
  const ExperimentConfig c = LoadExperimentConfig(kSmoke, {});
  EXPECT_EQ(c.method_options.descriptor_ridge.ridge, 1e-3);
  EXPECT_FALSE(c.method_options.descriptor_ridge.gamma_weighted);
  EXPECT_EQ(c.method_options.tadell.zero_shot_guard, ZeroShotGuard::kNone);
  EXPECT_EQ(c.method_options.tademtl.zero_shot_guard, ZeroShotGuard::kNone);
  const ExperimentConfig d =
      LoadExperimentConfig(kSmoke, {"descriptor_ridge.ridge=0", "descriptor_ridge.gamma_weighted=true"});
  EXPECT_EQ(d.method_options.descriptor_ridge.ridge, 0.0);
  EXPECT_TRUE(d.method_options.descriptor_ridge.gamma_weighted);
}

TEST(DescriptorRidgeConfig, BadValuesNameTheKey) {
  EXPECT_EQ(Errors({"descriptor_ridge.ridge=-1"}),
            (std::vector<std::string>{"command-line override 'descriptor_ridge.ridge=-1': "
                                      "'descriptor_ridge.ridge' must be >= 0, got -1"}));
  EXPECT_EQ(Errors({"descriptor_ridge.foo=1"}),
            (std::vector<std::string>{"command-line override 'descriptor_ridge.foo=1': unknown key "
                                      "'descriptor_ridge.foo'; allowed keys in 'descriptor_ridge': "
                                      "ridge, gamma_weighted"}));
  EXPECT_EQ(Errors({"descriptor_ridge.gamma_weighted=maybe"}),
            (std::vector<std::string>{"command-line override 'descriptor_ridge.gamma_weighted=maybe': "
                                      "'descriptor_ridge.gamma_weighted' must be true or false, got "
                                      "'maybe'"}));
  // The guard is TaDeLL's and TaDeMTL's, not the descriptor-free learners'.
  const std::vector<std::string> e = Errors({"pg_ella.zero_shot_guard=clip"});
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("unknown key 'pg_ella.zero_shot_guard'"), std::string::npos) << e[0];
}

}  // namespace
}  // namespace tadell
