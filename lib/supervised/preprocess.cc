#include "supervised/preprocess.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "learners/model_json.h"

namespace tadell {

MeanSd RobustMeanSd(const std::vector<double>& values) {
  MeanSd out;
  if (values.empty()) return out;
  double top = 0.0;
  for (double v : values) top = std::max(top, std::abs(v));
  if (top == 0.0) return out;
  const double n = static_cast<double>(values.size());
  double sum = 0.0;
  for (double v : values) sum += v / top;
  const double mean = sum / n;  // of v / top, in [-1, 1]
  double sum_sq = 0.0;
  for (double v : values) sum_sq += (v / top - mean) * (v / top - mean);
  out.mean = mean * top;
  out.sd = std::sqrt(sum_sq / n) * top;
  return out;
}

namespace {

// Every value of column j (or of the target, j = -1) over the parts' rows.
std::vector<double> Column(const std::vector<SupervisedTask>& parts, Eigen::Index j) {
  std::vector<double> v;
  for (const SupervisedTask& t : parts) {
    const Eigen::Index n = t.x.rows();
    for (Eigen::Index i = 0; i < n; ++i) v.push_back(j < 0 ? t.y(i) : t.x(i, j));
  }
  return v;
}

bool Varies(const std::vector<double>& v) {
  return !v.empty() && std::any_of(v.begin(), v.end(), [&](double x) { return x != v.front(); });
}

}  // namespace

Preprocess FitPreprocess(const PreprocessOptions& options, Problem problem,
                         const std::vector<SupervisedTask>& parts) {
  TADELL_CHECK(!parts.empty());
  const Eigen::Index d = parts.front().x.cols() - 1;
  for (const SupervisedTask& t : parts) TADELL_CHECK_EQ(t.x.cols(), d + 1);
  Preprocess p;
  p.feature_mean = Eigen::VectorXd::Zero(d);
  p.feature_scale = Eigen::VectorXd::Ones(d);
  if (options.features == FeatureTransform::kStandardize)
    for (Eigen::Index j = 0; j < d; ++j) {
      const std::vector<double> v = Column(parts, j);
      const MeanSd s = RobustMeanSd(v);
      p.feature_mean(j) = s.mean;
      // Eq. P1: a column without spread among these rows is centred only
      // (its computed s.d. would be rounding noise).
      if (Varies(v) && s.sd > 0.0) p.feature_scale(j) = s.sd;
    }
  if (problem != Problem::kRegression) return p;
  const std::vector<double> y = Column(parts, -1);
  const MeanSd s = RobustMeanSd(y);
  const double sd = Varies(y) && s.sd > 0.0 ? s.sd : 1.0;
  switch (options.target) {
    case TargetTransform::kCenter:
      p.target_mean = s.mean;
      p.coupling_scale = sd;
      break;
    case TargetTransform::kStandardize:
      p.target_mean = s.mean;
      p.target_scale = sd;
      break;  // coupling_scale stays exactly 1
    case TargetTransform::kNone:
      p.coupling_scale = sd;
      break;
  }
  return p;
}

SupervisedTask ApplyPreprocess(const Preprocess& p, const SupervisedTask& task) {
  const Eigen::Index d = p.feature_mean.size();
  TADELL_CHECK_EQ(task.x.cols(), d + 1);
  SupervisedTask out = task;
  for (Eigen::Index j = 0; j < d; ++j)
    out.x.col(j) = (task.x.col(j).array() - p.feature_mean(j)) / p.feature_scale(j);
  if (p.target_mean != 0.0 || p.target_scale != 1.0)
    out.y = (task.y.array() - p.target_mean) / p.target_scale;
  return out;
}

Eigen::VectorXd RawModel(const Preprocess& p, const Eigen::VectorXd& theta) {
  const Eigen::Index d = p.feature_mean.size();
  TADELL_CHECK_EQ(theta.size(), d + 1);
  Eigen::VectorXd raw(d + 1);
  double intercept = theta(d);
  for (Eigen::Index j = 0; j < d; ++j) {
    const double w = theta(j) / p.feature_scale(j);
    raw(j) = p.target_scale * w;
    intercept -= w * p.feature_mean(j);
  }
  raw(d) = p.target_mean + p.target_scale * intercept;
  return raw;
}

nlohmann::json PreprocessJson(const Preprocess& p) {
  return {{"feature_mean", VectorJson(p.feature_mean)},
          {"feature_scale", VectorJson(p.feature_scale)},
          {"target_mean", p.target_mean},
          {"target_scale", p.target_scale},
          {"coupling_scale", p.coupling_scale}};
}

}  // namespace tadell
