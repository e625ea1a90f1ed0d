// Rollouts advances the episodes of a batch W at a time in lock step
// (domain_impl.h); every W must give the same bits as the one-episode loop
// (W = 1), with and without the score, from x0 + noise and from the whole
// box, with policies that never fail and ones that fail at different steps in
// different lanes. And an episode's numbers depend only on the batch stream
// and its index, not on the batch size. Every rollout kernel this CPU
// supports (core/kernel.h: sse2, avx2, avx512) gives the sse2 kernel's bits.
#include <cstdint>
#include <cstring>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/kernel.h"
#include "core/rng.h"
#include "domain_test_util.h"
#include "domains/domain.h"

namespace tadell {
namespace {

bool LockstepSameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  // memcmp of an empty matrix would pass its null data pointer.
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

::testing::AssertionResult LockstepSameBatch(const RolloutBatch& a, const RolloutBatch& b) {
  if (a.failures != b.failures)
    return ::testing::AssertionFailure() << "failures " << a.failures << " vs " << b.failures;
  if (!LockstepSameBits(a.psi, b.psi)) return ::testing::AssertionFailure() << "psi differs";
  if (!LockstepSameBits(a.disc_return, b.disc_return))
    return ::testing::AssertionFailure() << "disc_return differs";
  if (!LockstepSameBits(a.reward_sum, b.reward_sum))
    return ::testing::AssertionFailure() << "reward_sum differs";
  if (!LockstepSameBits(a.weighted_xx, b.weighted_xx))
    return ::testing::AssertionFailure() << "weighted_xx differs";
  return ::testing::AssertionSuccess();
}

Eigen::VectorXd LockstepRandomTheta(const DomainSpec& spec, double scale, Rng& rng) {
  Eigen::VectorXd theta(spec.policy_dim());
  for (int i = 0; i < theta.size(); ++i) theta[i] = scale * rng.Uniform(-1.0, 1.0);
  return theta;
}

// Test policy `policy` (0-4) for task t: the LQR gain (no failures), a mild
// random gain, a wild one, positive feedback on every coordinate (episodes
// fail, at different steps in different lanes), and gains so large that the
// states overflow to inf and NaN within an RK4 step.
Eigen::VectorXd LockstepPolicy(int policy, const Domain& domain, const Task& t, Rng& rng) {
  const DomainSpec& spec = domain.spec();
  if (policy == 0) return domain_test::LqrTheta(domain, t);
  if (policy == 1) return LockstepRandomTheta(spec, 0.5, rng);
  if (policy == 2) return LockstepRandomTheta(spec, 20.0, rng);
  if (policy == 3) return Eigen::VectorXd::Constant(spec.policy_dim(), 20.0);
  return Eigen::VectorXd::Constant(spec.policy_dim(), 1e300);
}

TEST(LockStepTest, EveryLaneWidthGivesTheSameBitsAsOneEpisodeAtATime) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    const DomainSpec& spec = domain.spec();
    Rng task_rng(101);
    long failures = 0, episodes_run = 0;
    for (int policy = 0; policy < 4; ++policy) {
      const Task t = SampleTask(spec, spec.start_box, task_rng);
      const Eigen::VectorXd theta = LockstepPolicy(policy, domain, t, task_rng);
      for (const bool score : {true, false})
        for (const bool whole_box : {false, true})
          for (const int episodes : {1, 3, 20, 21}) {
            SCOPED_TRACE(::testing::Message() << "policy " << policy << " score " << score
                                              << " box " << whole_box << " N " << episodes);
            RolloutOptions o;
            o.horizon = 60;
            o.sigma = 0.3;
            o.gamma = 0.97;
            o.accumulate_score = score;
            if (whole_box) o.start_box = spec.start_box;
            RolloutBatch one;
            Rng rng1(7 + episodes);
            domain.RolloutsInLockStep(t, theta, o, episodes, rng1, &one, 1);
            for (const int lanes : {2, 4, 8}) {
              SCOPED_TRACE(::testing::Message() << "lanes " << lanes);
              Rng rng(7 + episodes);
              RolloutBatch b;
              domain.RolloutsInLockStep(t, theta, o, episodes, rng, &b, lanes);
              EXPECT_TRUE(LockstepSameBatch(b, one));
              Rng after_one = rng1;  // both consumed the same one draw
              EXPECT_EQ(rng.NextU64(), after_one.NextU64());
            }
            Rng rng_default(7 + episodes);
            RolloutBatch d;
            domain.Rollouts(t, theta, o, episodes, rng_default, &d);
            EXPECT_TRUE(LockstepSameBatch(d, one));
            failures += one.failures;
            episodes_run += episodes;
          }
    }
    // Both branches of the masking were exercised.
    EXPECT_GT(failures, 0);
    EXPECT_LT(failures, episodes_run);
  }
}

TEST(LockStepTest, AnEpisodeDoesNotDependOnTheBatchSize) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    const DomainSpec& spec = domain.spec();
    Rng task_rng(103);
    const Task t = SampleTask(spec, spec.start_box, task_rng);
    const Eigen::VectorXd theta = LockstepRandomTheta(spec, 2.0, task_rng);
    RolloutOptions o;
    o.horizon = 80;
    RolloutBatch small, large;
    Rng a(11), b(11);
    domain.Rollouts(t, theta, o, 7, a, &small);
    domain.Rollouts(t, theta, o, 20, b, &large);
    for (int e = 0; e < 7; ++e) {
      EXPECT_EQ(small.reward_sum[e], large.reward_sum[e]) << e;
      EXPECT_EQ(small.disc_return[e], large.disc_return[e]) << e;
      EXPECT_TRUE(LockstepSameBits(small.psi.row(e), large.psi.row(e))) << e;
    }
    // The episodes are not copies of one another.
    EXPECT_NE(large.reward_sum[0], large.reward_sum[1]);
  }
}

// Each kernel this CPU runs against the sse2 one, bit for bit, on every domain: with and
// without the score and the x x' sums, from x0 + noise and from the whole box, batch sizes
// that fill no group of 4 or 8 and ones that do, policies that never fail, that fail at
// different steps in different lanes, and one so wild that the states overflow to inf and NaN
// within an RK4 step (cart-pole's sin and cos then take libm in those lanes, core/vmath.h).
TEST(KernelTest, EveryKernelThisCpuRunsGivesTheSse2Bits) {
  int kernels_run = 0;
  for (const Kernel kernel : kKernels) {
    if (kernel == Kernel::kSse2 || !CpuSupports(kernel)) continue;
    ++kernels_run;
    SCOPED_TRACE(KernelName(kernel));
    for (const auto& entry : Domains().entries()) {
      SCOPED_TRACE(entry.name);
      const Domain& domain = *entry.value;
      const DomainSpec& spec = domain.spec();
      Rng task_rng(109);
      long failures = 0, episodes_run = 0;
      for (int policy = 0; policy < 5; ++policy) {
        const Task t = SampleTask(spec, spec.start_box, task_rng);
        const Eigen::VectorXd theta = LockstepPolicy(policy, domain, t, task_rng);
        for (const int sums : {0, 1, 2})  // rewards only; with psi; with psi and x x'
          for (const bool whole_box : {false, true})
            for (const int episodes : {1, 5, 8, 20, 21}) {
              SCOPED_TRACE(::testing::Message() << "policy " << policy << " sums " << sums
                                                << " box " << whole_box << " N " << episodes);
              RolloutOptions o;
              o.horizon = 50;
              o.sigma = 0.3;
              o.gamma = 0.97;
              o.accumulate_score = sums > 0;
              o.accumulate_xx = sums > 1;
              if (whole_box) o.start_box = spec.start_box;
              Rng rng_sse2(17 + episodes), rng(17 + episodes);
              RolloutBatch sse2, b;
              domain.RolloutsOnKernel(t, theta, o, episodes, rng_sse2, &sse2, Kernel::kSse2);
              domain.RolloutsOnKernel(t, theta, o, episodes, rng, &b, kernel);
              EXPECT_TRUE(LockstepSameBatch(b, sse2));
              EXPECT_EQ(rng.NextU64(), rng_sse2.NextU64());
              failures += sse2.failures;
              episodes_run += episodes;
            }
      }
      EXPECT_GT(failures, 0);
      EXPECT_LT(failures, episodes_run);
    }
  }
  if (kernels_run == 0) GTEST_SKIP() << "this CPU runs the sse2 kernel only";
}

// The reference of the test above gives the one-episode loop's bits itself.
TEST(KernelTest, TheSse2KernelGivesTheOneEpisodeBits) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    Rng task_rng(113);
    const Task t = SampleTask(domain.spec(), domain.spec().start_box, task_rng);
    const Eigen::VectorXd theta = LockstepRandomTheta(domain.spec(), 3.0, task_rng);
    RolloutOptions o;
    RolloutBatch one, sse2;
    Rng a(19), b(19);
    domain.RolloutsInLockStep(t, theta, o, 13, a, &one, 1);
    domain.RolloutsOnKernel(t, theta, o, 13, b, &sse2, Kernel::kSse2);
    EXPECT_TRUE(LockstepSameBatch(sse2, one));
  }
}

// Without the x x' sums (a policy-gradient step) everything else is the same.
TEST(LockStepTest, SkippingTheXxSumsChangesNothingElse) {
  for (const auto& entry : Domains().entries()) {
    SCOPED_TRACE(entry.name);
    const Domain& domain = *entry.value;
    Rng task_rng(107);
    const Task t = SampleTask(domain.spec(), domain.spec().start_box, task_rng);
    const Eigen::VectorXd theta = LockstepRandomTheta(domain.spec(), 3.0, task_rng);
    RolloutOptions o;
    RolloutBatch with, without;
    Rng a(13), b(13);
    domain.Rollouts(t, theta, o, 9, a, &with);
    o.accumulate_xx = false;
    domain.Rollouts(t, theta, o, 9, b, &without);
    EXPECT_TRUE(LockstepSameBits(with.psi, without.psi));
    EXPECT_TRUE(LockstepSameBits(with.reward_sum, without.reward_sum));
    EXPECT_TRUE(LockstepSameBits(with.disc_return, without.disc_return));
    EXPECT_EQ(with.failures, without.failures);
    EXPECT_GT(with.weighted_xx.norm(), 0.0);
    EXPECT_EQ(without.weighted_xx.norm(), 0.0);
  }
}

}  // namespace
}  // namespace tadell
