#include "learners/sinapov.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "core/check.h"
#include "core/finite.h"
#include "core/format.h"
#include "core/parallel.h"
#include "learners/method_options.h"

namespace tadell {

namespace {
// Ridge regression w = (X'X + ridge I)^-1 X'y.
Eigen::VectorXd FitRidge(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, double ridge) {
  Eigen::MatrixXd gram = x.transpose() * x;
  gram.diagonal().array() += ridge;
  return gram.ldlt().solve(x.transpose() * y);
}
}  // namespace

Sinapov::Sinapov(const LearnerContext& ctx, const SinapovOptions& options)
    : options_(options), ctx_(ctx), rng_(ctx.seed) {
  TADELL_CHECK_MSG(static_cast<bool>(ctx.transfer_probe), "sinapov needs a transfer probe");
}

void Sinapov::Observe(const Observation& obs) {
  RequireFiniteEntries(obs.alpha, "the observed alpha");
  RequireFiniteEntries(obs.phi, "the descriptor phi");
  alpha_[obs.task] = obs.alpha;  // the latest session's policy
  phi_[obs.task] = TaskFeatures(obs.phi);
}

Eigen::VectorXd Sinapov::TaskFeatures(const Eigen::VectorXd& phi) const {
  TADELL_CHECK_GE(phi.size(), ctx_.descriptor_constant_features);
  return phi.head(phi.size() - ctx_.descriptor_constant_features);
}

Eigen::VectorXd Sinapov::PairFeatures(const Eigen::VectorXd& phi_s, const Eigen::VectorXd& phi_t) {
  const Eigen::Index dm = phi_s.size();
  Eigen::VectorXd f(3 * dm + 1);
  f << phi_s, phi_t, (phi_s - phi_t).cwiseAbs(), 1.0;
  return f;
}

void Sinapov::Finish() {
  sources_.clear();
  for (const auto& [task, alpha] : alpha_) sources_.push_back(task);
  const int n = static_cast<int>(sources_.size());
  if (n < 2) return;
  const int it = options_.pg_iterations;
  // Scratch runs (one per target) and warm runs (one per ordered pair), each
  // in its own slot so the result does not depend on the thread count.
  scratch_.resize(n);
  transfer_ = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
  ParallelFor(static_cast<std::size_t>(n) * n, ctx_.threads, [&](std::size_t unit) {
    const int s = static_cast<int>(unit / n), t = static_cast<int>(unit % n);
    if (s == t) scratch_[t] = ctx_.transfer_probe(sources_[t], ctx_.theta_init, it);
  });
  ParallelFor(static_cast<std::size_t>(n) * n, ctx_.threads, [&](std::size_t unit) {
    const int s = static_cast<int>(unit / n), t = static_cast<int>(unit % n);
    if (s != t)
      transfer_(s, t) = ctx_.transfer_probe(sources_[t], alpha_.at(sources_[s]), it) - scratch_[t];
  });
  // Finite or flagged (core/finite.h); the diagonal is NaN by design (no
  // transfer of a task to itself: null in the report, docs/results.md).
  for (int t = 0; t < n; ++t)
    if (!std::isfinite(scratch_[t]))
      throw DivergenceError("the scratch reward of training task " + std::to_string(sources_[t]) +
                            " is " + FormatDouble(scratch_[t]));
  for (int s = 0; s < n; ++s) {
    for (int t = 0; t < n; ++t)
      if (s != t && !std::isfinite(transfer_(s, t)))
        throw DivergenceError("the transferability of training task " +
                              std::to_string(sources_[s]) + " to " + std::to_string(sources_[t]) +
                              " is " + FormatDouble(transfer_(s, t)));
  }
  // The regression, first without the held-out pairs (to report R^2 on them),
  // then on every pair (used for prediction).
  const int pairs = n * (n - 1);
  const Eigen::Index nf = PairFeatures(phi_.at(sources_[0]), phi_.at(sources_[0])).size();
  Eigen::MatrixXd x(pairs, nf);
  Eigen::VectorXd y(pairs);
  std::vector<bool> heldout(pairs);
  int row = 0;
  for (int s = 0; s < n; ++s)
    for (int t = 0; t < n; ++t) {
      if (s == t) continue;
      x.row(row) = PairFeatures(phi_.at(sources_[s]), phi_.at(sources_[t])).transpose();
      y[row] = transfer_(s, t);
      heldout[row] = rng_.Uniform() < options_.holdout_fraction;
      ++row;
    }
  heldout_pairs_ = static_cast<int>(std::count(heldout.begin(), heldout.end(), true));
  r2_heldout_ = std::numeric_limits<double>::quiet_NaN();
  if (heldout_pairs_ >= 2 && heldout_pairs_ < pairs) {
    Eigen::MatrixXd xf(pairs - heldout_pairs_, nf), xh(heldout_pairs_, nf);
    Eigen::VectorXd yf(pairs - heldout_pairs_), yh(heldout_pairs_);
    for (int i = 0, a = 0, b = 0; i < pairs; ++i) {
      if (heldout[i]) {
        xh.row(b) = x.row(i);
        yh[b++] = y[i];
      } else {
        xf.row(a) = x.row(i);
        yf[a++] = y[i];
      }
    }
    const Eigen::VectorXd w = FitRidge(xf, yf, options_.ridge);
    const double sse = (yh - xh * w).squaredNorm();
    const double sst = (yh.array() - yh.mean()).square().sum();
    r2_heldout_ = sst > 0 ? 1.0 - sse / sst : std::numeric_limits<double>::quiet_NaN();
  }
  weights_ = FitRidge(x, y, options_.ridge);
  RequireFiniteEntries(weights_, "the weights of the transferability regression",
                       " (sinapov.ridge = " + FormatDouble(options_.ridge) + ")");
}

Eigen::VectorXd Sinapov::Policy(int task) const {
  const auto it = alpha_.find(task);
  return it == alpha_.end() ? ctx_.theta_init : it->second;
}

std::optional<ZeroShotPolicy> Sinapov::ZeroShot(const Eigen::VectorXd& phi) const {
  if (sources_.empty()) return std::nullopt;
  if (weights_.size() == 0)
    return ZeroShotPolicy{Eigen::VectorXd(), alpha_.at(sources_[0]), sources_[0], {}};
  int best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  for (int s = 0; s < static_cast<int>(sources_.size()); ++s) {
    const double v = weights_.dot(PairFeatures(phi_.at(sources_[s]), TaskFeatures(phi)));
    if (v > best_value) {
      best_value = v;
      best = s;
    }
  }
  return ZeroShotPolicy{Eigen::VectorXd(), alpha_.at(sources_[best]), sources_[best], {}};
}

nlohmann::json Sinapov::Report() const {
  auto number = [](double v) -> nlohmann::json {
    if (!std::isfinite(v)) return nullptr;
    return v;
  };
  nlohmann::json matrix = nlohmann::json::array();
  for (Eigen::Index s = 0; s < transfer_.rows(); ++s) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index t = 0; t < transfer_.cols(); ++t) row.push_back(number(transfer_(s, t)));
    matrix.push_back(row);
  }
  nlohmann::json scratch = nlohmann::json::array(), weights = nlohmann::json::array();
  for (Eigen::Index i = 0; i < scratch_.size(); ++i) scratch.push_back(scratch_[i]);
  for (Eigen::Index i = 0; i < weights_.size(); ++i) weights.push_back(weights_[i]);
  return {{"sources", sources_},
          {"pg_iterations", options_.pg_iterations},
          {"scratch_reward", scratch},
          {"transferability", matrix},
          {"features", "[phi_s, phi_t, |phi_s - phi_t|, 1]"},
          {"weights", weights},
          {"ridge", options_.ridge},
          {"heldout_pairs", heldout_pairs_},
          {"r2_heldout", number(r2_heldout_)}};
}

void RegisterSinapov(MethodRegistry& registry) {
  MethodInfo info;
  info.make = [](const LearnerContext& c, const MethodOptions& o) -> std::unique_ptr<Learner> {
    return std::make_unique<Sinapov>(c, o.sinapov);
  };
  info.zero_shot = true;
  info.learning_curve = false;
  info.probes_tasks = true;
  info.uses_descriptors = true;
  info.options_section = "sinapov";
  registry.Add("sinapov",
               "Sinapov et al. 2015: learned transferability, warm start from the best source",
               info);
}

}  // namespace tadell
