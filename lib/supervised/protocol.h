// The protocol of a supervised trial (docs/supervised.md, "Protocol"): the
// split of the tasks into training, tuning and test tasks, the split of each
// task's samples into a training part and an evaluation part, the order of
// the lifelong stream, and the descriptor features phi(m). Each from its own
// random stream of (seed, trial), so a trial never depends on another.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "supervised/config.h"
#include "supervised/task.h"

namespace tadell {

// The task counts of one trial's split of `tasks` tasks: training tasks
// round(split.train T) (at least 1), tuning tasks round(split.tune T), the
// rest test tasks. With `tuning`, the tuning tasks replace them: the first
// half (rounded up) trains, the rest tests.
struct TaskCounts3 {
  int train = 0, tune = 0, test = 0;
};
TaskCounts3 CountTasks(const SplitOptions& split, int tasks);

struct TrialSplit {
  std::vector<int> train;  // training task indices (data order), as the learners see them
  std::vector<int> tune;
  std::vector<int> test;
  // Per task (every task of the data): its training rows, in draw order
  // (for classification the first two are of different classes, so every
  // prefix of at least 2 has both), and its evaluation rows (ascending).
  std::vector<std::vector<int>> train_rows;
  std::vector<std::vector<int>> eval_rows;
  // The lifelong stream: positions into `train`, `passes` times each, a
  // fresh random order per pass (stream_order random) or in data order.
  std::vector<int> stream;
};

// The split of trial `trial` (streams: Rng::ForStream(seed, {trial,
// StreamLabel("tasks")}), {trial, StreamLabel("samples"), task} and
// {trial, StreamLabel("stream"), pass}).
TrialSplit SplitTrial(const SupervisedConfig& config, const SupervisedData& data, int trial);

// The descriptor features of the tasks `tasks`, transformed by `options`
// with the statistics of the training tasks `train` (standardize), then
// the constant feature.
std::vector<Eigen::VectorXd> DescriptorFeatures(const SupervisedDescriptorOptions& options,
                                                const SupervisedData& data,
                                                const std::vector<int>& train,
                                                const std::vector<int>& tasks);

// The number of training tasks seen for each tasks_seen fraction:
// max(1, round(fraction * train)).
std::vector<int> TasksSeenCounts(const TasksSeenOptions& options, int train);

}  // namespace tadell
