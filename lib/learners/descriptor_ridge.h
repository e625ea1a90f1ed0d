// The direct baseline of zero-shot transfer (docs/method.md, section 4.9): a
// ridge regression from a task's descriptor to its policy,
//
//   theta~ = W x(m),  x(m) = [phi(m); 1],
//   W = argmin (1/T) sum_t ||alpha(t) - W x_t||^2_{A_t} + ridge ||W_phi||_F^2,
//
// over the training tasks t with their latest alpha(t) (the single-task PG
// result of the lifelong stream the other learners observe), A_t = Gamma(t)
// (`gamma_weighted`) or the identity. W_phi is W without its last column:
// the intercept is not penalised, so the ridge shrinks toward the mean
// policy, not toward zero. phi here is the task-parameter features only; the
// constant feature of descriptor.constant is dropped (it would be a second,
// penalised intercept), so the method's results do not depend on it.
//
// The fit is the pure function FitDescriptorRidge; the learner only collects
// the observations, so any family that feeds a Learner (alpha, Gamma, phi)
// gets the same method.
#pragma once

#include <map>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "config/schema.h"
#include "learners/learner.h"

namespace tadell {

struct DescriptorRidgeOptions {
  double ridge = 1e-3;          // weight of ||W_phi||_F^2 (the intercept column unpenalised)
  bool gamma_weighted = false;  // weight each task's residual by Gamma(t) instead of I

  template <class V>
  void Visit(V& v) {
    v("ridge", ridge, "ridge weight on W (the intercept column is not penalised)",
      config::NonNegative());
    v("gamma_weighted", gamma_weighted,
      "weight each task's residual by its Gamma(t) (false: unweighted least squares)");
  }
};

// W (d x (p + 1)) minimising (1/T) sum_t ||alphas[t] - W [phis[t]; 1]||^2_{A_t}
// + ridge ||W_phi||_F^2, with A_t = (*gammas)[t], or I when gammas is null.
// Unweighted: W' = (X'X / T + ridge P)^-1 X'Y / T (X = rows x_t', Y = rows
// alpha_t', P = diag(1, ..., 1, 0)); weighted: vec(W) from
// (sum_t (x_t x_t') kron A_t / T + ridge P kron I) vec(W) = sum_t vec(A_t alpha_t x_t') / T.
// Throws InputError when the system is singular (ridge 0 with fewer tasks
// than p + 1, or descriptors that do not vary), DivergenceError when an
// input or W is non-finite.
Eigen::MatrixXd FitDescriptorRidge(const std::vector<Eigen::VectorXd>& phis,
                                   const std::vector<Eigen::VectorXd>& alphas,
                                   const std::vector<Eigen::MatrixXd>* gammas, double ridge);

// theta = W [phi; 1].
Eigen::VectorXd DescriptorRidgePolicy(const Eigen::MatrixXd& w, const Eigen::VectorXd& phi);

class DescriptorRidge final : public Learner {
 public:
  DescriptorRidge(const LearnerContext& ctx, const DescriptorRidgeOptions& options);

  // Keeps the task's latest alpha, Gamma and phi (without its constant feature).
  void Observe(const Observation& obs) override;
  // The fit of W.
  void Finish() override;
  // W [phi_t; 1] for a seen training task (theta_init before the fit).
  Eigen::VectorXd Policy(int task) const override;
  std::optional<ZeroShotPolicy> ZeroShot(const Eigen::VectorXd& phi) const override;
  // W, the options and every training task's alpha, Gamma and features.
  nlohmann::json Report() const override;

  const Eigen::MatrixXd& W() const { return w_; }

 private:
  struct TaskData {
    Eigen::VectorXd alpha, features;
    Eigen::MatrixXd gamma;
  };
  // phi without its trailing constant feature (LearnerContext).
  Eigen::VectorXd TaskFeatures(const Eigen::VectorXd& phi) const;

  DescriptorRidgeOptions options_;
  Eigen::VectorXd theta_init_;
  int constant_features_ = 0;
  std::map<int, TaskData> tasks_;
  Eigen::MatrixXd w_;  // empty before Finish
};

void RegisterDescriptorRidge(MethodRegistry& registry);

}  // namespace tadell
