// Sinapov et al. (docs/method.md, section 4.6) with a synthetic probe whose
// transferability is a known linear function of the pair features: the
// regression must recover it and the source selection must follow it.
#include "learners/sinapov.h"

#include <atomic>
#include <memory>

#include <gtest/gtest.h>

#include "core/rng.h"

namespace tadell {
namespace {

TEST(Sinapov, RecoversALinearTransferabilityAndPicksTheBestSource) {
  const int d = 2, dm = 2, n = 8;
  // Policies encode their task's descriptor: alpha = [phi_0, phi_1].
  // Probe: reward(target, theta) = -||theta - phi_target||_1 (best at the
  // target's own policy); scratch (theta = 0) is -||phi_target||_1.
  std::vector<Eigen::VectorXd> phis;
  Rng rng(1);
  for (int t = 0; t < n; ++t) phis.push_back(Eigen::Vector2d(rng.Uniform(), rng.Uniform()));
  int calls = 0;
  LearnerContext ctx;
  ctx.policy_dim = d;
  ctx.descriptor_dim = dm;
  ctx.theta_init = Eigen::VectorXd::Zero(d);
  ctx.seed = 5;
  ctx.threads = 2;
  std::atomic<int> atomic_calls{0};
  ctx.transfer_probe = [&](int target, const Eigen::VectorXd& theta, int iterations) {
    EXPECT_EQ(iterations, 10);
    ++atomic_calls;
    return -(theta - phis[target]).lpNorm<1>();
  };
  SinapovOptions o;
  o.ridge = 1e-9;
  Sinapov learner(ctx, o);
  for (int t = 0; t < n; ++t)
    learner.Observe({t, phis[t], Eigen::MatrixXd::Identity(d, d), phis[t]});
  learner.Finish();
  calls = atomic_calls;
  EXPECT_EQ(calls, n * n) << "one scratch run per target and one warm run per ordered pair";
  const nlohmann::json report = learner.Report();
  // transfer(s, t) = ||phi_t||_1 - ||phi_s - phi_t||_1, and phi >= 0, so
  // it is exactly linear in [phi_s, phi_t, |phi_s - phi_t|, 1] with
  // weights (0, 0, 1, 1, -1, -1, 0): held-out R^2 is 1.
  EXPECT_NEAR(report["r2_heldout"].get<double>(), 1.0, 1e-6);
  const std::vector<double> w = report["weights"];
  const std::vector<double> expected = {0, 0, 1, 1, -1, -1, 0};
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(w[i], expected[i], 1e-5) << i;
  EXPECT_EQ(report["transferability"][3][3], nullptr);
  // A new task picks the source nearest to it in L1, i.e. the best transfer.
  const Eigen::Vector2d phi_new(phis[4][0] + 0.01, phis[4][1] - 0.01);
  const ZeroShotPolicy z = *learner.ZeroShot(phi_new);
  int nearest = 0;
  for (int s = 1; s < n; ++s)
    if ((phis[s] - phi_new).lpNorm<1>() < (phis[nearest] - phi_new).lpNorm<1>()) nearest = s;
  EXPECT_EQ(z.source, nearest);
  EXPECT_EQ(z.theta, phis[nearest]);
}

// descriptor.constant: Sinapov's regression has its own intercept, so it
// drops the constant feature (LearnerContext::descriptor_constant_features)
// and its report and choices are those without it, bit for bit.
TEST(Sinapov, IgnoresTheConstantDescriptorFeature) {
  const int d = 2, n = 6;
  Rng rng(2);
  std::vector<Eigen::VectorXd> phis, with_constant;
  for (int t = 0; t < n; ++t) {
    phis.push_back(Eigen::Vector2d(rng.Uniform(), rng.Uniform()));
    with_constant.push_back(Eigen::Vector3d(phis.back()[0], phis.back()[1], 30.0));
  }
  const auto run = [&](const std::vector<Eigen::VectorXd>& phi, int constant_features) {
    LearnerContext ctx;
    ctx.policy_dim = d;
    ctx.descriptor_dim = static_cast<int>(phi[0].size());
    ctx.descriptor_constant_features = constant_features;
    ctx.theta_init = Eigen::VectorXd::Zero(d);
    ctx.seed = 6;
    ctx.transfer_probe = [&](int target, const Eigen::VectorXd& theta, int) {
      return -(theta - phis[target]).squaredNorm();
    };
    auto learner = std::make_unique<Sinapov>(ctx, SinapovOptions{});
    for (int t = 0; t < n; ++t)
      learner->Observe({t, phis[t], Eigen::MatrixXd::Identity(d, d), phi[t]});
    learner->Finish();
    return learner;
  };
  const auto plain = run(phis, 0);
  const auto constant = run(with_constant, 1);
  EXPECT_EQ(plain->Report().dump(), constant->Report().dump());
  for (double x : {0.1, 0.5, 0.9}) {
    const Eigen::Vector2d phi(x, 1 - x);
    EXPECT_EQ(plain->ZeroShot(phi)->source,
              constant->ZeroShot(Eigen::Vector3d(x, 1 - x, 30.0))->source);
  }
}

}  // namespace
}  // namespace tadell
