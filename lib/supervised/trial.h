// One trial of a supervised run (docs/supervised.md, "Protocol"): the
// splits, the base fits, every method's models and their scores on the
// evaluation parts, for the selected experiments:
//   learning           every learning method's model of each training task
//   zero_shot          every zero-shot method's model of each test task
//                      (single_task: the test task's own model, the reference)
//   sample_efficiency  both again with n training samples per task, for
//                      each n of sample_efficiency.n
//   tasks_seen         the zero-shot models learned from the first c tasks
//                      of the stream, for each c of the tasks_seen fractions
// With synthetic data, also each model's relative error against the true
// theta(t) (metric theta_error).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/progress.h"
#include "supervised/config.h"
#include "supervised/rows.h"
#include "supervised/synthetic.h"
#include "supervised/task.h"

namespace tadell {

struct SupervisedTrialResult {
  int trial = 0;
  std::vector<SupervisedRow> rows;
  // models/<file>: every learner's bases and codes (the RL model format,
  // docs/results.md) and the trial's split.
  std::vector<std::pair<std::string, nlohmann::json>> models;
  nlohmann::json timings = nlohmann::json::object();  // seconds per stage
};

// The work of one trial, in ticks (one per method fit).
std::uint64_t SupervisedTrialWork(const SupervisedConfig& config, const SupervisedData& data);

// `truth` is the synthetic generator's (null for CSV data).
SupervisedTrialResult RunSupervisedTrial(const SupervisedConfig& config,
                                         const SupervisedData& data,
                                         const SyntheticTruth* truth, int trial,
                                         const Tick& tick);

nlohmann::json SupervisedTrialToJson(const SupervisedTrialResult& r);
SupervisedTrialResult SupervisedTrialFromJson(const nlohmann::json& j);

}  // namespace tadell
