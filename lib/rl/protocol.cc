#include "rl/protocol.h"

#include "core/check.h"
#include "core/finite.h"
#include "core/parallel.h"
#include "pg/policy_gradient.h"

namespace tadell {

namespace {
constexpr std::uint64_t kTaskLabel = StreamLabel("task");
constexpr std::uint64_t kScheduleLabel = StreamLabel("schedule");
constexpr std::uint64_t kSessionLabel = StreamLabel("session");
constexpr std::uint64_t kHessianLabel = StreamLabel("hessian");
constexpr std::uint64_t kLearningLabel = StreamLabel("learning");
constexpr std::uint64_t kLearningEvalLabel = StreamLabel("learning-eval");
constexpr std::uint64_t kProbeLabel = StreamLabel("probe");
constexpr std::uint64_t kWarmStartLabel = StreamLabel("warm_start");
constexpr std::uint64_t kWarmStartEvalLabel = StreamLabel("warm_start-eval");

}  // namespace

std::uint64_t LearnerSeed(std::uint64_t seed, int trial, const std::string& method) {
  return Rng::ForStream(
             seed, {static_cast<std::uint64_t>(trial), StreamLabel("method"), StreamLabel(method)})
      .NextU64();
}

TrialTasks SampleTrialTasks(const ExperimentConfig& config, int trial) {
  const DomainSpec& spec = GetDomain(config.domain.name).spec();
  const std::vector<Interval> box = config.StartBox();
  TrialTasks tasks;
  auto draw = [&](Split split, int first, int count, std::vector<Task>& out) {
    for (int i = first; i < first + count; ++i) {
      Rng rng = Rng::ForStream(config.seed, {StreamIndex(trial), kTaskLabel,
                                             StreamIndex(static_cast<int>(split)), StreamIndex(i)});
      out.push_back(SampleTask(spec, box, rng));
    }
  };
  draw(Split::kTune, 0, config.tasks.tune, tasks.tune);
  if (config.tuning) {
    // EffectiveConfig split the tuning tasks: train first, test second.
    TADELL_CHECK_EQ(config.tasks.train + config.tasks.test, config.tasks.tune);
    tasks.train.assign(tasks.tune.begin(), tasks.tune.begin() + config.tasks.train);
    tasks.test.assign(tasks.tune.begin() + config.tasks.train, tasks.tune.end());
  } else {
    draw(Split::kTrain, 0, config.tasks.train, tasks.train);
    draw(Split::kTest, 0, config.tasks.test, tasks.test);
  }
  return tasks;
}

std::vector<int> LifelongSchedule(std::uint64_t seed, int trial, int n) {
  TADELL_CHECK_GT(n, 0);
  Rng rng = Rng::ForStream(seed, {StreamIndex(trial), kScheduleLabel});
  std::vector<int> schedule;
  std::vector<bool> seen(static_cast<std::size_t>(n), false);
  int unseen = n;
  while (unseen > 0) {
    const int t = static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(n)));
    schedule.push_back(t);
    if (!seen[t]) {
      seen[t] = true;
      --unseen;
    }
  }
  return schedule;
}

std::vector<Presentation> RunSessions(const ExperimentConfig& config, int trial,
                                      const std::vector<Task>& train,
                                      const std::vector<int>& schedule, int threads,
                                      const std::function<void(std::uint64_t)>& progress) {
  const Domain& domain = GetDomain(config.domain.name);
  const RolloutOptions rollout = config.Rollout();
  const Eigen::VectorXd theta_init = config.pg.ThetaInit(domain.spec().policy_dim());
  std::vector<Presentation> stream(schedule.size());
  std::vector<std::vector<int>> by_task(train.size());
  for (std::size_t p = 0; p < schedule.size(); ++p)
    by_task[schedule[p]].push_back(static_cast<int>(p));

  ParallelFor(train.size(), threads, [&](std::size_t t) {
    const PolicyGradient pg(domain, train[t], config.pg, rollout);
    // docs/method.md, section 6.3: a new task starts at theta_init.
    Eigen::VectorXd alpha = theta_init;
    int visit = 0;
    for (int p : by_task[t]) {
      Presentation& out = stream[p];
      out.task = static_cast<int>(t);
      out.visit = visit++;
      const auto session = [&] {
        return "session " + std::to_string(p) + " (training task " + std::to_string(t) +
               ", visit " + std::to_string(out.visit) + ")";
      };
      // Alg. 1 line 8: the session's trajectories come from pi_alpha(t).
      for (int i = 0; i < config.session_iterations; ++i) {
        Rng rng = Rng::ForStream(
            config.seed, {StreamIndex(trial), kSessionLabel, StreamIndex(p), StreamIndex(i)});
        const double r =
            AddingWhere([&] { return session() + ", PG iteration " + std::to_string(i); },
                        [&] { return pg.Iterate(alpha, rng); });
        if (i == 0) out.reward_first = r;
        out.reward_last = r;
      }
      Rng hessian_rng =
          Rng::ForStream(config.seed, {StreamIndex(trial), kHessianLabel, StreamIndex(p)});
      out.alpha = alpha;
      out.gamma = AddingWhere([&] { return session() + ", its Gamma"; },
                              [&] { return pg.Hessian(alpha, hessian_rng); });
      if (progress) progress(static_cast<std::uint64_t>(config.session_iterations) + 1);
    }
  });
  return stream;
}

std::vector<double> PgCurve(const ExperimentConfig& config, int trial, CurvePhase phase,
                            int task_index, const Task& task, Eigen::VectorXd theta, int iterations,
                            const std::function<void(std::uint64_t)>& progress) {
  const Domain& domain = GetDomain(config.domain.name);
  const PolicyGradient pg(domain, task, config.pg, config.Rollout());
  const bool learning = phase == CurvePhase::kLearning;
  const std::uint64_t train_label = learning ? kLearningLabel : kWarmStartLabel;
  const std::uint64_t eval_label = learning ? kLearningEvalLabel : kWarmStartEvalLabel;
  std::vector<double> curve;
  curve.reserve(static_cast<std::size_t>(iterations) + 1);
  const auto where = [&](int i) {
    return std::string(learning ? "the learning curve of training task "
                                : "the warm start of test task ") +
           std::to_string(task_index) + ", iteration " + std::to_string(i);
  };
  for (int i = 0;; ++i) {
    Rng eval_rng = Rng::ForStream(
        config.seed, {StreamIndex(trial), eval_label, StreamIndex(task_index), StreamIndex(i)});
    curve.push_back(
        AddingWhere([&] { return where(i); },
                    [&] { return pg.Evaluate(theta, config.evaluation.episodes, eval_rng); }));
    if (progress) progress(1);
    if (i == iterations) break;
    Rng rng = Rng::ForStream(
        config.seed, {StreamIndex(trial), train_label, StreamIndex(task_index), StreamIndex(i)});
    AddingWhere([&] { return where(i); }, [&] { return pg.Iterate(theta, rng); });
  }
  return curve;
}

double ProbeTask(const ExperimentConfig& config, int trial, int task_index, const Task& task,
                 Eigen::VectorXd theta, int iterations,
                 const std::function<void(std::uint64_t)>& progress) {
  const PolicyGradient pg(GetDomain(config.domain.name), task, config.pg, config.Rollout());
  double sum = 0;
  for (int i = 0; i < iterations; ++i) {
    Rng rng = Rng::ForStream(
        config.seed, {StreamIndex(trial), kProbeLabel, StreamIndex(task_index), StreamIndex(i)});
    sum += AddingWhere(
        [&] {
          return "the transferability probe of training task " + std::to_string(task_index) +
                 ", PG iteration " + std::to_string(i);
        },
        [&] { return pg.Iterate(theta, rng); });
  }
  if (progress) progress(static_cast<std::uint64_t>(iterations));
  return iterations > 0 ? sum / iterations : 0.0;
}

double ZeroShotReward(const ExperimentConfig& config, int trial, int task_index, const Task& task,
                      const Eigen::VectorXd& theta) {
  return PgCurve(config, trial, CurvePhase::kWarmStart, task_index, task, theta, 0, nullptr)[0];
}

}  // namespace tadell
