#include "rl/runtime.h"

#include <time.h>

#include <map>

#include "rl/descriptors.h"
#include "results/statistics.h"
#include "rl/trial.h"

namespace tadell {

namespace {

// CPU time of the calling thread, in seconds. The study runs on one thread
// (setup.threads = 1 and one unit at a time), so this is its own compute
// time: time the scheduler gives other processes does not enter it, as it
// enters wall time. (Contention for caches and memory still does.)
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

std::vector<RuntimeRow> RunRuntime(const ExperimentConfig& config, int trial,
                                   const TrialTasks& tasks,
                                   const std::function<void(std::uint64_t)>& progress) {
  const DomainSpec& spec = GetDomain(config.domain.name).spec();
  const int d = spec.policy_dim();
  std::vector<RuntimeRow> rows;
  {
    for (double nd : config.runtime.tasks) {
      const int n = static_cast<int>(nd);
      const std::vector<Task> train(tasks.train.begin(), tasks.train.begin() + n);
      const DescriptorMap descriptors(spec, config.descriptor, train);
      // One presentation per task, in a random order (Fisher-Yates).
      std::vector<int> order(n);
      for (int i = 0; i < n; ++i) order[i] = i;
      Rng rng = Rng::ForStream(config.seed,
                               {StreamIndex(trial), StreamLabel("runtime-order"), StreamIndex(n)});
      for (int i = n - 1; i > 0; --i)
        std::swap(order[i], order[rng.UniformInt(StreamIndex(i + 1))]);

      LearnerSetup setup;
      setup.policy_dim = d;
      setup.descriptor_dim = descriptors.dim();
      setup.descriptor_constant_features = descriptors.constant_features();
      setup.train_tasks = n;
      setup.theta_init = config.pg.ThetaInit(d);
      const std::uint64_t seed =
          Rng::ForStream(config.seed,
                         {StreamIndex(trial), StreamLabel("runtime-learner"), StreamIndex(n)})
              .NextU64();
      setup.seed = [seed](const std::string&) { return seed; };
      setup.threads = 1;
      setup.transfer_probe = [&](int target, const Eigen::VectorXd& theta, int iterations) {
        return ProbeTask(config, trial, target, train[target], theta, iterations, progress);
      };
      std::vector<Eigen::VectorXd> phi;
      for (const Task& t : train) phi.push_back(descriptors.Phi(t));

      // TaDeLL: the sessions (30 PG iterations and Gamma per task) and the updates.
      double t0 = ThreadCpuSeconds();
      const std::vector<Presentation> stream =
          RunSessions(config, trial, train, order, 1, progress);
      MakeLearners({"tadell"}, setup, config.method_options, stream, phi);
      const double tadell_seconds = ThreadCpuSeconds() - t0;

      // Sinapov: transferability of every ordered pair, then the regression.
      t0 = ThreadCpuSeconds();
      MakeLearners({"sinapov"}, setup, config.method_options, stream, phi);
      const double sinapov_seconds = ThreadCpuSeconds() - t0;

      rows.push_back({"tadell", n, trial, tadell_seconds, tadell_seconds / n});
      rows.push_back({"sinapov", n, trial, sinapov_seconds, sinapov_seconds / n});
    }
  }
  return rows;
}

nlohmann::json RuntimeSummary(const std::vector<RuntimeRow>& rows) {
  std::map<std::string, std::map<int, std::vector<double>>> per;
  for (const auto& row : rows) per[row.method][row.n_tasks].push_back(row.seconds_per_task);
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [method, by_n] : per)
    for (const auto& [n, v] : by_n) {
      const MeanSe s = ComputeMeanSe(v);
      out[method][std::to_string(n)] = {
          {"seconds_per_task_mean", s.mean},
          {"seconds_per_task_se", std::isfinite(s.se) ? nlohmann::json(s.se) : nlohmann::json()},
          {"trials", s.n}};
    }
  if (per.count("tadell") && per.count("sinapov")) {
    nlohmann::json ratio = nlohmann::json::object();
    for (const auto& [n, v] : per["tadell"]) {
      if (!per["sinapov"].count(n)) continue;
      ratio[std::to_string(n)] = ComputeMeanSe(per["sinapov"][n]).mean / ComputeMeanSe(v).mean;
    }
    out["sinapov_over_tadell"] = ratio;
  }
  return out;
}

void RegisterRuntime(ExperimentRegistry& registry) {
  ExperimentInfo e;
  e.step = 9;
  e.stage = "runtime (1 thread)";
  e.files = {RuntimeRow::kFile};
  e.work = [](const ExperimentConfig& config, int) {
    std::uint64_t total = 0;
    for (double k : config.runtime.tasks)
      total += static_cast<std::uint64_t>(k * (config.session_iterations + 1) +
                                          k * k * config.method_options.sinapov.pg_iterations);
    return total;
  };
  e.run = [](TrialContext& ctx, Tables& out) {
    out.runtime = RunRuntime(ctx.config, ctx.trial, ctx.tasks, ctx.tick);
  };
  registry.Add("runtime",
               "per-task CPU time of TaDeLL and Sinapov et al. for 5..40 tasks (Figure 2)", e);
}

}  // namespace tadell
