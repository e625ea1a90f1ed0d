#include "learners/descriptor_ridge.h"

#include <Eigen/Cholesky>

#include "core/check.h"
#include "core/finite.h"
#include "core/format.h"
#include "learners/method_options.h"

namespace tadell {

namespace {

Eigen::VectorXd WithIntercept(const Eigen::VectorXd& phi) {
  Eigen::VectorXd x(phi.size() + 1);
  x << phi, 1.0;
  return x;
}

// Solves the symmetric positive (semi)definite system a z = b; a singular
// system (its LDLT not positive, or the solution not solving it) is the
// caller's input error.
Eigen::MatrixXd SolveNormalEquations(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                     double ridge) {
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(a);
  const double scale = a.diagonal().cwiseAbs().maxCoeff();
  const double pivot = ldlt.vectorD().minCoeff();
  if ((ldlt.info() != Eigen::Success || !(pivot > 1e-13 * scale)) && ridge > 0)
    // The unpenalised intercept's pivot is lost against a huge ridge.
    throw InputError("descriptor_ridge: the normal equations are numerically singular: "
                     "descriptor_ridge.ridge = " + FormatDouble(ridge) +
                     " swamps the data (largest diagonal entry " + FormatDouble(scale) +
                     ", smallest pivot " + FormatDouble(pivot) + "); lower descriptor_ridge.ridge");
  if (ldlt.info() != Eigen::Success || !(pivot > 1e-13 * scale))
    throw InputError("descriptor_ridge: the normal equations are singular (descriptor_ridge.ridge = " +
                     FormatDouble(ridge) +
                     "): with ridge 0 it needs more training tasks than descriptor features and "
                     "descriptors that vary; set a positive ridge");
  return ldlt.solve(b);
}

}  // namespace

Eigen::MatrixXd FitDescriptorRidge(const std::vector<Eigen::VectorXd>& phis,
                                   const std::vector<Eigen::VectorXd>& alphas,
                                   const std::vector<Eigen::MatrixXd>* gammas, double ridge) {
  TADELL_CHECK_EQ(phis.size(), alphas.size());
  TADELL_CHECK(!phis.empty());
  if (gammas) TADELL_CHECK_EQ(gammas->size(), alphas.size());
  const Eigen::Index p1 = phis.front().size() + 1, d = alphas.front().size();
  const double inv_t = 1.0 / static_cast<double>(phis.size());
  for (std::size_t t = 0; t < phis.size(); ++t) {
    RequireFiniteEntries(phis[t], "the descriptor phi");
    RequireFiniteEntries(alphas[t], "the observed alpha");
    if (gammas) RequireFiniteEntries((*gammas)[t], "the observed Gamma");
  }
  // P = diag(1, ..., 1, 0): the intercept column is not penalised.
  Eigen::VectorXd penalty = Eigen::VectorXd::Constant(p1, ridge);
  penalty[p1 - 1] = 0.0;
  Eigen::MatrixXd w(d, p1);
  if (!gammas) {
    Eigen::MatrixXd xtx = Eigen::MatrixXd::Zero(p1, p1), xty = Eigen::MatrixXd::Zero(p1, d);
    for (std::size_t t = 0; t < phis.size(); ++t) {
      const Eigen::VectorXd x = WithIntercept(phis[t]);
      xtx.noalias() += inv_t * (x * x.transpose());
      xty.noalias() += inv_t * (x * alphas[t].transpose());
    }
    xtx.diagonal() += penalty;
    w = SolveNormalEquations(xtx, xty, ridge).transpose();
  } else {
    // vec(W) stacks W's columns: block (i, j) of the system is x_i x_j A_t.
    const Eigen::Index n = d * p1;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (std::size_t t = 0; t < phis.size(); ++t) {
      const Eigen::VectorXd x = WithIntercept(phis[t]);
      const Eigen::MatrixXd& g = (*gammas)[t];
      TADELL_CHECK_EQ(g.rows(), d);
      const Eigen::VectorXd ga = g * alphas[t];
      for (Eigen::Index i = 0; i < p1; ++i) {
        for (Eigen::Index j = 0; j < p1; ++j) a.block(i * d, j * d, d, d) += inv_t * x[i] * x[j] * g;
        b.segment(i * d, d) += inv_t * x[i] * ga;
      }
    }
    for (Eigen::Index i = 0; i < p1; ++i) a.block(i * d, i * d, d, d).diagonal().array() += penalty[i];
    const Eigen::VectorXd vec_w = SolveNormalEquations(a, b, ridge);
    w = Eigen::Map<const Eigen::MatrixXd>(vec_w.data(), d, p1);
  }
  RequireFiniteEntries(w, "the descriptor regression W",
                       " (descriptor_ridge.ridge = " + FormatDouble(ridge) + ")");
  return w;
}

Eigen::VectorXd DescriptorRidgePolicy(const Eigen::MatrixXd& w, const Eigen::VectorXd& phi) {
  TADELL_CHECK_EQ(phi.size() + 1, w.cols());
  return w * WithIntercept(phi);
}

DescriptorRidge::DescriptorRidge(const LearnerContext& ctx, const DescriptorRidgeOptions& options)
    : options_(options),
      theta_init_(ctx.theta_init),
      constant_features_(ctx.descriptor_constant_features) {}

Eigen::VectorXd DescriptorRidge::TaskFeatures(const Eigen::VectorXd& phi) const {
  TADELL_CHECK_GE(phi.size(), constant_features_);
  return phi.head(phi.size() - constant_features_);
}

void DescriptorRidge::Observe(const Observation& obs) {
  RequireFiniteEntries(obs.alpha, "the observed alpha");
  RequireFiniteEntries(obs.gamma, "the observed Gamma");
  RequireFiniteEntries(obs.phi, "the descriptor phi");
  tasks_[obs.task] = {obs.alpha, TaskFeatures(obs.phi), obs.gamma};  // the latest session's
}

void DescriptorRidge::Finish() {
  if (tasks_.empty()) return;
  std::vector<Eigen::VectorXd> phis, alphas;
  std::vector<Eigen::MatrixXd> gammas;
  for (const auto& [task, data] : tasks_) {
    phis.push_back(data.features);
    alphas.push_back(data.alpha);
    gammas.push_back(data.gamma);
  }
  w_ = FitDescriptorRidge(phis, alphas, options_.gamma_weighted ? &gammas : nullptr,
                          options_.ridge);
}

Eigen::VectorXd DescriptorRidge::Policy(int task) const {
  const auto it = tasks_.find(task);
  if (it == tasks_.end() || w_.size() == 0) return theta_init_;
  return DescriptorRidgePolicy(w_, it->second.features);
}

std::optional<ZeroShotPolicy> DescriptorRidge::ZeroShot(const Eigen::VectorXd& phi) const {
  if (w_.size() == 0) return std::nullopt;
  RequireFiniteEntries(phi, "the descriptor phi");
  ZeroShotPolicy z;
  z.theta = DescriptorRidgePolicy(w_, TaskFeatures(phi));
  RequireFiniteEntries(z.theta, "the zero-shot policy W [phi; 1]");
  return z;
}

namespace {
nlohmann::json VectorJson(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}
nlohmann::json MatrixJson(const Eigen::MatrixXd& m) {  // a list of rows
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(VectorJson(m.row(i).transpose()));
  return a;
}
}  // namespace

nlohmann::json DescriptorRidge::Report() const {
  nlohmann::json train = nlohmann::json::array();
  for (const auto& [task, data] : tasks_)
    train.push_back({{"task", task},
                     {"alpha", VectorJson(data.alpha)},
                     {"gamma", MatrixJson(data.gamma)},
                     {"features", VectorJson(data.features)}});
  return {{"ridge", options_.ridge},
          {"gamma_weighted", options_.gamma_weighted},
          {"regressors", "[phi without its constant feature, 1]"},
          {"descriptor_constant_features", constant_features_},
          {"W", MatrixJson(w_)},
          {"train", train}};
}

void RegisterDescriptorRidge(MethodRegistry& registry) {
  MethodInfo info;
  info.make = [](const LearnerContext& c, const MethodOptions& o) -> std::unique_ptr<Learner> {
    return std::make_unique<DescriptorRidge>(c, o.descriptor_ridge);
  };
  info.zero_shot = true;
  info.learning_curve = false;  // a map from descriptors, not a learner of the training tasks
  info.uses_descriptors = true;
  info.options_section = "descriptor_ridge";
  registry.Add("descriptor_ridge",
               "ridge regression from [phi; 1] to the training tasks' alpha(t): theta = W [phi; 1]",
               info);
}

}  // namespace tadell
