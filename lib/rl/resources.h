// What a run of a config would take of the machine, estimated before it
// runs, so that a config beyond what the machine can hold (e.g.
// tasks.train=100000000) is refused at validation with the estimate and the
// limit instead of dying after minutes with "out of memory".
#pragma once

#include <cstdint>
#include <string>

#include "rl/config.h"

namespace tadell {

// The largest memory a run of `config` holds at once, in bytes: one trial's
// lifelong stream (expected n (ln n + 0.58) presentations of a task's alpha
// and Gamma), its learners, Sinapov's n x n transfer table, and the merged
// tables of all trials; and the part that dominates, in words.
struct MemoryEstimate {
  double bytes = 0;
  std::string largest;
};
MemoryEstimate EstimateRunMemory(const ExperimentConfig& config);

// Throws InputError naming the estimate, its largest part and `limit_bytes`
// when the estimate is above the limit.
void CheckRunMemory(const ExperimentConfig& config, std::uint64_t limit_bytes);

}  // namespace tadell
