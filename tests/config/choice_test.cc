// The schema kind config::Choice (lib/config/schema.h): an enum with an
// EnumNames table (core/enum_names.h), read from YAML and written back as
// its names. A small enum whose messages can be checked exactly, then every
// choice of the real ExperimentConfig: each name makes the round trip
// through the loader and the writer, and an unknown name is refused as
// OneOf refuses it, listing the allowed names. (Beside loader_test.cc, which
// is over 800 lines already.)
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "config/loader.h"
#include "core/enum_names.h"
#include "rl/config.h"

namespace tadell {
namespace {
enum class Speed { kFast, kSlow, kVerySlow };
}  // namespace

template <>
struct EnumNames<Speed> {
  static constexpr NameTable<Speed, 3> kNames = {{
      {Speed::kFast, "fast"},
      {Speed::kSlow, "slow"},
      {Speed::kVerySlow, "very_slow"},
  }};
};

namespace config {
namespace {

namespace fs = std::filesystem;

struct SpeedOptions {
  Speed speed = Speed::kFast;

  template <class V>
  void Visit(V& v) {
    v("speed", speed, "how fast", Choice{});
  }
};

void NoSpeedValidation(const SpeedOptions&, Context&) {}

class ChoiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("tadell_choice_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << content;
    return path;
  }

  // The errors of loading `file` into `o`; empty when it loads.
  static std::vector<std::string> Errors(const std::string& file,
                                         const std::vector<std::string>& overrides,
                                         SpeedOptions* o) {
    try {
      Load(file, overrides, *o, NoSpeedValidation);
    } catch (const ConfigError& e) {
      return e.errors();
    }
    return {};
  }

  fs::path dir_;
};

TEST(EnumNames, EveryNameParsesToItsValue) {
  EXPECT_EQ(ToString(Speed::kVerySlow), "very_slow");
  EXPECT_EQ(ParseEnum<Speed>("slow"), Speed::kSlow);
  EXPECT_EQ(ParseEnum<Speed>("Slow"), std::nullopt);
  EXPECT_EQ(ParseEnum<Speed>(""), std::nullopt);
  EXPECT_EQ(EnumNameList<Speed>(), (std::vector<std::string>{"fast", "slow", "very_slow"}));
  EXPECT_THROW(ToString(static_cast<Speed>(7)), CheckError);
}

TEST_F(ChoiceTest, ReadsTheNameAndWritesItBack) {
  SpeedOptions o;
  EXPECT_EQ(ToYaml(o, false), "speed: \"fast\"\n");
  EXPECT_EQ(ToYaml(o, true), "speed: \"fast\"  # how fast\n");
  ASSERT_TRUE(Errors(Write("a.yaml", "speed: very_slow\n"), {}, &o).empty());
  EXPECT_EQ(o.speed, Speed::kVerySlow);
  EXPECT_EQ(ToYaml(o, false), "speed: \"very_slow\"\n");
  // Quoted or not, the same name; an override the same as the file.
  SpeedOptions q;
  ASSERT_TRUE(Errors(Write("b.yaml", "speed: \"slow\"\n"), {}, &q).empty());
  EXPECT_EQ(q.speed, Speed::kSlow);
  SpeedOptions r;
  ASSERT_TRUE(Errors(Write("c.yaml", "{}\n"), {"speed=slow"}, &r).empty());
  EXPECT_EQ(r.speed, Speed::kSlow);
  // Not set: the default stays.
  SpeedOptions d;
  ASSERT_TRUE(Errors(Write("d.yaml", "{}\n"), {}, &d).empty());
  EXPECT_EQ(d.speed, Speed::kFast);
}

TEST_F(ChoiceTest, UnknownNameIsRefusedWithTheAllowedNames) {
  const std::string file = Write("bad.yaml", "\nspeed: slwo\n");
  SpeedOptions o;
  EXPECT_EQ(Errors(file, {}, &o),
            (std::vector<std::string>{file + ":2:1: 'speed' is 'slwo'; allowed: fast, slow, "
                                             "very_slow (did you mean 'slow'?)"}));
  EXPECT_EQ(o.speed, Speed::kFast);
  EXPECT_EQ(Errors(file, {"speed=quick"}, &o),
            (std::vector<std::string>{"command-line override 'speed=quick': 'speed' is 'quick'; "
                                      "allowed: fast, slow, very_slow"}));
  EXPECT_EQ(Errors(Write("list.yaml", "speed: [fast]\n"), {}, &o),
            (std::vector<std::string>{(dir_ / "list.yaml").string() +
                                      ":1:1: 'speed' must be a string, got a list"}));
  EXPECT_EQ(o.speed, Speed::kFast);
}

// One choice of ExperimentConfig: its key, and its value's name in a config.
struct ConfigChoice {
  std::string key;
  std::vector<std::string> names;
  std::function<std::string(const ExperimentConfig&)> name_of;
};

template <class E>
ConfigChoice ChoiceOf(const std::string& key, std::function<E(const ExperimentConfig&)> get) {
  return {key, EnumNameList<E>(), [get](const ExperimentConfig& c) { return ToString(get(c)); }};
}

std::vector<ConfigChoice> EveryConfigChoice() {
  using C = ExperimentConfig;
  return {
      ChoiceOf<HessianForm>("pg.hessian", [](const C& c) { return c.pg.hessian; }),
      ChoiceOf<GammaWeight>("pg.gamma_weight", [](const C& c) { return c.pg.gamma_weight; }),
      ChoiceOf<TuneScoreKind>("tune.score", [](const C& c) { return c.tune.score; }),
      ChoiceOf<DescriptorTransform>("descriptor.transform",
                                    [](const C& c) { return c.descriptor.transform; }),
      ChoiceOf<EpisodeStart>("domain.start", [](const C& c) { return c.domain.start; }),
      ChoiceOf<SubsetKRule>("studies.subset_k", [](const C& c) { return c.studies.subset_k; }),
      ChoiceOf<ZeroShotGuard>("tadell.zero_shot_guard",
                              [](const C& c) { return c.method_options.tadell.zero_shot_guard; }),
      ChoiceOf<ZeroShotGuard>("tademtl.zero_shot_guard",
                              [](const C& c) { return c.method_options.tademtl.zero_shot_guard; }),
  };
}

TEST_F(ChoiceTest, EveryConfigChoiceRoundTripsThroughLoadAndWrite) {
  const std::string empty = Write("empty.yaml", "");
  for (const ConfigChoice& choice : EveryConfigChoice()) {
    ASSERT_GE(choice.names.size(), 2u) << choice.key;
    const std::string leaf = choice.key.substr(choice.key.find('.') + 1);
    for (const std::string& name : choice.names) {
      SCOPED_TRACE(choice.key + "=" + name);
      const ExperimentConfig c = LoadExperimentConfig(empty, {choice.key + "=" + name});
      EXPECT_EQ(choice.name_of(c), name);
      const std::string yaml = ResolvedYaml(c);
      EXPECT_NE(yaml.find("\n  " + leaf + ": \"" + name + "\""), std::string::npos) << yaml;
      // The written config reads back as the same config, byte for byte.
      const ExperimentConfig back = LoadExperimentConfig(Write("back.yaml", yaml), {});
      EXPECT_EQ(choice.name_of(back), name);
      EXPECT_EQ(ResolvedYaml(back), yaml);
    }
  }
}

TEST_F(ChoiceTest, EveryConfigChoiceRefusesAnUnknownNameListingTheAllowedOnes) {
  const std::string empty = Write("empty.yaml", "");
  for (const ConfigChoice& choice : EveryConfigChoice()) {
    std::string allowed;
    for (const std::string& n : choice.names) allowed += (allowed.empty() ? "" : ", ") + n;
    const std::string override_text = choice.key + "=zzzzzzzzzz";
    std::vector<std::string> errors;
    try {
      LoadExperimentConfig(empty, {override_text});
    } catch (const ConfigError& e) {
      errors = e.errors();
    }
    EXPECT_EQ(errors,
              (std::vector<std::string>{"command-line override '" + override_text + "': '" +
                                        choice.key + "' is 'zzzzzzzzzz'; allowed: " + allowed}));
  }
}

}  // namespace
}  // namespace config
}  // namespace tadell
