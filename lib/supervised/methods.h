// The methods of the supervised family (docs/supervised.md, "Methods"), by
// their config names: single_task (alpha(t) alone), the learners of
// lib/learners fed the supervised alpha(t), Gamma(t), phi(m(t)) (ella =
// PG-ELLA's update, tadell, go_mtl, tademtl, and descriptor_ridge where it
// is registered) and the zero-shot baselines that need no learner (pooled,
// mean, nearest, constant).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/registry.h"
#include "learners/learner.h"
#include "learners/method_options.h"
#include "supervised/base_learner.h"
#include "supervised/preprocess.h"
#include "supervised/task.h"

namespace tadell {

enum class SupervisedMethodKind { kSingleTask, kLearner, kPooled, kMean, kNearest, kConstant };

struct SupervisedMethodInfo {
  SupervisedMethodKind kind = SupervisedMethodKind::kLearner;
  std::string learner;     // the learners/ registry name (kind learner)
  bool learning = false;   // has a model of every training task (learning rows)
  bool zero_shot = false;  // has a model of every test task (zero_shot rows)
  // single_task's model of a test task is fit on that task's own training
  // part: the reference zero-shot tries to approach without data.
  bool reference = false;
};

using SupervisedMethodRegistry = Registry<SupervisedMethodInfo>;
const SupervisedMethodRegistry& SupervisedMethods();

// What every method of one fit sees: the training tasks' base fits
// (alpha(t), Gamma(t) from their training parts, in `train` order), their
// descriptor features, the lifelong stream (positions into the training
// tasks), the test tasks' descriptor features and own base fits (for the
// reference), and the training parts themselves (for pooled). Parts and fits
// are of the preprocessed data (supervised/preprocess.h), whose statistics
// come from the training parts' raw rows.
struct MethodInputs {
  Problem problem = Problem::kRegression;
  Preprocess preprocess;  // Eqs. P1-P3 of this fit
  // c of Eq. P3: the learners observe alpha(t) / c, and their models are
  // multiplied by c (preprocess.coupling_scale).
  double coupling_scale = 1.0;
  const MethodOptions* options = nullptr;
  const BaseLearnerOptions* base = nullptr;
  std::vector<SupervisedTask> train_parts;  // the training tasks' training rows
  std::vector<BaseFit> train_fits;
  std::vector<Eigen::VectorXd> train_phi;
  std::vector<int> stream;
  std::vector<BaseFit> test_fits;
  std::vector<Eigen::VectorXd> test_phi;
  int descriptor_constant_features = 0;
  std::uint64_t seed = 0;  // the learners' stream root
};

// A method's models: theta of every training task (learning methods) and
// of every test task (zero-shot methods and the reference), and for the
// saved model files its learned bases and codes and zero-shot codes.
struct MethodModels {
  std::vector<Eigen::VectorXd> train;
  std::vector<Eigen::VectorXd> test;
  std::optional<LearnedModel> model;
  std::vector<ZeroShotPolicy> zero_shot;
  nlohmann::json report;  // the learner's Report() (e.g. descriptor_ridge's W)
};

// The models of `method` from `in` (learners: a fresh learner from
// LearnerContext{d + 1, dm, ...} observing the stream, then Finish).
MethodModels FitMethod(const std::string& method, const MethodInputs& in);

}  // namespace tadell
