// The learner interface (STYLE: "observe a task's alpha, Gamma and
// descriptor; give the policy for a task; give the zero-shot policy for a
// descriptor where it can"), and the registry of methods by their YAML name.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/finite.h"
#include "core/registry.h"
#include "core/rng.h"
#include "learners/zero_shot_guard.h"

namespace tadell {

// One session's result (docs/method.md, section 6.3): task t's new alpha(t) and
// Gamma(t), with its descriptor features phi(m(t)).
struct Observation {
  int task = 0;
  const Eigen::VectorXd& alpha;
  const Eigen::MatrixXd& gamma;
  const Eigen::VectorXd& phi;
};

// What a learner is built with.
struct LearnerContext {
  int policy_dim = 0;      // d = ds * da
  int descriptor_dim = 0;  // dm
  // The trailing entries of phi that are the constant feature
  // (descriptor.constant), not task parameters: 0 or 1, included in dm.
  int descriptor_constant_features = 0;
  int train_tasks = 0;  // number of training tasks
  Eigen::VectorXd theta_init;
  std::uint64_t seed = 0;  // the learner's own stream root (trial, method)
  int threads = 1;         // for learners with parallel inner work (Sinapov)
  // PG on training task `target` from `theta` for `iterations` iterations;
  // returns the mean per-step reward of those iterations' batches. Its
  // random numbers depend on (trial, target, iteration) only. Set by the
  // runner for methods that probe tasks (Sinapov).
  std::function<double(int target, const Eigen::VectorXd& theta, int iterations)> transfer_probe;
};

// A zero-shot policy from a descriptor alone (Alg. 2): the code and theta.
struct ZeroShotPolicy {
  Eigen::VectorXd code;  // the sparse code (empty for methods without one)
  Eigen::VectorXd theta;
  int source = -1;  // Sinapov: the training task whose policy is reused
  Eigen::VectorXd unguarded_code;  // Alg. 2's code before a zero-shot guard (empty without one)
};

// What a dictionary learner has learned, for saving and re-computation.
struct LearnedModel {
  Eigen::MatrixXd l;                     // d x k
  Eigen::MatrixXd d;                     // dm x k, empty without descriptors
  std::map<int, Eigen::VectorXd> codes;  // s(t) of every seen training task
  std::map<int, double> rhos;            // rho(t) used for D (TaDeLL)
  // How rho(t) was set (TaDeLL, TaDeMTL): rho(t) = rho_scale * (rho_auto ?
  // mean(diag(Gamma(t))) : the fixed rho).
  bool rho_auto = false;
  double rho_scale = 1.0;
  // The guard of the zero-shot codes (TaDeLL, TaDeMTL; zero_shot_guard.h).
  ZeroShotGuard zero_shot_guard = ZeroShotGuard::kNone;
  double mu = 0;
  double zero_shot_mu = 0;        // mu of the zero-shot LASSO (TaDeLL, TaDeMTL)
  std::vector<double> objective;  // batch learners: J after each alternation
  double lambda = 0;
};

// A learner's contract includes "finite or flagged" (core/finite.h): a
// non-finite observation, code, basis or policy makes it throw
// DivergenceError saying what went non-finite, never returns it.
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
  virtual std::optional<ZeroShotPolicy> ZeroShot(const Eigen::VectorXd& /*phi*/) const {
    return std::nullopt;
  }
  // The learned bases and codes, where the method has them.
  virtual std::optional<LearnedModel> Model() const { return std::nullopt; }
  // What else a method saves (Sinapov: the transferability matrix and fit).
  virtual nlohmann::json Report() const { return nullptr; }
};

struct MethodOptions;      // method_options.h
struct DictionaryOptions;  // dictionary.h

// A method's registry entry (learners/<method>.cc registers it): how to build
// it and what it is, so that no code elsewhere switches on method names.
struct MethodInfo {
  std::function<std::unique_ptr<Learner>(const LearnerContext&, const MethodOptions&)> make;
  bool zero_shot = false;         // has a zero-shot policy for unseen descriptors
  bool learning_curve = true;     // gets learning-curve rows on the training tasks
  bool probes_tasks = false;      // needs LearnerContext::transfer_probe
  bool uses_descriptors = false;  // learns from the descriptor features phi
  bool studied = false;           // may be studied by the appendix studies (studies.methods)
  // Its every policy is theta_init (pg): the reference of every jumpstart,
  // so it warm-starts the test tasks from theta_init beside the zero-shot
  // methods, and has no learned policy to record.
  bool theta_init_baseline = false;
  std::string options_section;  // the config section of its options; "" = none
  // The k, mu, lambda that `tadell tune` sets; empty for a method that has
  // none (not tunable).
  std::function<DictionaryOptions*(MethodOptions&)> tuned_options;

  bool tunable() const { return static_cast<bool>(tuned_options); }
};

// Throws DivergenceError "<what> is non-finite<detail>" unless every entry
// of m is finite.
inline void RequireFiniteEntries(const Eigen::Ref<const Eigen::MatrixXd>& m,
                                 const std::string& what, const std::string& detail = "") {
  if (!m.allFinite()) throw DivergenceError(what + " is non-finite" + detail);
}

using MethodRegistry = Registry<MethodInfo>;
const MethodRegistry& Methods();

// The names of the registered methods with a property, in registry order,
// e.g. MethodNames([](const MethodInfo& m) { return m.tunable(); }).
std::vector<std::string> MethodNames(bool (*has)(const MethodInfo&));

}  // namespace tadell
