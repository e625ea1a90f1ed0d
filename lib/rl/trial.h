// One trial of the protocol (docs/method.md, section 6), the unit of a run: its tasks,
// the lifelong stream, the learners trained on it, and every selected
// experiment (rl/experiment.h) run on that shared context.
//
// A trial is built in the protocol's order:
//   1-2  tasks and schedule (each from its own stream, rl/protocol.h)
//   3    the lifelong sessions: one stream of (task, alpha, Gamma), the same
//        for every method; then every method's learner consumes it in
//        schedule order (MakeLearners)
//   5    the zero-shot policies of the test tasks (pg: theta_init), and the
//        LQR reference policies when `lqr` is set
//   4-8  the experiments, in run order
// and ends with the saved models of the learners.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/progress.h"
#include "domains/domain.h"
#include "rl/config.h"
#include "rl/descriptors.h"
#include "rl/protocol.h"
#include "rl/rows.h"
#include "learners/learner.h"

namespace tadell {

// What every learner of one MakeLearners call is built with.
struct LearnerSetup {
  int policy_dim = 0;      // d = ds * da
  int descriptor_dim = 0;  // dm, the constant feature included
  int descriptor_constant_features = 0;  // DescriptorMap::constant_features()
  int train_tasks = 0;  // the learners see the presentations of tasks 0..train_tasks-1
  Eigen::VectorXd theta_init;
  int threads = 1;
  std::string domain;  // the domain's name, for messages ("" = not named)
  // The stream root of a method's learner (e.g. LearnerSeed of the trial).
  std::function<std::uint64_t(const std::string& method)> seed;
  // For methods that probe tasks (MethodInfo::probes_tasks); others get none.
  std::function<double(int target, const Eigen::VectorXd& theta, int iterations)> transfer_probe;
};

// The learners of `methods`, built through the method registry and fed, in
// stream order, every presentation of `stream` whose task is below
// setup.train_tasks (with descriptor phi[task]), then Finish()ed. The one
// way learners are made: by a trial, by the appendix studies and by the
// runtime study. Throws InputError when a method's basis size k exceeds
// kMaxBasisPerPolicyDim * d (learners/dictionary.h); a DivergenceError of a
// learner leaves it naming the method and the presentation.
std::vector<std::unique_ptr<Learner>> MakeLearners(const std::vector<std::string>& methods,
                                                   const LearnerSetup& setup,
                                                   const MethodOptions& options,
                                                   const std::vector<Presentation>& stream,
                                                   const std::vector<Eigen::VectorXd>& phi);

// Everything the experiments of one trial share (built by RunTrial).
struct TrialContext {
  TrialContext(const ExperimentConfig& config, int trial, int threads, Tick tick);

  const ExperimentConfig& config;  // the EffectiveConfig
  int trial;
  int threads;
  Tick tick;
  const Domain& domain;
  Eigen::VectorXd theta_init;

  TrialTasks tasks;
  std::vector<int> schedule;
  DescriptorMap descriptors;  // fitted on the training tasks
  std::vector<Eigen::VectorXd> train_phi, test_phi;
  std::vector<Presentation> stream;
  // One learner per entry of config.methods, in that order.
  std::vector<std::unique_ptr<Learner>> learners;
  // Per method: its zero-shot policy of every test task, for the methods
  // that warm-start (WarmMethods: the zero-shot methods, and pg from
  // theta_init); empty for the others.
  std::vector<std::vector<ZeroShotPolicy>> zero_shot;
  // The LQR reference of every training and test task (empty unless `lqr`).
  std::vector<Eigen::VectorXd> lqr_train, lqr_test;

  // Indices into config.methods of the methods with learning curves, with a
  // zero-shot policy, and that warm-start.
  std::vector<std::size_t> curve_methods, zero_shot_methods, warm_methods;
  std::vector<std::string> Names(const std::vector<std::size_t>& methods) const;

  // theta_init's zero-shot reward on each test task (computed on first use).
  const std::vector<double>& Baseline();

 private:
  std::optional<std::vector<double>> baseline_;
};

// The method subsets of TrialContext, from the method registry.
struct MethodSets {
  std::vector<std::size_t> curve, zero_shot, warm;
};
MethodSets GetMethodSets(const ExperimentConfig& config);

// The PG curves of one phase (training tasks for kLearning, test tasks for
// kWarmStart) for `methods`, one parallel item per (method, task), appended
// to `rows` in method order; start(m, t) is method m's starting policy.
void AppendCurves(TrialContext& ctx, CurvePhase phase, const std::vector<std::string>& methods,
                  const std::vector<Task>& tasks, int iterations,
                  const std::function<Eigen::VectorXd(std::size_t, int)>& start,
                  std::vector<CurveRow>* rows);

// Everything one trial computes: its rows of every table, the learners'
// mutual coherence and saved models, and seconds per stage.
struct TrialResult {
  int trial = 0;
  Tables tables;
  nlohmann::json coherence = nlohmann::json::object();  // method -> this trial's M(L), M(D), M(K)
  std::vector<std::pair<std::string, nlohmann::json>> models;  // file name -> model
  nlohmann::json timings = nlohmann::json::object();           // seconds per stage
};

// Trial `trial` of `config` (the EffectiveConfig): every method and selected
// experiment. `progress` gets the stage names.
//
// Finite or flagged (docs/results.md, "Finite results"): before any work it
// checks pg.sigma (PgOptions::IsValid) and every method's k (CheckBasisSizes);
// a DivergenceError from anywhere in the trial leaves it naming the trial and
// the settings that likely caused it (LikelyDivergenceCauses); and no row and
// no saved model it returns holds a non-finite number (RequireFiniteResults),
// apart from the documented null markers of Sinapov's report.
TrialResult RunTrial(const ExperimentConfig& config, int trial, int threads, const Tick& tick,
                     Progress& progress);

// Throws InputError when the k of a method of config.methods is above
// kMaxBasisPerPolicyDim * d; warns (once per process and key) when it is
// above d. (MakeLearners checks every learner it builds, those of the studies
// and the runtime study too.)
void CheckBasisSizes(const ExperimentConfig& config);

// The settings of `config` outside their usual scale that make a divergence
// of `subject` (PG or a method) likely, as "key=value" (e.g.
// "pg.learning_rate=1e+100"); empty when none stands out.
std::vector<std::string> LikelyDivergenceCauses(const ExperimentConfig& config,
                                                const std::string& subject);

// Throws DivergenceError naming the file, row and column of the first
// non-finite number of `result`'s tables or saved models.
void RequireFiniteResults(const TrialResult& result);

// The PG iterations RunTrial does for `trial` (its progress total).
std::uint64_t TrialWork(const ExperimentConfig& config, int trial);

}  // namespace tadell
