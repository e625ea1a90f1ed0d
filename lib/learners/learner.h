// The learner interface (STYLE: "observe a task's alpha, Gamma and
// descriptor; give the policy for a task; give the zero-shot policy for a
// descriptor where it can"), and the registry of methods by their YAML name.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "core/registry.h"
#include "core/rng.h"

namespace tadell {

// One session's result (SPEC section 5, step 3): task t's new alpha(t) and
// Gamma(t), with its descriptor features phi(m(t)).
struct Observation {
  int task = 0;
  const Eigen::VectorXd& alpha;
  const Eigen::MatrixXd& gamma;
  const Eigen::VectorXd& phi;
};

// What a learner is built with.
struct LearnerContext {
  int policy_dim = 0;       // d = ds * da
  int descriptor_dim = 0;   // dm
  int train_tasks = 0;      // number of training tasks
  Eigen::VectorXd theta_init;
  std::uint64_t seed = 0;   // the learner's own stream root (trial, method)
};

class Learner {
 public:
  virtual ~Learner() = default;
  // One presentation of the lifelong stream, in schedule order.
  virtual void Observe(const Observation& obs) = 0;
  // Called once after the stream (batch learners fit here).
  virtual void Finish() {}
  // The policy a training task's learning curve starts from.
  virtual Eigen::VectorXd Policy(int task) const = 0;
  // The zero-shot policy for an unseen task's descriptor, where the method has one.
  virtual std::optional<Eigen::VectorXd> ZeroShot(const Eigen::VectorXd& /*phi*/) const {
    return std::nullopt;
  }
};

struct MethodInfo {
  std::function<std::unique_ptr<Learner>(const LearnerContext&)> make;
};

using MethodRegistry = Registry<MethodInfo>;
const MethodRegistry& Methods();

}  // namespace tadell
