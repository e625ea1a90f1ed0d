// The online coupled-dictionary learners of docs/method.md, sections 4.3-4.4: PG-ELLA (Bou
// Ammar et al. 2014, Eqs. 2-5) and TaDeLL (Alg. 1), which is PG-ELLA with the
// descriptor basis D coupled to L through the shared codes.
//
// On each presentation of task t with alpha(t), Gamma(t) (and phi(m(t))):
//   s(t) <- LASSO(beta = alpha, K = L, A = Gamma)                    PG-ELLA
//   s(t) <- LASSO(beta = [alpha; phi], K = [L; D],
//                 A = blockdiag(Gamma, rho I))                         TaDeLL
//   L <- online basis update from (s, alpha, Gamma)       (basis.h, Eqs. 3-5)
//   D <- online basis update from (s, phi, rho I)                      TaDeLL
// and theta(t) = L s(t) for every seen task. Zero-shot (Alg. 2):
//   s~ = argmin ||phi - D s||^2 + mu ||s||_1,  theta~ = L s~.
#pragma once

#include <map>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "config/schema.h"
#include "core/rng.h"
#include "learners/learner.h"
#include "learners/zero_shot_guard.h"
#include "sparse/basis.h"
#include "sparse/lasso.h"

namespace tadell {

struct DictionaryOptions {
  int k = 4;                // number of basis columns (latent components)
  double mu = 1.0;          // LASSO weight of ||s||_1
  double lambda = 1e-3;     // ridge on the bases (Eq. 5)
  double init_scale = 1.0;  // L (and D) start N(0, init_scale^2); zero columns are redrawn so
  config::AutoNumber rho;   // TaDeLL's descriptor weight: auto = mean(diag(Gamma(t)))
  // A multiplier on rho(t), auto or fixed: rho(t) = rho_scale * (mean(diag(Gamma(t))) or rho).
  // The descriptor block's weight against the policy block (docs/method.md, section 8);
  // 1 = the paper's weight. Up to the ridge lambda on D (and D's random
  // start), the same as scaling phi by sqrt(rho_scale).
  double rho_scale = 1.0;
  // TaDeLL's mu in the zero-shot LASSO (Alg. 2). auto = mu / mean_t rho(t):
  // the training objective divided by rho is ||phi - D s||^2 + (mu/rho)||s||_1
  // plus the policy term, so this keeps the trade-off the codes were learned
  // with. A number fixes it (mu itself is the paper's literal Alg. 2).
  config::AutoNumber zero_shot_mu;
  // TaDeLL's and TaDeMTL's model-free guard on the zero-shot code
  // (zero_shot_guard.h); none = the paper's Alg. 2.
  ZeroShotGuard zero_shot_guard = ZeroShotGuard::kNone;
  LassoOptions lasso;

  template <class V>
  void Visit(V& v, bool with_rho) {
    v("k", k, "basis size (latent components)", config::AtLeast(1));
    v("mu", mu, "sparsity weight mu of ||s||_1 (our scaling: docs/lasso.md)",
      config::NonNegative());
    v("lambda", lambda, "ridge lambda on the bases", config::Positive());
    v("init_scale", init_scale, "std of the random initial bases", config::Positive());
    if (with_rho) {
      v("rho", rho, "descriptor weight: auto = mean(diag(Gamma(t))), or a number",
        config::Positive());
      v("rho_scale", rho_scale, "multiplier on rho(t), auto or fixed: rho(t) = rho_scale * rho",
        config::Positive());
      v("zero_shot_mu", zero_shot_mu,
        "mu of the zero-shot LASSO: auto = mu / mean(rho(t)), or a number", config::NonNegative());
      v("zero_shot_guard", zero_shot_guard,
        "keep the zero-shot code in the training codes' box: none (Alg. 2), clip, or shrink "
        "toward the nearest training code",
        config::Choice{});
    }
    v("lasso", lasso, "sparse-coding solver");
  }
};

// The basis size limit: k <= kMaxBasisPerPolicyDim * d (d = ds * da, the
// policy dimension). One update costs O(k^2 d^3) time and O(k^2 d^2) memory
// (sparse/basis.h): k = 300 on sm (d = 2) took 110 s and k = 2^31 - 1 ran out
// of memory. k > d is allowed up to the limit (an overcomplete
// basis, which sparse codes can use) but warned about.
inline constexpr int kMaxBasisPerPolicyDim = 4;

// "" when `key` = k is within the limit for policy dimension d, else the
// error naming the key, e.g. "tadell.k = 300 exceeds the limit 4 d = 8 for
// the policy dimension d = 2 of domain sm" (`domain` may be empty).
std::string BasisSizeError(const std::string& key, int k, int d, const std::string& domain);
// "" when k <= d, else the warning that the basis is overcomplete.
std::string BasisSizeWarning(const std::string& key, int k, int d, const std::string& domain);

// max |m_ij| (0 for an empty m), NaN when an entry is NaN.
double LargestMagnitude(const Eigen::Ref<const Eigen::MatrixXd>& m);
// " (|alpha| up to A, |Gamma| up to G)": the scale of an observation, which
// says which input grew (a huge learning rate shows in alpha, a tiny sigma
// in Gamma).
std::string ObservationScale(const Eigen::VectorXd& alpha, const Eigen::MatrixXd& gamma);

// Pieces shared by the online (this file) and batch (batch_dictionary.h) learners.
// A basis with entries N(0, scale^2).
Eigen::MatrixXd RandomBasis(int rows, int k, double scale, Rng& rng);
// The code of one task: LASSO with G = L' Gamma L (+ rho D'D) and
// c = L' Gamma alpha (+ rho D' phi); `d` empty for PG-ELLA / GO-MTL.
Eigen::VectorXd CodeTask(const Eigen::MatrixXd& l, const Eigen::MatrixXd& d,
                         const Eigen::VectorXd& alpha, const Eigen::MatrixXd& gamma,
                         const Eigen::VectorXd& phi, double rho, const DictionaryOptions& options);
// rho(t) = rho_scale * (auto: mean(diag(Gamma(t))), the paper's choice; or
// the fixed value).
double Rho(const DictionaryOptions& options, const Eigen::MatrixXd& gamma);
// mu of the zero-shot LASSO: auto = mu / mean rho(t) over `rhos`.
double ZeroShotMu(const DictionaryOptions& options, const std::map<int, double>& rhos);
// Alg. 2: s~ = argmin ||phi - D s||^2 + mu0 ||s||_1, theta~ = L s~; with a
// guard, s~ is first kept in the box of `train_codes` (zero_shot_guard.h).
ZeroShotPolicy ZeroShotFromBases(const Eigen::MatrixXd& l, const Eigen::MatrixXd& d,
                                 const Eigen::VectorXd& phi, double mu0, const LassoOptions& lasso,
                                 ZeroShotGuard guard = ZeroShotGuard::kNone,
                                 const std::map<int, Eigen::VectorXd>* train_codes = nullptr);

// Finite or flagged: Observe throws DivergenceError (core/finite.h) when the
// observation (alpha, Gamma, phi), the code, rho or a basis is non-finite;
// Policy and ZeroShot when the policy is.
class LifelongDictionary : public Learner {
 public:
  LifelongDictionary(const LearnerContext& ctx, const DictionaryOptions& options,
                     bool use_descriptors);

  void Observe(const Observation& obs) override;
  Eigen::VectorXd Policy(int task) const override;
  std::optional<ZeroShotPolicy> ZeroShot(const Eigen::VectorXd& phi) const override;
  std::optional<LearnedModel> Model() const override;

  const Eigen::MatrixXd& L() const { return l_; }
  const Eigen::MatrixXd& D() const { return d_; }

 private:
  void RedrawZeroColumns();

  DictionaryOptions options_;
  bool use_descriptors_;
  Eigen::VectorXd theta_init_;
  Rng rng_;
  Eigen::MatrixXd l_;  // d x k
  Eigen::MatrixXd d_;  // dm x k (TaDeLL only)
  OnlineBasis l_basis_;
  std::optional<OnlineBasis> d_basis_;
  std::map<int, Eigen::VectorXd> codes_;
  std::map<int, double> rhos_;
};

}  // namespace tadell
