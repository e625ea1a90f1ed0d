#include "learners/dictionary.h"

#include "core/check.h"

namespace tadell {

namespace {
Eigen::MatrixXd RandomMatrix(int rows, int cols, double scale, Rng& rng) {
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = scale * rng.Normal();
  return m;
}
}  // namespace

LifelongDictionary::LifelongDictionary(const LearnerContext& ctx, const DictionaryOptions& options,
                                       bool use_descriptors)
    : options_(options),
      use_descriptors_(use_descriptors),
      theta_init_(ctx.theta_init),
      rng_(ctx.seed),
      l_basis_(ctx.policy_dim, options.k, options.lambda) {
  TADELL_CHECK_GT(ctx.policy_dim, 0);
  l_ = RandomMatrix(ctx.policy_dim, options.k, options.init_scale, rng_);
  if (use_descriptors_) {
    TADELL_CHECK_GT(ctx.descriptor_dim, 0);
    d_ = RandomMatrix(ctx.descriptor_dim, options.k, options.init_scale, rng_);
    d_basis_.emplace(ctx.descriptor_dim, options.k, options.lambda);
  }
}

void LifelongDictionary::RedrawZeroColumns() {
  // A column no task uses solves to exactly zero (its block of the system is
  // lambda I with a zero right-hand side); redraw it so the next code can use it.
  for (int j = 0; j < options_.k; ++j) {
    const bool zero = l_.col(j).isZero(0.0) && (!use_descriptors_ || d_.col(j).isZero(0.0));
    if (!zero) continue;
    for (Eigen::Index i = 0; i < l_.rows(); ++i) l_(i, j) = options_.init_scale * rng_.Normal();
    if (use_descriptors_)
      for (Eigen::Index i = 0; i < d_.rows(); ++i) d_(i, j) = options_.init_scale * rng_.Normal();
  }
}

void LifelongDictionary::Observe(const Observation& obs) {
  TADELL_CHECK_EQ(obs.alpha.size(), l_.rows());
  RedrawZeroColumns();
  // Gram matrix and linear term of the LASSO (lasso.h): G = K'AK, c = K'A beta.
  Eigen::MatrixXd gram = l_.transpose() * obs.gamma * l_;
  Eigen::VectorXd c = l_.transpose() * (obs.gamma * obs.alpha);
  double rho = 0.0;
  if (use_descriptors_) {
    TADELL_CHECK_EQ(obs.phi.size(), d_.rows());
    // rho: auto = mean(diag(Gamma(t))), the paper's choice (SPEC section 4).
    rho = options_.rho.is_auto ? obs.gamma.diagonal().mean() : options_.rho.value;
    gram.noalias() += rho * (d_.transpose() * d_);
    c.noalias() += rho * (d_.transpose() * obs.phi);
  }
  const Eigen::VectorXd s = SolveLassoGram(gram, c, options_.mu, options_.lasso).s;
  codes_[obs.task] = s;
  l_basis_.SetContribution(obs.task, s, obs.alpha, obs.gamma);
  l_ = l_basis_.Solve();
  if (use_descriptors_) {
    rhos_[obs.task] = rho;
    const Eigen::Index dm = obs.phi.size();
    d_basis_->SetContribution(obs.task, s, obs.phi, rho * Eigen::MatrixXd::Identity(dm, dm));
    d_ = d_basis_->Solve();
  }
}

Eigen::VectorXd LifelongDictionary::Policy(int task) const {
  const auto it = codes_.find(task);
  if (it == codes_.end()) return theta_init_;  // never presented
  return l_ * it->second;
}

std::optional<ZeroShotPolicy> LifelongDictionary::ZeroShot(const Eigen::VectorXd& phi) const {
  if (!use_descriptors_) return std::nullopt;
  TADELL_CHECK_EQ(phi.size(), d_.rows());
  // Alg. 2: s~ = argmin ||phi - D s||_2^2 + mu ||s||_1 (A = I).
  const Eigen::MatrixXd gram = d_.transpose() * d_;
  const Eigen::VectorXd c = d_.transpose() * phi;
  ZeroShotPolicy z;
  z.code = SolveLassoGram(gram, c, ZeroShotMu(), options_.lasso).s;
  z.theta = l_ * z.code;
  return z;
}

double LifelongDictionary::ZeroShotMu() const {
  if (!options_.zero_shot_mu.is_auto) return options_.zero_shot_mu.value;
  double sum = 0;
  for (const auto& [task, rho] : rhos_) sum += rho;
  return rhos_.empty() ? options_.mu : options_.mu / (sum / static_cast<double>(rhos_.size()));
}

std::optional<LearnedModel> LifelongDictionary::Model() const {
  LearnedModel m;
  m.l = l_;
  if (use_descriptors_) m.d = d_;
  m.codes = codes_;
  m.rhos = rhos_;
  m.mu = options_.mu;
  m.zero_shot_mu = use_descriptors_ ? ZeroShotMu() : 0.0;
  m.lambda = options_.lambda;
  return m;
}

}  // namespace tadell
