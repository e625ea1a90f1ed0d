// The appendix studies (docs/method.md, section 6.8), each an experiment a config
// can name:
//   feature_subsets  zero-shot reward with every non-empty subset of the
//                    descriptor features (Figure 5)
//   train_tasks      zero-shot reward when the learner has seen only the
//                    first n training tasks, n in studies.train_tasks (Figure 6)
//   policies         every learned policy of a trial (Figure 7's scatter)
// They reuse the trial's stream of (task, alpha, Gamma): the sessions do not
// depend on the descriptor or on the other tasks, so a learner trained on a
// feature subset, or on the presentations of the first n tasks, sees exactly
// what it would have seen in a run of that setting (for train_tasks, with the
// coverage schedule's order restricted to those tasks).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "rl/config.h"
#include "rl/experiment.h"
#include "rl/protocol.h"
#include "rl/rows.h"

namespace tadell {

// The non-empty subsets of the descriptor features, in bit order of the
// feature list (descriptor.features, or every task parameter): each as the
// list of feature names.
std::vector<std::vector<std::string>> FeatureSubsets(const ExperimentConfig& config);

// Figure 5: for every subset and every studies.methods method, the zero-shot
// reward on the trial's test tasks; `baseline[t]` is theta_init's reward on
// test task t (for the jumpstart). Each subset's learner has k = |subset| + 1
// (studies.subset_k: auto) or the method's k (keep); the descriptor's
// transform and constant are the config's.
std::vector<StudyRow> FeatureSubsetStudy(const ExperimentConfig& config, int trial,
                                         const TrialTasks& tasks,
                                         const std::vector<Presentation>& stream,
                                         const std::vector<double>& baseline, int threads);

// Figure 6: the same with the full descriptor, for learners that saw only
// the presentations of the first n training tasks (descriptor transform
// fitted on those n tasks), n in studies.train_tasks.
std::vector<StudyRow> TrainTasksStudy(const ExperimentConfig& config, int trial,
                                      const TrialTasks& tasks,
                                      const std::vector<Presentation>& stream,
                                      const std::vector<double>& baseline, int threads);

// summary.json "studies": study -> variant -> method -> across-trial mean and
// s.e. of the per-trial task-mean reward and jumpstart.
nlohmann::json StudiesSummary(const std::vector<StudyRow>& rows);
// summary.json "study_comparisons": for every study and method, the paired
// test (PairedComparisonJson, phase "<study>/<method>", statistic "reward")
// of every two variants a, b (first-seen order, a before b) on the per-trial
// task-mean reward.
nlohmann::json StudyComparisons(const std::vector<StudyRow>& rows, std::uint64_t seed);

// The experiments feature_subsets and train_tasks (rows: studies.csv).
void RegisterFeatureSubsets(ExperimentRegistry& registry);
void RegisterTrainTasks(ExperimentRegistry& registry);

}  // namespace tadell
