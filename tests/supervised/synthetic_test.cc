// GenerateSynthetic (lib/supervised/synthetic.h): the truth holds exactly
// (theta = L s, and without noise y = X theta, phi = D s), the noise has its
// scale, and every task draws from its own streams.
#include "supervised/synthetic.h"

#include <cmath>

#include <gtest/gtest.h>

#include "config/loader.h"
#include "core/check.h"

namespace tadell {
namespace {

SyntheticOptions SmallSynthetic() {
  SyntheticOptions o;
  o.tasks = 7;
  o.samples = 30;
  o.features = 5;
  o.k = 3;
  o.descriptor_dim = 4;
  o.nonzeros = 2;
  return o;
}

TEST(Synthetic, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(SyntheticOptions{}.IsValid("data.synthetic", &error)) << error;
  SyntheticOptions o;
  o.nonzeros = 5;
  EXPECT_FALSE(o.IsValid("data.synthetic", &error));
  EXPECT_NE(error.find("'data.synthetic.nonzeros' = 5 exceeds k = 4"), std::string::npos) << error;
  EXPECT_THROW(GenerateSynthetic(o, 1, nullptr), InputError);
}

TEST(Synthetic, ShapesNamesAndTheTruth) {
  SyntheticOptions o = SmallSynthetic();
  o.noise = 0.0;
  SyntheticTruth truth;
  const SupervisedData data = GenerateSynthetic(o, 42, &truth);
  EXPECT_EQ(data.source, "synthetic");
  EXPECT_EQ(data.feature_names, (std::vector<std::string>{"x1", "x2", "x3", "x4", "x5"}));
  EXPECT_EQ(data.descriptor_names, (std::vector<std::string>{"m1", "m2", "m3", "m4"}));
  ASSERT_EQ(data.tasks.size(), 7u);
  ASSERT_EQ(truth.l.rows(), 6);
  ASSERT_EQ(truth.l.cols(), 3);
  ASSERT_EQ(truth.d.rows(), 4);
  ASSERT_EQ(truth.d.cols(), 3);
  ASSERT_EQ(truth.codes.size(), 7u);
  ASSERT_EQ(truth.thetas.size(), 7u);
  for (std::size_t t = 0; t < data.tasks.size(); ++t) {
    const SupervisedTask& task = data.tasks[t];
    EXPECT_EQ(task.id, static_cast<int>(t));
    EXPECT_EQ(task.name, std::to_string(t + 1));
    ASSERT_EQ(task.x.rows(), 30);
    ASSERT_EQ(task.x.cols(), 6);
    EXPECT_TRUE((task.x.col(5).array() == 1.0).all());
    EXPECT_EQ((truth.codes[t].array() != 0.0).count(), 2);
    EXPECT_EQ(truth.thetas[t], truth.l * truth.codes[t]);  // D3, exactly
    EXPECT_EQ(task.descriptor, truth.d * truth.codes[t]);  // D4 without noise
    EXPECT_EQ(task.y, task.x * truth.thetas[t]);           // D6 without noise
  }
}

TEST(Synthetic, NoiseIsAddedWithTheGivenScale) {
  SyntheticOptions o = SmallSynthetic();
  o.tasks = 3;
  o.samples = 2000;
  o.noise = 0.5;
  o.descriptor_noise = 0.25;
  o.descriptor_dim = 400;
  SyntheticTruth truth;
  const SupervisedData data = GenerateSynthetic(o, 3, &truth);
  for (std::size_t t = 0; t < data.tasks.size(); ++t) {
    const SupervisedTask& task = data.tasks[t];
    const Eigen::VectorXd e = task.y - task.x * truth.thetas[t];
    const Eigen::VectorXd u = task.descriptor - truth.d * truth.codes[t];
    // Sample std of 2000 (400) normal draws: within 5 standard errors.
    EXPECT_NEAR(std::sqrt(e.squaredNorm() / 2000.0), 0.5, 5 * 0.5 / std::sqrt(4000.0));
    EXPECT_NEAR(std::sqrt(u.squaredNorm() / 400.0), 0.25, 5 * 0.25 / std::sqrt(800.0));
  }
}

TEST(Synthetic, ATasksDataDoNotDependOnTheTasksAfterIt) {
  SyntheticOptions o = SmallSynthetic();
  o.descriptor_noise = 0.1;
  SyntheticTruth few_truth, many_truth;
  const SupervisedData few = GenerateSynthetic(o, 9, &few_truth);
  o.tasks += 5;
  const SupervisedData many = GenerateSynthetic(o, 9, &many_truth);
  ASSERT_EQ(many.tasks.size(), few.tasks.size() + 5);
  EXPECT_EQ(few_truth.l, many_truth.l);
  EXPECT_EQ(few_truth.d, many_truth.d);
  for (std::size_t t = 0; t < few.tasks.size(); ++t) {
    EXPECT_EQ(few.tasks[t].x, many.tasks[t].x);
    EXPECT_EQ(few.tasks[t].y, many.tasks[t].y);
    EXPECT_EQ(few.tasks[t].descriptor, many.tasks[t].descriptor);
    EXPECT_EQ(few_truth.codes[t], many_truth.codes[t]);
  }
  // The same seed again: the same data; another seed: other data.
  const SupervisedData again = GenerateSynthetic(o, 9, nullptr);
  const SupervisedData other = GenerateSynthetic(o, 10, nullptr);
  for (std::size_t t = 0; t < again.tasks.size(); ++t) {
    EXPECT_EQ(again.tasks[t].y, many.tasks[t].y);
    EXPECT_NE(other.tasks[t].y, many.tasks[t].y);
    EXPECT_NE(other.tasks[t].descriptor, many.tasks[t].descriptor);
  }
}

TEST(Synthetic, ClassificationDrawsLabelsFromTheSigmoid) {
  SyntheticOptions o = SmallSynthetic();
  o.problem = Problem::kClassification;
  o.tasks = 4;
  o.samples = 4000;
  SyntheticTruth truth;
  const SupervisedData data = GenerateSynthetic(o, 5, &truth);
  for (std::size_t t = 0; t < data.tasks.size(); ++t) {
    const SupervisedTask& task = data.tasks[t];
    EXPECT_TRUE((task.y.array() == 0.0 || task.y.array() == 1.0).all());
    // The mean label against the mean of sigmoid(x'theta): a sum of 4000
    // independent Bernoulli deviations, std <= 0.5 / sqrt(4000).
    const Eigen::ArrayXd p = 1.0 / (1.0 + (-(task.x * truth.thetas[t]).array()).exp());
    EXPECT_NEAR(task.y.mean(), p.mean(), 5 * 0.5 / std::sqrt(4000.0));
  }
}

TEST(Synthetic, ASingleClassTaskIsAClearError) {
  SyntheticOptions o = SmallSynthetic();
  o.problem = Problem::kClassification;
  o.samples = 1;  // one label per task: always a single class
  try {
    GenerateSynthetic(o, 1, nullptr);
    FAIL() << "a single-class task was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("synthetic task 1 drew only label"), std::string::npos) << m;
    EXPECT_NE(m.find("raise `samples`"), std::string::npos) << m;
  }
}

TEST(Synthetic, OptionsReadFromYamlAndWrittenBack) {
  SyntheticOptions o;
  const std::string yaml = config::ToYaml(o, true);
  EXPECT_NE(yaml.find("descriptor_noise: 0"), std::string::npos) << yaml;
  const YAML::Node node = YAML::Load("{problem: classification, tasks: 5, nonzeros: 3}");
  config::Context ctx("synthetic.yaml");
  config::Reader::Read(node, "data.synthetic", ctx, o);
  EXPECT_FALSE(ctx.HasErrors());
  EXPECT_EQ(o.problem, Problem::kClassification);
  EXPECT_EQ(o.tasks, 5);
  EXPECT_EQ(o.nonzeros, 3);
  config::Context bad("synthetic.yaml");
  SyntheticOptions b;
  config::Reader::Read(YAML::Load("{noise: -1, samples: 0}"), "data.synthetic", bad, b);
  EXPECT_TRUE(bad.HasErrors());
}

}  // namespace
}  // namespace tadell
