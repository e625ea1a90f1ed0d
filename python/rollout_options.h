// What the domain and policy-gradient bindings share: the rollout options
// from keyword arguments, a batch's statistics as a dict, and the random
// stream of a path of keys.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/rng.h"
#include "domains/domain.h"

namespace tadell::python {

namespace py = pybind11;

// Rng::ForStream(root, path): the CLI's stream of that path.
inline Rng StreamRng(std::uint64_t root, const std::vector<std::uint64_t>& path) {
  return Rng::ForStream(root, path.data(), path.size());
}

// RolloutOptions from keyword arguments, each checked: horizon (>= 1),
// sigma (> 0), gamma (in [0, 1]), start_noise (>= 0), action_cost (>= 0),
// fail_reward (finite), start_box (True = the spec's box, or a list of
// (lo, hi) per state), score and xx (bools). `rest` (if not null) receives
// the keys that are none of these; otherwise an unknown key is a KeyError.
RolloutOptions ReadRolloutOptions(const py::dict& kwargs, const DomainSpec& spec,
                                  const std::string& who, py::dict* rest = nullptr);

// {"psi", "disc_return", "reward_sum", "weighted_xx", "horizon", "failures",
//  "mean_average_reward"}.
py::dict BatchDict(const RolloutBatch& batch);

}  // namespace tadell::python
