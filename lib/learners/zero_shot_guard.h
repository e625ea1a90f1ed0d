// A model-free guard on the zero-shot code of TaDeLL and TaDeMTL
// (docs/method.md, section 5.4): the code s~ of an unseen task's descriptor
// (Alg. 2) is kept inside the box [lo, hi] spanned, component by component,
// by the codes s(t) of the training tasks. It uses only what the learner
// has (the training codes), never the domain's model.
//   none:   s~ as Alg. 2 gives it (the paper's method, the default)
//   clip:   s_j = min(max(s~_j, lo_j), hi_j)
//   shrink: s = s_n + c (s~ - s_n), s_n the training code nearest s~
//           (Euclidean), c in [0, 1] the largest with s in the box
// Both give a code inside the box; the policy is then theta~ = L s.
#pragma once

#include <map>

#include <Eigen/Core>

#include "core/enum_names.h"

namespace tadell {

enum class ZeroShotGuard { kNone, kClip, kShrink };
template <>
struct EnumNames<ZeroShotGuard> {
  static constexpr NameTable<ZeroShotGuard, 3> kNames = {{
      {ZeroShotGuard::kNone, "none"},
      {ZeroShotGuard::kClip, "clip"},
      {ZeroShotGuard::kShrink, "shrink"},
  }};
};

// The guarded code (above); `code` itself for kNone or without training codes.
Eigen::VectorXd GuardZeroShotCode(const Eigen::VectorXd& code,
                                  const std::map<int, Eigen::VectorXd>& train_codes,
                                  ZeroShotGuard guard);

}  // namespace tadell
