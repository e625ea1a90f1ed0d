// The experiment protocol of docs/method.md, sections 6.1-6.4: task sets, the
// lifelong schedule, the sessions producing the per-trial stream of
// (task, alpha, Gamma), and the learning-curve evaluation.
//
// Random streams (root = config seed), one per stochastic unit, so results
// never depend on thread count or order:
//   task i of split s:             {trial, "task", s, i}
//   schedule:                      {trial, "schedule"}
//   session p, PG iteration i:     {trial, "session", p, i}
//   session p, Hessian episodes:   {trial, "hessian", p}
//   learning curve, task t, iter i: training {trial, "learning", t, i},
//                                   measurement {trial, "learning-eval", t, i}
//   warm start, test task t, iter i: {trial, "warm_start", t, i} and
//                                   {trial, "warm_start-eval", t, i}
//   learner of a method:           {trial, "method", method} (LearnerSeed)
// Streams never include the method, so every method sees the same random
// numbers for the same experience (common random numbers, docs/method.md, section 6.10).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "domains/domain.h"
#include "rl/config.h"

namespace tadell {

enum class Split { kTrain = 0, kTune = 1, kTest = 2 };
inline constexpr std::array<const char*, 3> kSplitNames = {"train", "tune", "test"};

struct TrialTasks {
  std::vector<Task> train, tune, test;
  const std::vector<Task>& Get(Split s) const {
    return s == Split::kTrain ? train : s == Split::kTune ? tune : test;
  }
};

// A stream-path element from a trial, task, iteration or count (never negative).
inline constexpr std::uint64_t StreamIndex(int v) { return static_cast<std::uint64_t>(v); }

// The stream root of a learner, {trial, "method", method}: its own, so its
// random draws (initial bases, column redraws) depend on nothing else.
std::uint64_t LearnerSeed(std::uint64_t seed, int trial, const std::string& method);

// Step 1: the trial's task sets (with `tuning`, from EffectiveConfig, the
// training and test sets are the two halves of the tuning set).
TrialTasks SampleTrialTasks(const ExperimentConfig& config, int trial);

// Step 2: uniform draws with repetition over n tasks, stopping once every
// task has been seen at least once.
std::vector<int> LifelongSchedule(std::uint64_t seed, int trial, int n);

// One presentation of the lifelong stream (step 3).
struct Presentation {
  int task = 0;
  int visit = 0;            // 0 on the task's first presentation
  Eigen::VectorXd alpha;    // alpha(t) after the session
  Eigen::MatrixXd gamma;    // Gamma(t) at that alpha
  double reward_first = 0;  // mean per-step reward of the session's first batch
  double reward_last = 0;   // ... and of its last batch
};

// Step 3: runs every session of a trial. Sessions of different tasks are
// independent, so tasks run in parallel; each session starts from its
// task's previous alpha (theta_init on the first visit). `progress` is told
// of every PG iteration done.
std::vector<Presentation> RunSessions(const ExperimentConfig& config, int trial,
                                      const std::vector<Task>& train,
                                      const std::vector<int>& schedule, int threads,
                                      const std::function<void(std::uint64_t)>& progress);

// Which tasks a PG curve runs on: the training tasks after the lifelong
// phase (step 4, the learning curves) or the test tasks from a zero-shot
// policy (step 6, the warm starts).
enum class CurvePhase { kLearning, kWarmStart };

// A PG curve of one task from `theta`: the mean per-step reward on
// evaluation.episodes fresh episodes at iterations 0..iterations, with a PG
// iteration between measurements. Streams: {trial, "<phase>", task, i} for
// the PG batch, {trial, "<phase>-eval", task, i} for the measurement.
std::vector<double> PgCurve(const ExperimentConfig& config, int trial, CurvePhase phase,
                            int task_index, const Task& task, Eigen::VectorXd theta, int iterations,
                            const std::function<void(std::uint64_t)>& progress);

// A transferability probe (Sinapov et al.): `iterations` PG iterations on
// training task `task_index` from theta; returns the mean of the batches'
// per-step rewards. Streams {trial, "probe", task, i}: the same for every
// start policy, so warm and scratch runs on a target share random numbers.
double ProbeTask(const ExperimentConfig& config, int trial, int task_index, const Task& task,
                 Eigen::VectorXd theta, int iterations,
                 const std::function<void(std::uint64_t)>& progress);

// Step 5: the zero-shot reward of `theta` on test task `task_index`: the same
// measurement as iteration 0 of its warm-start curve (common random numbers
// across methods).
double ZeroShotReward(const ExperimentConfig& config, int trial, int task_index, const Task& task,
                      const Eigen::VectorXd& theta);

}  // namespace tadell
