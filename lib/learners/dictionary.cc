#include "learners/dictionary.h"

#include <cmath>

#include "core/check.h"
#include "core/finite.h"
#include "core/format.h"

namespace tadell {

namespace {
std::string BasisKey(const std::string& key, int k) { return key + " = " + std::to_string(k); }
// "d = 2 of domain sm", or "d = 2" without a domain name.
std::string PolicyDim(int d, const std::string& domain) {
  return "d = " + std::to_string(d) + (domain.empty() ? "" : " of domain " + domain);
}
}  // namespace

std::string BasisSizeError(const std::string& key, int k, int d, const std::string& domain) {
  const long long limit = static_cast<long long>(kMaxBasisPerPolicyDim) * d;
  if (k <= limit) return "";
  return BasisKey(key, k) + " exceeds the limit " + std::to_string(kMaxBasisPerPolicyDim) +
         " d = " + std::to_string(limit) + " for the policy dimension " + PolicyDim(d, domain) +
         " (a basis update costs O(k^2 d^3) time and O(k^2 d^2) memory)";
}

std::string BasisSizeWarning(const std::string& key, int k, int d, const std::string& domain) {
  if (k <= d) return "";
  return BasisKey(key, k) + " is above the policy dimension " + PolicyDim(d, domain) +
         ": the basis is overcomplete (allowed up to " + std::to_string(kMaxBasisPerPolicyDim) +
         " d = " + std::to_string(static_cast<long long>(kMaxBasisPerPolicyDim) * d) + ")";
}

double LargestMagnitude(const Eigen::Ref<const Eigen::MatrixXd>& m) {
  double largest = 0;
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (std::isnan(m(i, j))) return m(i, j);
      largest = std::max(largest, std::abs(m(i, j)));
    }
  return largest;
}

std::string ObservationScale(const Eigen::VectorXd& alpha, const Eigen::MatrixXd& gamma) {
  return " (|alpha| up to " + FormatDouble(LargestMagnitude(alpha)) + ", |Gamma| up to " +
         FormatDouble(LargestMagnitude(gamma)) + ")";
}

Eigen::MatrixXd RandomBasis(int rows, int k, double scale, Rng& rng) {
  Eigen::MatrixXd m(rows, k);
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = scale * rng.Normal();
  return m;
}

Eigen::VectorXd CodeTask(const Eigen::MatrixXd& l, const Eigen::MatrixXd& d,
                         const Eigen::VectorXd& alpha, const Eigen::MatrixXd& gamma,
                         const Eigen::VectorXd& phi, double rho, const DictionaryOptions& options) {
  TADELL_CHECK_EQ(alpha.size(), l.rows());
  // Gram matrix and linear term of the LASSO (lasso.h): G = K'AK, c = K'A beta.
  Eigen::MatrixXd gram = l.transpose() * gamma * l;
  Eigen::VectorXd c = l.transpose() * (gamma * alpha);
  if (d.size() > 0) {
    TADELL_CHECK_EQ(phi.size(), d.rows());
    gram.noalias() += rho * (d.transpose() * d);
    c.noalias() += rho * (d.transpose() * phi);
  }
  // Coordinate descent would turn a nan of c into a zero code (its soft
  // threshold of nan is 0): a silent wrong answer, so refuse it here.
  if (!gram.allFinite() || !c.allFinite())
    throw DivergenceError(std::string(gram.allFinite() ? "the linear term L' Gamma alpha"
                                                       : "the Gram matrix L' Gamma L") +
                          " of the code's LASSO is non-finite" + ObservationScale(alpha, gamma));
  return SolveLassoGram(gram, c, options.mu, options.lasso).s;
}

double Rho(const DictionaryOptions& options, const Eigen::MatrixXd& gamma) {
  // rho_scale = 1 leaves rho bit for bit (x * 1.0 == x).
  return options.rho_scale * (options.rho.is_auto ? gamma.diagonal().mean() : options.rho.value);
}

double ZeroShotMu(const DictionaryOptions& options, const std::map<int, double>& rhos) {
  if (!options.zero_shot_mu.is_auto) return options.zero_shot_mu.value;
  if (rhos.empty()) return options.mu;
  double sum = 0;
  for (const auto& [task, rho] : rhos) sum += rho;
  return options.mu / (sum / static_cast<double>(rhos.size()));
}

ZeroShotPolicy ZeroShotFromBases(const Eigen::MatrixXd& l, const Eigen::MatrixXd& d,
                                 const Eigen::VectorXd& phi, double mu0, const LassoOptions& lasso,
                                 ZeroShotGuard guard,
                                 const std::map<int, Eigen::VectorXd>* train_codes) {
  TADELL_CHECK_EQ(phi.size(), d.rows());
  RequireFiniteEntries(phi, "the descriptor phi");
  if (!std::isfinite(mu0)) throw DivergenceError("the zero-shot mu is " + FormatDouble(mu0));
  ZeroShotPolicy z;
  z.code = SolveLassoGram(d.transpose() * d, d.transpose() * phi, mu0, lasso).s;
  RequireFiniteEntries(z.code, "the zero-shot code s");
  if (train_codes && guard != ZeroShotGuard::kNone) {
    z.unguarded_code = z.code;
    z.code = GuardZeroShotCode(z.code, *train_codes, guard);
  }
  z.theta = l * z.code;
  RequireFiniteEntries(z.theta, "the zero-shot policy L s");
  return z;
}

LifelongDictionary::LifelongDictionary(const LearnerContext& ctx, const DictionaryOptions& options,
                                       bool use_descriptors)
    : options_(options),
      use_descriptors_(use_descriptors),
      theta_init_(ctx.theta_init),
      rng_(ctx.seed),
      l_basis_(ctx.policy_dim, options.k, options.lambda) {
  TADELL_CHECK_GT(ctx.policy_dim, 0);
  l_ = RandomBasis(ctx.policy_dim, options.k, options.init_scale, rng_);
  if (use_descriptors_) {
    TADELL_CHECK_GT(ctx.descriptor_dim, 0);
    d_ = RandomBasis(ctx.descriptor_dim, options.k, options.init_scale, rng_);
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
  // The observation's scale is only worked out for the message.
  const auto require = [&obs](const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what) {
    if (!m.allFinite())
      throw DivergenceError(std::string(what) + " is non-finite" +
                            ObservationScale(obs.alpha, obs.gamma));
  };
  require(obs.alpha, "the observed alpha");
  require(obs.gamma, "the observed Gamma");
  if (use_descriptors_) require(obs.phi, "the descriptor phi");
  RedrawZeroColumns();
  const double rho = use_descriptors_ ? Rho(options_, obs.gamma) : 0.0;
  if (!std::isfinite(rho))
    throw DivergenceError("rho is " + FormatDouble(rho) + ObservationScale(obs.alpha, obs.gamma));
  const Eigen::VectorXd s = CodeTask(l_, d_, obs.alpha, obs.gamma, obs.phi, rho, options_);
  require(s, "the code s");
  codes_[obs.task] = s;
  l_basis_.SetContribution(obs.task, s, obs.alpha, obs.gamma);
  l_ = l_basis_.Solve();
  require(l_, "the basis L after the update");
  if (use_descriptors_) {
    rhos_[obs.task] = rho;
    const Eigen::Index dm = obs.phi.size();
    d_basis_->SetContribution(obs.task, s, obs.phi, rho * Eigen::MatrixXd::Identity(dm, dm));
    d_ = d_basis_->Solve();
    require(d_, "the basis D after the update");
  }
}

Eigen::VectorXd LifelongDictionary::Policy(int task) const {
  const auto it = codes_.find(task);
  if (it == codes_.end()) return theta_init_;  // never presented
  Eigen::VectorXd theta = l_ * it->second;
  RequireFiniteEntries(theta, "the policy L s of training task " + std::to_string(task));
  return theta;
}

std::optional<ZeroShotPolicy> LifelongDictionary::ZeroShot(const Eigen::VectorXd& phi) const {
  if (!use_descriptors_) return std::nullopt;
  return ZeroShotFromBases(l_, d_, phi, ZeroShotMu(options_, rhos_), options_.lasso,
                           options_.zero_shot_guard, &codes_);
}

std::optional<LearnedModel> LifelongDictionary::Model() const {
  LearnedModel m;
  m.l = l_;
  if (use_descriptors_) {
    m.d = d_;
    m.rho_auto = options_.rho.is_auto;
    m.rho_scale = options_.rho_scale;
    m.zero_shot_guard = options_.zero_shot_guard;
  }
  m.codes = codes_;
  m.rhos = rhos_;
  m.mu = options_.mu;
  m.zero_shot_mu = use_descriptors_ ? ZeroShotMu(options_, rhos_) : 0.0;
  m.lambda = options_.lambda;
  return m;
}

}  // namespace tadell
