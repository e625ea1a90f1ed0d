// Sinapov et al. 2015, learned inter-task transferability, as docs/method.md, section 4.6
// describes it (their paper is not at hand; the choices are ours and are
// documented in docs/design.md).
//
// Sources are the training tasks with their single-task policies alpha(s)
// (each task's latest alpha from the lifelong stream). The transferability
// of s to t is the mean per-step reward of `pg_iterations` PG iterations on t
// from alpha(s) minus the same from theta_init, measured for every ordered
// pair (O(T^2) PG runs; warm and scratch runs on t share their random
// numbers). A ridge regression from [phi_s, phi_t, |phi_s - phi_t|, 1] to
// transferability predicts it for a new task, which warm-starts from the
// source with the highest prediction.
//
// phi here is the task-parameter features only: the constant feature of
// descriptor.constant (the intercept of TaDeLL's D) is dropped. The
// regression has its own intercept, the 1; the constant would only add two
// columns collinear with it and a |phi_s - phi_t| column of zeros (singular
// at sinapov.ridge = 0), so Sinapov's results do not depend on it.
#pragma once

#include <functional>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/schema.h"
#include "learners/learner.h"

namespace tadell {

struct SinapovOptions {
  int pg_iterations = 10;         // PG iterations of each transferability probe
  double ridge = 1e-3;            // ridge of the regression (intercept included)
  double holdout_fraction = 0.2;  // pairs held out to report the fit's R^2

  template <class V>
  void Visit(V& v) {
    v("pg_iterations", pg_iterations, "PG iterations of each transferability probe",
      config::AtLeast(1));
    v("ridge", ridge, "ridge of the transferability regression", config::NonNegative());
    v("holdout_fraction", holdout_fraction, "fraction of pairs held out to report R^2",
      config::Between(0.0, 0.9));
  }
};

class Sinapov final : public Learner {
 public:
  Sinapov(const LearnerContext& ctx, const SinapovOptions& options);

  void Observe(const Observation& obs) override;
  void Finish() override;
  Eigen::VectorXd Policy(int task) const override;
  std::optional<ZeroShotPolicy> ZeroShot(const Eigen::VectorXd& phi) const override;
  nlohmann::json Report() const override;

  // Features of the pair (source, target): [phi_s, phi_t, |phi_s - phi_t|, 1].
  static Eigen::VectorXd PairFeatures(const Eigen::VectorXd& phi_s, const Eigen::VectorXd& phi_t);

 private:
  // phi without its trailing constant feature (LearnerContext).
  Eigen::VectorXd TaskFeatures(const Eigen::VectorXd& phi) const;

  SinapovOptions options_;
  LearnerContext ctx_;
  Rng rng_;
  std::map<int, Eigen::VectorXd> alpha_, phi_;
  std::vector<int> sources_;  // task ids in order
  Eigen::MatrixXd transfer_;  // transfer_(s, t), NaN on the diagonal
  Eigen::VectorXd scratch_;   // mean reward from theta_init per target
  Eigen::VectorXd weights_;
  double r2_heldout_ = 0;
  int heldout_pairs_ = 0;
};

void RegisterSinapov(MethodRegistry& registry);

}  // namespace tadell
