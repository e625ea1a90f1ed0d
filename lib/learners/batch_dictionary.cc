#include "learners/batch_dictionary.h"

#include <cmath>

#include "core/check.h"
#include "core/finite.h"
#include "core/format.h"
#include "sparse/basis.h"

namespace tadell {

BatchDictionary::BatchDictionary(const LearnerContext& ctx, const BatchOptions& options,
                                 bool use_descriptors)
    : options_(options),
      use_descriptors_(use_descriptors),
      theta_init_(ctx.theta_init),
      rng_(ctx.seed) {
  TADELL_CHECK_GT(ctx.policy_dim, 0);
  l_ = RandomBasis(ctx.policy_dim, options.k, options.init_scale, rng_);
  if (use_descriptors_) {
    TADELL_CHECK_GT(ctx.descriptor_dim, 0);
    d_ = RandomBasis(ctx.descriptor_dim, options.k, options.init_scale, rng_);
  }
}

void BatchDictionary::Observe(const Observation& obs) {
  RequireFiniteEntries(obs.alpha, "the observed alpha");
  RequireFiniteEntries(obs.gamma, "the observed Gamma");
  if (use_descriptors_) RequireFiniteEntries(obs.phi, "the descriptor phi");
  // The batch learners use each task's latest session.
  tasks_[obs.task] = {obs.alpha, obs.phi, obs.gamma,
                      use_descriptors_ ? Rho(options_, obs.gamma) : 0.0};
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
  // Finite or flagged (core/finite.h), with the scale of the inputs, which
  // says which one grew, worked out only for the message.
  // (`what` is a C string so the normal path builds no strings; task < 0:
  // not a task's.)
  const auto require = [this](const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what, int it,
                              int task = -1) {
    if (m.allFinite()) return;
    double alpha = 0, gamma = 0;
    for (const auto& [t, data] : tasks_) {
      alpha = std::max(alpha, LargestMagnitude(data.alpha));
      gamma = std::max(gamma, LargestMagnitude(data.gamma));
    }
    throw DivergenceError(
        std::string(what) + (task >= 0 ? " of training task " + std::to_string(task) : "") +
        " is non-finite in alternation " + std::to_string(it) + " (|alpha| up to " +
        FormatDouble(alpha) + ", |Gamma| up to " + FormatDouble(gamma) + ")");
  };

  for (int it = 0; it < options_.max_iterations; ++it) {
    // (i) every code for the current bases.
    for (const auto& [task, t] : tasks_) {
      codes_[task] = AddingWhere(
          [&] {
            return "alternation " + std::to_string(it) + " (the code of training task " +
                   std::to_string(task) + ")";
          },
          [&] { return CodeTask(l_, d_, t.alpha, t.gamma, t.phi, t.rho, options_); });
      require(codes_[task], "the code s", it, task);
    }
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
    require(l_, "the basis L", it);
    if (use_descriptors_) {
      d_ = OnlineBasis::BatchSolve(d_triples, static_cast<int>(d_.rows()), k, options_.lambda);
      require(d_, "the basis D", it);
    }
    history_.push_back(Objective());
    if (!std::isfinite(history_.back()))
      throw DivergenceError("the objective J is " + FormatDouble(history_.back()) +
                            " after alternation " + std::to_string(it));
    if (history_.size() >= 2) {
      const double prev = history_[history_.size() - 2];
      if ((prev - history_.back()) / std::max(std::abs(prev), 1e-300) < options_.tolerance) break;
    }
  }
}

Eigen::VectorXd BatchDictionary::Policy(int task) const {
  const auto it = codes_.find(task);
  if (it == codes_.end()) return theta_init_;
  Eigen::VectorXd theta = l_ * it->second;
  RequireFiniteEntries(theta, "the policy L s of training task " + std::to_string(task));
  return theta;
}

std::map<int, double> BatchDictionary::Rhos() const {
  std::map<int, double> rhos;
  for (const auto& [task, t] : tasks_) rhos[task] = t.rho;
  return rhos;
}

std::optional<ZeroShotPolicy> BatchDictionary::ZeroShot(const Eigen::VectorXd& phi) const {
  if (!use_descriptors_) return std::nullopt;
  return ZeroShotFromBases(l_, d_, phi, ZeroShotMu(options_, Rhos()), options_.lasso,
                           options_.zero_shot_guard, &codes_);
}

std::optional<LearnedModel> BatchDictionary::Model() const {
  LearnedModel m;
  m.l = l_;
  if (use_descriptors_) {
    m.d = d_;
    m.rhos = Rhos();
    m.rho_auto = options_.rho.is_auto;
    m.rho_scale = options_.rho_scale;
    m.zero_shot_guard = options_.zero_shot_guard;
  }
  m.codes = codes_;
  m.mu = options_.mu;
  m.zero_shot_mu = use_descriptors_ ? ZeroShotMu(options_, m.rhos) : 0.0;
  m.lambda = options_.lambda;
  m.objective = history_;
  return m;
}

}  // namespace tadell
