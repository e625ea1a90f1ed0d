#include "learners/batch_dictionary.h"

#include <cmath>

#include "core/check.h"
#include "sparse/basis.h"

namespace tadell {

BatchDictionary::BatchDictionary(const LearnerContext& ctx, const BatchOptions& options,
                                 bool use_descriptors)
    : options_(options),
      use_descriptors_(use_descriptors),
      theta_init_(ctx.theta_init),
      rng_(ctx.seed) {
  TADELL_CHECK_GT(ctx.policy_dim, 0);
  auto random = [&](int rows) {
    Eigen::MatrixXd m(rows, options.k);
    for (int j = 0; j < options.k; ++j)
      for (int i = 0; i < rows; ++i) m(i, j) = options.init_scale * rng_.Normal();
    return m;
  };
  l_ = random(ctx.policy_dim);
  if (use_descriptors_) {
    TADELL_CHECK_GT(ctx.descriptor_dim, 0);
    d_ = random(ctx.descriptor_dim);
  }
}

void BatchDictionary::Observe(const Observation& obs) {
  TaskData t{obs.alpha, obs.phi, obs.gamma, 0.0};
  if (use_descriptors_)
    t.rho = options_.rho.is_auto ? obs.gamma.diagonal().mean() : options_.rho.value;
  tasks_[obs.task] = std::move(t);  // the batch learners use each task's latest session
}

Eigen::VectorXd BatchDictionary::Code(const TaskData& t) const {
  Eigen::MatrixXd gram = l_.transpose() * t.gamma * l_;
  Eigen::VectorXd c = l_.transpose() * (t.gamma * t.alpha);
  if (use_descriptors_) {
    gram.noalias() += t.rho * (d_.transpose() * d_);
    c.noalias() += t.rho * (d_.transpose() * t.phi);
  }
  return SolveLassoGram(gram, c, options_.mu, options_.lasso).s;
}

double BatchDictionary::Objective() const {
  double sum = 0;
  for (const auto& [task, t] : tasks_) {
    const Eigen::VectorXd& s = codes_.at(task);
    const Eigen::VectorXd r = t.alpha - l_ * s;
    sum += r.dot(t.gamma * r) + options_.mu * s.lpNorm<1>();
    if (use_descriptors_) sum += t.rho * (t.phi - d_ * s).squaredNorm();
  }
  double reg = l_.squaredNorm();
  if (use_descriptors_) reg += d_.squaredNorm();
  return sum / static_cast<double>(tasks_.size()) + options_.lambda * reg;
}

void BatchDictionary::Finish() {
  if (tasks_.empty()) return;
  history_.clear();
  const int k = options_.k;
  for (int it = 0; it < options_.max_iterations; ++it) {
    // (i) every code for the current bases.
    for (const auto& [task, t] : tasks_) codes_[task] = Code(t);
    // (ii) the bases in closed form for these codes (basis.h).
    std::map<int, OnlineBasis::Triple> l_triples, d_triples;
    for (const auto& [task, t] : tasks_) {
      l_triples[task] = {codes_[task], t.alpha, t.gamma};
      if (use_descriptors_) {
        const Eigen::Index dm = t.phi.size();
        d_triples[task] = {codes_[task], t.phi, t.rho * Eigen::MatrixXd::Identity(dm, dm)};
      }
    }
    l_ = OnlineBasis::BatchSolve(l_triples, static_cast<int>(l_.rows()), k, options_.lambda);
    if (use_descriptors_)
      d_ = OnlineBasis::BatchSolve(d_triples, static_cast<int>(d_.rows()), k, options_.lambda);
    history_.push_back(Objective());
    if (history_.size() >= 2) {
      const double prev = history_[history_.size() - 2];
      if ((prev - history_.back()) / std::max(std::abs(prev), 1e-300) < options_.tolerance) break;
    }
  }
}

Eigen::VectorXd BatchDictionary::Policy(int task) const {
  const auto it = codes_.find(task);
  return it == codes_.end() ? theta_init_ : Eigen::VectorXd(l_ * it->second);
}

double BatchDictionary::ZeroShotMu() const {
  if (!options_.zero_shot_mu.is_auto) return options_.zero_shot_mu.value;
  double sum = 0;
  for (const auto& [task, t] : tasks_) sum += t.rho;
  return tasks_.empty() ? options_.mu : options_.mu / (sum / static_cast<double>(tasks_.size()));
}

std::optional<ZeroShotPolicy> BatchDictionary::ZeroShot(const Eigen::VectorXd& phi) const {
  if (!use_descriptors_) return std::nullopt;
  ZeroShotPolicy z;
  z.code = SolveLassoGram(d_.transpose() * d_, d_.transpose() * phi, ZeroShotMu(), options_.lasso).s;
  z.theta = l_ * z.code;
  return z;
}

std::optional<LearnedModel> BatchDictionary::Model() const {
  LearnedModel m;
  m.l = l_;
  if (use_descriptors_) {
    m.d = d_;
    for (const auto& [task, t] : tasks_) m.rhos[task] = t.rho;
  }
  m.codes = codes_;
  m.mu = options_.mu;
  m.zero_shot_mu = use_descriptors_ ? ZeroShotMu() : 0.0;
  m.lambda = options_.lambda;
  m.objective = history_;
  return m;
}

}  // namespace tadell
