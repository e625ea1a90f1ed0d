// The preprocessing of a supervised fit (docs/supervised_method.md, section
// 0): statistics of the features and of the target computed from the rows
// the fit learns from (the training tasks' training parts, never a test
// task's or an evaluation row), applied to every task's rows before its base
// fit, and undone on the models so that scores are in the data's own units.
//
//   features   x~_j = (x_j - m_j) / s_j  (standardize; m_j, s_j the mean and
//              population s.d. of column j over the fit's rows; s_j = 1 when
//              the column does not vary there), or x~ = x (none). The
//              constant feature stays 1.                                   (Eq. P1)
//   target     y~ = (y - m_y) / s_y (regression): center m_y = the mean,
//              s_y = 1; standardize m_y = the mean, s_y = the s.d.; none
//              m_y = 0, s_y = 1. Classification labels are left as they are.  (Eq. P2)
//   coupling   the dictionary learners see alpha~ / c and return models of
//              that scale, multiplied back by c, with c = sd(y~) over the
//              fit's rows (1 for classification, and exactly 1 for
//              standardize), so the codes do not depend on the target's
//              units: y -> a y leaves every code the same.             (Eq. P3)
//   raw model  a model theta~ of (x~, y~) predicts m_y + s_y theta~'x~, which
//              is theta'x with theta_j = s_y theta~_j / s_j and intercept
//              m_y + s_y (theta~_0 - sum_j theta~_j m_j / s_j).            (Eq. P4)
#pragma once

#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "config/schema.h"
#include "core/enum_names.h"
#include "supervised/task.h"

namespace tadell {

enum class FeatureTransform { kStandardize, kNone };
template <>
struct EnumNames<FeatureTransform> {
  static constexpr NameTable<FeatureTransform, 2> kNames = {{
      {FeatureTransform::kStandardize, "standardize"},
      {FeatureTransform::kNone, "none"},
  }};
};

enum class TargetTransform { kCenter, kStandardize, kNone };
template <>
struct EnumNames<TargetTransform> {
  static constexpr NameTable<TargetTransform, 3> kNames = {{
      {TargetTransform::kCenter, "center"},
      {TargetTransform::kStandardize, "standardize"},
      {TargetTransform::kNone, "none"},
  }};
};

// The config section `preprocess:`.
struct PreprocessOptions {
  FeatureTransform features = FeatureTransform::kStandardize;
  TargetTransform target = TargetTransform::kCenter;

  template <class V>
  void Visit(V& v) {
    v("features", features,
      "standardize: z-score each feature with the fit's training rows' mean and s.d.; none",
      config::Choice{});
    v("target", target,
      "regression target: center (minus the training rows' mean), standardize (also divided "
      "by their s.d.) or none",
      config::Choice{});
  }
};

// The fitted statistics of Eqs. P1-P3 (d = the features without the
// constant one).
struct Preprocess {
  Eigen::VectorXd feature_mean;   // m_j, d entries (0 for none)
  Eigen::VectorXd feature_scale;  // s_j, d entries (1 for none)
  double target_mean = 0.0;       // m_y
  double target_scale = 1.0;      // s_y
  double coupling_scale = 1.0;    // c of Eq. P3
};

// The mean and population s.d. of `values` computed on values / max|v|, so
// that neither overflows or loses range at any finite scale (1e300 or
// 1e-300 alike); {0, 0} for no values.
struct MeanSd {
  double mean = 0.0, sd = 0.0;
};
MeanSd RobustMeanSd(const std::vector<double>& values);

// Eqs. P1-P3 from the rows of `parts` (raw data; every part with the same
// column count, at least one row in all).
Preprocess FitPreprocess(const PreprocessOptions& options, Problem problem,
                         const std::vector<SupervisedTask>& parts);

// A task's rows transformed by Eqs. P1-P2 (id, name, descriptor kept).
SupervisedTask ApplyPreprocess(const Preprocess& p, const SupervisedTask& task);

// Eq. P4: the model of the raw data equal to the model theta~ of the
// transformed data.
Eigen::VectorXd RawModel(const Preprocess& p, const Eigen::VectorXd& theta);

// The statistics as saved in a model file: {"feature_mean", "feature_scale",
// "target_mean", "target_scale", "coupling_scale"}.
nlohmann::json PreprocessJson(const Preprocess& p);

}  // namespace tadell
