// summary.json of a supervised run (docs/results.md, "Supervised runs"):
// results/summary.h's statistics over one metric's scores, the curve sets
//   learning                    one value per training task (iteration 0)
//   sample_efficiency           a training task's score at each n of
//                               sample_efficiency.n (iteration i = the i-th n)
//   sample_efficiency_zero_shot a test task's zero-shot score at each n
//   tasks_seen                  a test task's zero-shot score after each
//                               count of training tasks seen
// and the zero-shot scores (jumpstart: the score minus the test task's own
// single-task model's, when single_task runs). The top level is the
// problem's primary metric (explained_variance for regression, auc for
// classification; higher is better); `metrics` holds the same statistics
// of every metric of the run (theta_error too, with synthetic data), each
// with `higher_is_better`; `steps` the x axis of each curve phase (its
// iteration i is the i-th samples per task n, or training tasks seen).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/summary.h"
#include "supervised/config.h"
#include "supervised/rows.h"

namespace tadell {

// The primary metric's name of a problem.
std::string PrimaryMetric(Problem problem);

// The curve sets and zero-shot scores of `metric` in `rows` (trials 0..trials-1).
std::vector<CurveSet> SupervisedCurveSets(const std::vector<SupervisedRow>& rows,
                                          const std::string& metric, int trials);
std::vector<ZeroShotScore> SupervisedZeroShotScores(const std::vector<SupervisedRow>& rows,
                                                    const std::string& metric);

nlohmann::json SupervisedSummary(const SupervisedConfig& config, Problem problem,
                                 const std::vector<SupervisedRow>& rows);

}  // namespace tadell
