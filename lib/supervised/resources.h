// What a supervised run would take of the machine, estimated from its config
// before any data are generated or any trial runs, so that a config beyond
// what the machine can hold (passes=30000000, data.synthetic.tasks=100000000,
// features=1000000, trials=2147483647) is refused at validation naming the
// key, the estimate and the limit, instead of dying with "out of memory"
// (or being killed) after minutes. The RL family's counterpart is
// rl/resources.h.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "config/loader.h"
#include "supervised/config.h"

namespace tadell {

// The size of a data set as far as memory goes: its tasks, its samples (all
// tasks together), its features d (without the constant one) and its
// descriptor entries.
struct SupervisedShape {
  double tasks = 0;
  double samples = 0;
  double features = 0;
  double descriptors = 0;
};

// The shape of the data a config names: the generator's sizes for synthetic
// data; for CSV data the features and descriptor entries the config names,
// and `csv_rows` rows (the file's, or 0 before it is read) in as many tasks.
SupervisedShape ConfigShape(const SupervisedConfig& config, double csv_rows, double csv_tasks);

// The basis size k of every method of `config` that learns a basis (ella,
// tadell, go_mtl, tademtl), with the method's name, in `methods` order.
std::vector<std::pair<std::string, int>> LearnerBasisSizes(const SupervisedConfig& config);

// The largest memory a run holds at once, in bytes, and its largest part:
// what it is in words and the config key that sets it.
struct SupervisedMemoryEstimate {
  double bytes = 0;
  std::string largest;  // e.g. "the lifelong stream of passes=30000000 ..."
  std::string key;      // e.g. "passes"
};
SupervisedMemoryEstimate EstimateSupervisedMemory(const SupervisedConfig& config,
                                                  const SupervisedShape& shape);

// An error at the key of the largest part (ctx names its line, or its
// override) when the estimate is above `limit_bytes` (0: unknown, no check).
void CheckSupervisedMemory(const SupervisedConfig& config, const SupervisedShape& shape,
                           std::uint64_t limit_bytes, config::Context& ctx);

}  // namespace tadell
