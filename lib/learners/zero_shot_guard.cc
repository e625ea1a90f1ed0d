#include "learners/zero_shot_guard.h"

#include <algorithm>
#include <limits>

#include "core/check.h"

namespace tadell {

Eigen::VectorXd GuardZeroShotCode(const Eigen::VectorXd& code,
                                  const std::map<int, Eigen::VectorXd>& train_codes,
                                  ZeroShotGuard guard) {
  if (guard == ZeroShotGuard::kNone || train_codes.empty()) return code;
  // The box of the training codes.
  Eigen::VectorXd lo = train_codes.begin()->second, hi = lo;
  for (const auto& [task, s] : train_codes) {
    TADELL_CHECK_EQ(s.size(), code.size());
    lo = lo.cwiseMin(s);
    hi = hi.cwiseMax(s);
  }
  if (guard == ZeroShotGuard::kClip) return code.cwiseMax(lo).cwiseMin(hi);
  // Shrink toward the nearest training code, which lies in the box.
  const Eigen::VectorXd* nearest = nullptr;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& [task, s] : train_codes)
    if (const double dist = (s - code).squaredNorm(); dist < best) {
      best = dist;
      nearest = &s;
    }
  const Eigen::VectorXd delta = code - *nearest;
  double c = 1.0;
  for (Eigen::Index j = 0; j < code.size(); ++j) {
    if (delta[j] > 0) c = std::min(c, (hi[j] - (*nearest)[j]) / delta[j]);
    if (delta[j] < 0) c = std::min(c, (lo[j] - (*nearest)[j]) / delta[j]);
  }
  c = std::max(c, 0.0);
  // The last clamp only removes rounding: the point is in the box already.
  return (*nearest + c * delta).cwiseMax(lo).cwiseMin(hi);
}

}  // namespace tadell
