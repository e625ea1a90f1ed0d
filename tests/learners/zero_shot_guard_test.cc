// The zero-shot guard (zero_shot_guard.h): its invariant, the code inside the
// box of the training codes, for clip and shrink on random codes; a code
// already inside is left unchanged; shrink stays on the segment to the
// nearest training code.
#include "learners/zero_shot_guard.h"

#include <gtest/gtest.h>

#include "core/rng.h"
#include "learners/dictionary.h"

namespace tadell {
namespace {

std::map<int, Eigen::VectorXd> RandomCodes(int n, int k, Rng& rng) {
  std::map<int, Eigen::VectorXd> codes;
  for (int t = 0; t < n; ++t) {
    Eigen::VectorXd s(k);
    for (int j = 0; j < k; ++j) s[j] = rng.Normal();
    codes[t] = s;
  }
  return codes;
}

TEST(ZeroShotGuard, GuardedCodesLieInTheTrainingBox) {
  Rng rng(3);
  const int k = 4;
  const auto codes = RandomCodes(6, k, rng);
  Eigen::VectorXd lo = codes.at(0), hi = lo;
  for (const auto& [t, s] : codes) {
    lo = lo.cwiseMin(s);
    hi = hi.cwiseMax(s);
  }
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd s(k);
    for (int j = 0; j < k; ++j) s[j] = 4 * rng.Normal();
    for (ZeroShotGuard g : {ZeroShotGuard::kClip, ZeroShotGuard::kShrink}) {
      const Eigen::VectorXd out = GuardZeroShotCode(s, codes, g);
      EXPECT_TRUE((out.array() >= lo.array()).all() && (out.array() <= hi.array()).all())
          << ToString(g) << " " << out.transpose();
    }
    EXPECT_EQ(GuardZeroShotCode(s, codes, ZeroShotGuard::kNone), s);
  }
}

TEST(ZeroShotGuard, InsideTheBoxIsUnchangedAndShrinkIsOnTheSegment) {
  std::map<int, Eigen::VectorXd> codes = {{0, Eigen::Vector2d(0, 0)}, {1, Eigen::Vector2d(2, 1)}};
  const Eigen::Vector2d inside(1.5, 0.25);
  for (ZeroShotGuard g : {ZeroShotGuard::kClip, ZeroShotGuard::kShrink})
    EXPECT_EQ(GuardZeroShotCode(inside, codes, g), Eigen::VectorXd(inside));
  // (4, 1.5): nearest training code (2, 1); delta (2, 0.5); the box [0, 2] x
  // [0, 1] stops it at c = 0, so shrink returns (2, 1); clip gives (2, 1).
  EXPECT_EQ(GuardZeroShotCode(Eigen::Vector2d(4, 1.5), codes, ZeroShotGuard::kShrink),
            Eigen::VectorXd(Eigen::Vector2d(2, 1)));
  // (1, -1): nearest (0, 0); delta (1, -1); c = 0: (0, 0); clip gives (1, 0).
  EXPECT_EQ(GuardZeroShotCode(Eigen::Vector2d(1, -1), codes, ZeroShotGuard::kShrink),
            Eigen::VectorXd(Eigen::Vector2d(0, 0)));
  EXPECT_EQ(GuardZeroShotCode(Eigen::Vector2d(1, -1), codes, ZeroShotGuard::kClip),
            Eigen::VectorXd(Eigen::Vector2d(1, 0)));
  // (1, 2) with codes (0,0), (2,1), (1,3): nearest (1, 3) at distance 1;
  // delta (0, -1) stays inside [0, 2] x [0, 3]: unchanged.
  codes[2] = Eigen::Vector2d(1, 3);
  EXPECT_EQ(GuardZeroShotCode(Eigen::Vector2d(1, 2), codes, ZeroShotGuard::kShrink),
            Eigen::VectorXd(Eigen::Vector2d(1, 2)));
  // (3, 4): nearest (1, 3); delta (2, 1); hi = (2, 3): c = min(1/2, 0) = 0.
  EXPECT_EQ(GuardZeroShotCode(Eigen::Vector2d(3, 4), codes, ZeroShotGuard::kShrink),
            Eigen::VectorXd(Eigen::Vector2d(1, 3)));
  // (1.5, -1): nearest (0, 0) (distance^2 3.25 against 4.25 and 16.25);
  // delta (1.5, -1), lo_2 = 0 stops it at c = 0.
  EXPECT_EQ(GuardZeroShotCode(Eigen::Vector2d(1.5, -1), codes, ZeroShotGuard::kShrink),
            Eigen::VectorXd(Eigen::Vector2d(0, 0)));
}

TEST(ZeroShotGuard, ShrinkStopsAtTheBoxEdge) {
  // Box [0, 4]^2. s~ = (5, 2): nearest (3, 2) (distance^2 4), delta (2, 0),
  // hi_1 = 4 stops it half-way, c = 1/2: (4, 2).
  std::map<int, Eigen::VectorXd> codes = {
      {0, Eigen::Vector2d(0, 0)}, {1, Eigen::Vector2d(4, 0)}, {2, Eigen::Vector2d(0, 4)},
      {3, Eigen::Vector2d(3, 2)}};
  EXPECT_EQ(GuardZeroShotCode(Eigen::Vector2d(5, 2), codes, ZeroShotGuard::kShrink),
            Eigen::VectorXd(Eigen::Vector2d(4, 2)));
}

// TaDeLL with a guard: the zero-shot code before the guard is Alg. 2's
// (the unguarded learner's, bit for bit), the guarded code lies in the box
// of the learner's training codes, and theta = L s of the guarded code.
TEST(ZeroShotGuard, TadellGuardsAlg2sCodeWithItsOwnTrainingCodes) {
  Rng rng(9);
  LearnerContext ctx;
  ctx.policy_dim = 3;
  ctx.descriptor_dim = 2;
  ctx.theta_init = Eigen::VectorXd::Zero(3);
  ctx.seed = 4;
  DictionaryOptions plain;
  plain.k = 3;
  plain.mu = 0.01;
  DictionaryOptions guarded = plain;
  guarded.zero_shot_guard = ZeroShotGuard::kShrink;
  LifelongDictionary a(ctx, plain, true), b(ctx, guarded, true);
  for (int t = 0; t < 6; ++t) {
    Eigen::VectorXd alpha(3), phi(2);
    for (int i = 0; i < 3; ++i) alpha[i] = rng.Normal();
    for (int i = 0; i < 2; ++i) phi[i] = rng.Uniform();
    const Eigen::MatrixXd gamma = Eigen::MatrixXd::Identity(3, 3);
    a.Observe({t, alpha, gamma, phi});
    b.Observe({t, alpha, gamma, phi});
  }
  const std::map<int, Eigen::VectorXd> codes = b.Model()->codes;
  int moved = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d phi(3 * rng.Normal(), 3 * rng.Normal());  // far outside [0, 1]^2 too
    const ZeroShotPolicy za = *a.ZeroShot(phi), zb = *b.ZeroShot(phi);
    EXPECT_EQ(za.unguarded_code.size(), 0);
    EXPECT_EQ(zb.unguarded_code, za.code);
    EXPECT_EQ(zb.code, GuardZeroShotCode(za.code, codes, ZeroShotGuard::kShrink));
    EXPECT_EQ(zb.theta, b.L() * zb.code);
    moved += zb.code != za.code;
  }
  EXPECT_GT(moved, 0) << "no descriptor took the code outside the box: the test shows nothing";
}

}  // namespace
}  // namespace tadell
