// The supervised preprocessing (docs/supervised_method.md, section 0):
// statistics exact at any scale, fitted on the rows given and nothing else,
// the raw model of Eq. P4 against predictions on transformed rows, and the
// scale-free coupling: a trial on the target times 100 gives the same codes,
// the same explained variance and 100 times the RMSE.
#include "supervised/preprocess.h"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/rng.h"
#include "supervised/config.h"
#include "supervised/synthetic.h"
#include "supervised/trial.h"

namespace tadell::preprocess_test {
namespace {

using ::tadell::Problem;

SupervisedTask Task(int rows, std::uint64_t seed, double level) {
  Rng rng(seed);
  SupervisedTask t;
  t.name = "t" + std::to_string(seed);
  t.x = Eigen::MatrixXd::Ones(rows, 3);
  t.y.resize(rows);
  for (int i = 0; i < rows; ++i) {
    t.x(i, 0) = 5.0 + 2.0 * rng.Normal();
    t.x(i, 1) = rng.Uniform() < 0.5 ? 1.0 : 0.0;
    t.y(i) = level + 3.0 * t.x(i, 0) - t.x(i, 1) + rng.Normal();
  }
  return t;
}

TEST(Preprocess, MeanAndSdAreExactAtExtremeScales) {
  for (double scale : {1.0, 1e300, 1e-300, 1e154}) {
    const MeanSd s = RobustMeanSd({1.0 * scale, 3.0 * scale, 5.0 * scale, 7.0 * scale});
    EXPECT_NEAR(s.mean / scale, 4.0, 1e-15) << scale;
    EXPECT_NEAR(s.sd / scale, std::sqrt(5.0), 1e-15) << scale;
  }
  const MeanSd zero = RobustMeanSd({0.0, 0.0});
  EXPECT_EQ(zero.mean, 0.0);
  EXPECT_EQ(zero.sd, 0.0);
  const MeanSd none = RobustMeanSd({});
  EXPECT_EQ(none.mean, 0.0);
}

TEST(Preprocess, StatisticsComeFromTheGivenRowsOnly) {
  const std::vector<SupervisedTask> parts = {Task(30, 1, 20.0), Task(20, 2, 25.0)};
  PreprocessOptions o;
  const Preprocess p = FitPreprocess(o, Problem::kRegression, parts);
  // By hand over the 50 rows.
  for (Eigen::Index j = 0; j < 2; ++j) {
    double sum = 0.0, sq = 0.0;
    for (const auto& t : parts) sum += t.x.col(j).sum();
    const double mean = sum / 50.0;
    for (const auto& t : parts) sq += (t.x.col(j).array() - mean).square().sum();
    EXPECT_NEAR(p.feature_mean(j), mean, 1e-12);
    EXPECT_NEAR(p.feature_scale(j), std::sqrt(sq / 50.0), 1e-12);
  }
  double ysum = 0.0, ysq = 0.0;
  for (const auto& t : parts) ysum += t.y.sum();
  for (const auto& t : parts) ysq += (t.y.array() - ysum / 50.0).square().sum();
  EXPECT_NEAR(p.target_mean, ysum / 50.0, 1e-12);
  EXPECT_EQ(p.target_scale, 1.0);  // center
  EXPECT_NEAR(p.coupling_scale, std::sqrt(ysq / 50.0), 1e-12);
  // A test task of another level changes nothing: it is not among the parts.
  o.target = TargetTransform::kStandardize;
  const Preprocess z = FitPreprocess(o, Problem::kRegression, parts);
  EXPECT_NEAR(z.target_scale, std::sqrt(ysq / 50.0), 1e-12);
  EXPECT_EQ(z.coupling_scale, 1.0);
  o.target = TargetTransform::kNone;
  o.features = FeatureTransform::kNone;
  const Preprocess none = FitPreprocess(o, Problem::kRegression, parts);
  EXPECT_EQ(none.target_mean, 0.0);
  EXPECT_EQ(none.feature_mean, Eigen::VectorXd::Zero(2));
  EXPECT_EQ(none.feature_scale, Eigen::VectorXd::Ones(2));
  // Classification leaves the labels alone.
  const Preprocess c = FitPreprocess(PreprocessOptions{}, Problem::kClassification, parts);
  EXPECT_EQ(c.target_mean, 0.0);
  EXPECT_EQ(c.target_scale, 1.0);
  EXPECT_EQ(c.coupling_scale, 1.0);
}

TEST(Preprocess, AColumnWithoutSpreadIsCentredOnly) {
  std::vector<SupervisedTask> parts = {Task(10, 3, 0.0)};
  parts[0].x.col(1).setConstant(4.0);
  const Preprocess p = FitPreprocess(PreprocessOptions{}, Problem::kRegression, parts);
  EXPECT_EQ(p.feature_mean(1), 4.0);
  EXPECT_EQ(p.feature_scale(1), 1.0);
  const SupervisedTask t = ApplyPreprocess(p, parts[0]);
  EXPECT_TRUE((t.x.col(1).array() == 0.0).all());
  EXPECT_TRUE((t.x.col(2).array() == 1.0).all());  // the constant feature
}

TEST(Preprocess, TheRawModelPredictsWhatTheModelPredictsOnTransformedRows) {
  const std::vector<SupervisedTask> parts = {Task(30, 4, 20.0)};
  PreprocessOptions o;
  o.target = TargetTransform::kStandardize;
  const Preprocess p = FitPreprocess(o, Problem::kRegression, parts);
  const SupervisedTask other = Task(15, 5, 30.0);
  const SupervisedTask moved = ApplyPreprocess(p, other);
  const Eigen::Vector3d theta(0.3, -0.7, 0.2);
  const Eigen::VectorXd expected =
      (p.target_mean + p.target_scale * (moved.x * theta).array()).matrix();
  EXPECT_LE((other.x * RawModel(p, theta) - expected).lpNorm<Eigen::Infinity>(), 1e-12 * 30);
  // With no transform the raw model is the model, bit for bit.
  PreprocessOptions none;
  none.features = FeatureTransform::kNone;
  none.target = TargetTransform::kNone;
  const Preprocess q = FitPreprocess(none, Problem::kRegression, parts);
  EXPECT_EQ(RawModel(q, theta), Eigen::VectorXd(theta));
  EXPECT_EQ(ApplyPreprocess(q, other).x, other.x);
  EXPECT_EQ(ApplyPreprocess(q, other).y, other.y);
}

// The rows of a trial keyed by (experiment, split, task, method, n, metric).
std::map<std::string, double> Values(const SupervisedTrialResult& r) {
  std::map<std::string, double> v;
  for (const SupervisedRow& row : r.rows)
    v[row.experiment + "/" + row.split + "/" + row.task + "/" + row.method + "/" + row.n + "/" +
      row.metric] = row.value;
  return v;
}

// The codes s of every model file of a trial, in file order.
std::vector<double> Codes(const SupervisedTrialResult& r) {
  std::vector<double> out;
  for (const auto& [file, model] : r.models)
    for (const char* part : {"train", "test"})
      if (model.contains(part))
        for (const auto& t : model[part])
          if (t.contains("s"))
            for (const auto& x : t["s"]) out.push_back(x.get<double>());
  return out;
}

TEST(Preprocess, ATargetTimesAHundredLeavesCodesAndRelativeScoresUnchanged) {
  for (TargetTransform target :
       {TargetTransform::kCenter, TargetTransform::kStandardize, TargetTransform::kNone}) {
    SupervisedConfig config;
    config.data.synthetic.tasks = 16;
    config.data.synthetic.samples = 24;
    config.data.synthetic.features = 4;
    config.data.synthetic.k = 2;
    config.data.synthetic.descriptor_dim = 3;
    config.data.synthetic.nonzeros = 1;
    config.preprocess.target = target;
    config.experiments = {"learning", "zero_shot", "sample_efficiency"};
    config.sample_efficiency.n = {8};
    config.methods = {"single_task", "ella", "tadell", "tademtl", "pooled", "mean", "constant"};
    const SupervisedData data = GenerateSynthetic(config.data.synthetic, config.seed, nullptr);
    SupervisedData scaled = data;
    for (SupervisedTask& t : scaled.tasks) t.y *= 100.0;
    const auto tick = [](std::uint64_t) {};
    const SupervisedTrialResult a = RunSupervisedTrial(config, data, nullptr, 0, tick);
    const SupervisedTrialResult b = RunSupervisedTrial(config, scaled, nullptr, 0, tick);
    const std::vector<double> ca = Codes(a), cb = Codes(b);
    ASSERT_EQ(ca.size(), cb.size());
    ASSERT_FALSE(ca.empty()) << a.models.size() << " model files, " << a.rows.size() << " rows " << a.models[0].second.dump().substr(0, 300) << data.tasks.size();
    for (std::size_t i = 0; i < ca.size(); ++i) EXPECT_NEAR(ca[i], cb[i], 1e-10) << i;
    const auto va = Values(a), vb = Values(b);
    ASSERT_EQ(va.size(), vb.size());
    int compared = 0;
    for (const auto& [key, value] : va) {
      const double other = vb.at(key);
      if (key.find("/rmse") != std::string::npos) {
        EXPECT_NEAR(other, 100.0 * value, 1e-10 * 100.0 * std::abs(value)) << key;
      } else {
        EXPECT_NEAR(other, value, 1e-10) << key;
      }
      ++compared;
    }
    EXPECT_GT(compared, 100);
  }
}

}  // namespace
}  // namespace tadell::preprocess_test
