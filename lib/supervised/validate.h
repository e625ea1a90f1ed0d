// The checks of a supervised config that its schema cannot state, made
// before anything runs (docs/supervised.md, "Refusals"): every refusal is
// a config error naming the key (its file line, or its override) and, for
// the data, the file and the task.
#pragma once

#include <cstdint>

#include "config/loader.h"
#include "supervised/config.h"
#include "supervised/task.h"

namespace tadell {

// Before the data are read or generated: the basis sizes k of the learners
// and of tune.k against their limit kMaxBasisPerPolicyDim (d + 1)
// (learners/dictionary.h; d + 1 is the model dimension, the features and the
// intercept), and the memory estimate (supervised/resources.h) of synthetic
// data against `memory_limit` bytes (0: no limit), so that a generator too
// large for the machine never starts.
void ValidateSupervisedSizes(const SupervisedConfig& config, std::uint64_t memory_limit,
                             config::Context& ctx);

// Once the data are loaded: the memory estimate of CSV data, then every
// task's training and evaluation parts as every trial's sample split makes
// them (split.samples; supervised/protocol.h): for classification at least
// 2 samples of each class (one trains, one evaluates: an evaluation part
// without both classes has no AUC), for regression a target that varies
// within the task and at least 2 evaluation samples (explained variance
// needs a variance). The part sizes depend only on the class counts and
// split.samples, not on the random draw, so this holds for every trial.
void ValidateSupervisedData(const SupervisedConfig& config, const SupervisedData& data,
                            std::uint64_t memory_limit, config::Context& ctx);

// The training rows SplitTrial draws from `n` samples of one class:
// round(samples n), at least 1, at most n - 1 when n > 1 (protocol.cc).
int SplitTrainCount(double samples, int n);

}  // namespace tadell
