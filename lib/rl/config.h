// The experiment config: what a YAML file under configs/ holds. Every key
// has a default here; `tadell validate` prints the resolved config.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/schema.h"
#include "core/enum_names.h"
#include "domains/domain.h"
#include "rl/descriptors.h"
#include "rl/tune_options.h"
#include "learners/learner.h"
#include "learners/method_options.h"
#include "pg/policy_gradient.h"

namespace tadell {

// domain.start: where the episodes of a task start (DomainOptions::start).
enum class EpisodeStart { kPerTask, kBox };
template <>
struct EnumNames<EpisodeStart> {
  static constexpr NameTable<EpisodeStart, 2> kNames = {{
      {EpisodeStart::kPerTask, "per_task"},
      {EpisodeStart::kBox, "box"},
  }};
};

// studies.subset_k: the basis size of each feature subset's learner
// (StudyOptions::subset_k).
enum class SubsetKRule { kAuto, kKeep };
template <>
struct EnumNames<SubsetKRule> {
  static constexpr NameTable<SubsetKRule, 2> kNames = {{
      {SubsetKRule::kAuto, "auto"},
      {SubsetKRule::kKeep, "keep"},
  }};
};

struct DomainOptions {
  std::string name = "sm";
  int horizon = 100;               // steps per episode (H)
  double action_cost = 0.1;        // c_u in r = -||x'|| - c_u ||a||
  double fail_reward = -10.0;      // r_fail, for the failing step and every later one
  // per_task: x0 + noise; box: a fresh draw from the box
  EpisodeStart start = EpisodeStart::kPerTask;
  double start_noise = 0.01;       // std of the per-episode perturbation of x0
  std::vector<std::vector<double>> start_box;  // [[lo, hi], ...]; [] = the domain's box

  template <class V>
  void Visit(V& v) {
    v("name", name, "domain", config::OneOf{Domains().Names()});
    v("horizon", horizon, "steps per episode (H)", config::AtLeast(1));
    v("action_cost", action_cost, "c_u in r = -||x_{h+1}|| - c_u ||a_h||", config::NonNegative());
    v("fail_reward", fail_reward, "reward of the failing step and every later step",
      config::AnyNumber());
    v("start", start, "per_task: episodes start at the task's x0 plus noise; box: fresh draw",
      config::Choice{});
    v("start_noise", start_noise, "std of the per-episode perturbation of x0",
      config::NonNegative());
    v("start_box", start_box, "start-state box [[lo, hi], ...] per state; [] = the domain's",
      config::AnyNumber());
  }
};

struct TaskCounts {
  int train = 40;  // lifelong / multi-task training tasks
  int tune = 20;   // only for tuning hyper-parameters
  int test = 40;   // unseen tasks for zero-shot transfer

  template <class V>
  void Visit(V& v) {
    v("train", train, "training tasks per trial", config::AtLeast(1));
    v("tune", tune, "tuning tasks per trial", config::AtLeast(0));
    v("test", test, "test tasks per trial (zero-shot)", config::AtLeast(0));
  }
};

struct EvaluationOptions {
  int iterations = 30;  // PG iterations of the learning curves (docs/method.md, section 6.4)
  int episodes = 20;    // fresh episodes measuring the reward at each iteration

  template <class V>
  void Visit(V& v) {
    v("iterations", iterations, "PG iterations of each learning curve", config::AtLeast(0));
    v("episodes", episodes, "fresh episodes per reward measurement", config::AtLeast(1));
  }
};

struct WarmStartOptions {
  int iterations = 30;  // PG iterations from each zero-shot policy (docs/method.md, section 6.6)

  template <class V>
  void Visit(V& v) {
    v("iterations", iterations, "PG iterations of each warm-start curve", config::AtLeast(0));
  }
};

struct RuntimeOptions {
  std::vector<double> tasks = {5, 10, 20, 30, 40};  // numbers of training tasks to time

  template <class V>
  void Visit(V& v) {
    v("tasks", tasks, "numbers of training tasks to time (each a whole number <= tasks.train)",
      config::AtLeast(2));
  }
};

// The appendix studies (docs/method.md, section 6.8; experiments feature_subsets
// and train_tasks).
struct StudyOptions {
  std::vector<std::string> methods = {"tadell", "tademtl"};  // learners studied
  std::vector<double> train_tasks = {10, 20, 30, 40};        // n of the train_tasks study
  // The basis size of each feature subset's learner: auto = |subset| + 1 (as
  // many codes as descriptor dimensions plus one, so that D s ~ phi
  // determines s; docs/method.md, section 8), keep = each method's own k.
  SubsetKRule subset_k = SubsetKRule::kAuto;

  template <class V>
  void Visit(V& v) {
    v("methods", methods, "zero-shot learners of the appendix studies",
      config::EachOneOf{MethodNames([](const MethodInfo& m) { return m.studied; })});
    v("train_tasks", train_tasks,
      "numbers of training tasks of the train_tasks study (whole numbers <= tasks.train)",
      config::AtLeast(1));
    v("subset_k", subset_k,
      "basis size k of each feature_subsets learner: auto = |subset| + 1, keep = the method's k",
      config::Choice{});
  }

  // The k of the feature-subset learner of a subset of `features` task
  // parameters: |subset| + 1 (auto), or `method_k` (keep).
  int SubsetK(int features, int method_k) const {
    return subset_k == SubsetKRule::kAuto ? features + 1 : method_k;
  }
};

struct ExperimentConfig {
  std::string name = "experiment";
  std::uint64_t seed = 1;
  int trials = 7;
  bool tuning = false;  // run on the tuning tasks (first half trains, second half tests)
  DomainOptions domain;
  TaskCounts tasks;
  PgOptions pg;
  int session_iterations = 30;  // PG iterations per lifelong presentation
  EvaluationOptions evaluation;
  WarmStartOptions warm_start;
  RuntimeOptions runtime;
  DescriptorOptions descriptor;
  MethodOptions method_options;  // visited as the top-level sections pg_ella:, tadell:
  TuneOptions tune;              // the grid of `tadell tune` (rl/tune_options.h)
  bool lqr = true;  // evaluate the LQR reference as method lqr (docs/method.md, section 4.7)
  StudyOptions studies;
  std::vector<std::string> methods = {"pg"};
  std::vector<std::string> experiments = {"learning"};

  template <class V>
  void Visit(V& v);

  // The domain's start box, or the config's override.
  std::vector<Interval> StartBox() const;
  // Rollout settings shared by every PG run of this experiment.
  RolloutOptions Rollout() const;
};

// The experiments a config can name (the experiment registry,
// rl/experiment.h), in the order they run.
std::vector<std::string> ExperimentNames();

template <class V>
void ExperimentConfig::Visit(V& v) {
  v("name", name, "run name; results go to results/<name>/ by default", config::AnyString{});
  v("seed", seed, "root random seed", config::NonNegative());
  v("trials", trials, "independent trials (task draws and schedules)", config::AtLeast(1));
  v("tuning", tuning,
    "run the protocol on the tuning tasks only: the first half as training tasks, the second as "
    "test tasks (for choosing hyper-parameters without touching the test tasks)");
  v("domain", domain, "the control domain");
  v("tasks", tasks, "task counts per trial");
  v("pg", pg, "policy-gradient base learner");
  v("session_iterations", session_iterations, "PG iterations per lifelong presentation",
    config::AtLeast(1));
  v("evaluation", evaluation, "learning-curve evaluation");
  v("warm_start", warm_start, "warm starts from zero-shot policies on the test tasks");
  v("descriptor", descriptor, "task descriptor features phi(m)");
  v("runtime", runtime, "the runtime experiment (Figure 2)");
  method_options.Visit(v);  // pg_ella:, tadell:, go_mtl:, tademtl:, sinapov:
  v("tune", tune, "the k, mu, lambda grid of `tadell tune` (docs/tuning.md)");
  v("methods", methods, "methods to compare", config::EachOneOf{Methods().Names()});
  v("lqr", lqr,
    "also evaluate the discrete LQR controller of each task's linearisation (method lqr: "
    "iteration 0 rows of curves.csv, zero_shot.csv rows; a reference, not a learner)");
  v("studies", studies, "the appendix studies (experiments feature_subsets, train_tasks)");
  v("experiments", experiments, "experiments to run", config::EachOneOf{ExperimentNames()});
}

// The config a run actually executes: with `tuning`, tasks.train and
// tasks.test become the two halves of the tuning tasks.
ExperimentConfig EffectiveConfig(const ExperimentConfig& config);

// Reads a config file with overrides and validates it; throws
// config::ConfigError listing every problem with file, line and key.
ExperimentConfig LoadExperimentConfig(const std::string& file,
                                      const std::vector<std::string>& overrides);

// The resolved config as YAML (with the keys' documentation as comments).
std::string ResolvedYaml(const ExperimentConfig& config);

}  // namespace tadell
