// The batch multi-task learners of docs/method.md, section 4.5: GO-MTL (Kumar & Daume
// 2012; Eq. 1 solved in batch) and TaDeMTL (Eq. 7 in batch). Given every
// training task's latest alpha(t), Gamma(t) (and phi(m(t))), they minimise
//
//   J(K, S) = (1/T) sum_t ( ||beta_t - K s_t||^2_{A_t} + mu ||s_t||_1 ) + lambda ||K||_F^2
//
// (GO-MTL: beta = alpha, K = L, A = Gamma; TaDeMTL: beta = [alpha; phi],
// K = [L; D], A = blockdiag(Gamma, rho I)) by alternating (i) the LASSO of
// every s_t for fixed K and (ii) the closed-form basis for fixed codes, until
// the relative decrease of J is below `tolerance` or `max_iterations`. Each
// step minimises J over its block, so J never increases (a test).
#pragma once

#include <map>
#include <vector>

#include "learners/dictionary.h"

namespace tadell {

struct BatchOptions : DictionaryOptions {
  double tolerance = 1e-8;   // stop when (J_prev - J) / |J_prev| < tolerance
  int max_iterations = 100;  // alternations at most

  template <class V>
  void Visit(V& v, bool with_rho) {
    DictionaryOptions::Visit(v, with_rho);
    v("tolerance", tolerance, "stop when the objective's relative decrease is below this",
      config::Positive());
    v("max_iterations", max_iterations, "alternations (codes, then bases) at most",
      config::AtLeast(1));
  }
};

// Finite or flagged: Observe and Finish throw DivergenceError (core/finite.h)
// when an observation, a code, a basis or the objective is non-finite.
class BatchDictionary final : public Learner {
 public:
  BatchDictionary(const LearnerContext& ctx, const BatchOptions& options, bool use_descriptors);

  // Keeps the task's latest alpha, Gamma and phi.
  void Observe(const Observation& obs) override;
  // The alternating optimisation.
  void Finish() override;
  Eigen::VectorXd Policy(int task) const override;
  std::optional<ZeroShotPolicy> ZeroShot(const Eigen::VectorXd& phi) const override;
  std::optional<LearnedModel> Model() const override;

  // J after each alternation (the first entry: after the first codes and basis).
  const std::vector<double>& objective_history() const { return history_; }
  double Objective() const;

 private:
  struct TaskData {
    Eigen::VectorXd alpha, phi;
    Eigen::MatrixXd gamma;
    double rho = 0;
  };
  std::map<int, double> Rhos() const;

  BatchOptions options_;
  bool use_descriptors_;
  Eigen::VectorXd theta_init_;
  Rng rng_;
  Eigen::MatrixXd l_, d_;
  std::map<int, TaskData> tasks_;
  std::map<int, Eigen::VectorXd> codes_;
  std::vector<double> history_;
};

}  // namespace tadell
