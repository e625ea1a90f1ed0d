#include "experiment/runtime.h"

#include <time.h>

#include <algorithm>
#include <array>
#include <map>

#include "core/parallel.h"
#include "experiment/descriptors.h"
#include "experiment/statistics.h"
#include "experiment/trial.h"

namespace tadell {

namespace {

// CPU time of the calling thread, in seconds. A unit runs on one thread
// (setup.threads = 1 below), so this is the unit's own compute time: units
// running side by side on other cores (--threads N) or other load on the
// machine do not enter it, as they enter wall time.
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

std::vector<RuntimeRow> RunRuntime(const ExperimentConfig& config, int trial,
                                   const TrialTasks& tasks, int threads,
                                   const std::function<void(std::uint64_t)>& progress) {
  const DomainSpec& spec = GetDomain(config.domain.name).spec();
  const int d = spec.policy_dim();
  const std::size_t sizes = config.runtime.tasks.size();
  // Each n is one work item, timed on the thread that runs it; the largest
  // first, so that two threads finish together (Sinapov's work grows like
  // n^2). The rows are kept in the config's order of n.
  std::vector<std::size_t> by_size(sizes);
  for (std::size_t i = 0; i < sizes; ++i) by_size[i] = i;
  std::stable_sort(by_size.begin(), by_size.end(), [&](std::size_t a, std::size_t b) {
    return config.runtime.tasks[a] > config.runtime.tasks[b];
  });
  std::vector<std::array<RuntimeRow, 2>> rows_of(sizes);
  ParallelFor(sizes, threads, [&](std::size_t item) {
    const std::size_t which = by_size[item];
    const int n = static_cast<int>(config.runtime.tasks[which]);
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

    rows_of[which] = {RuntimeRow{"tadell", n, trial, tadell_seconds, tadell_seconds / n},
                      RuntimeRow{"sinapov", n, trial, sinapov_seconds, sinapov_seconds / n}};
  });
  std::vector<RuntimeRow> rows;
  for (const auto& pair : rows_of) rows.insert(rows.end(), pair.begin(), pair.end());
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
  e.stage = "runtime (thread CPU time)";
  e.files = {RuntimeRow::kFile};
  e.work = [](const ExperimentConfig& config, int) {
    std::uint64_t total = 0;
    for (double k : config.runtime.tasks)
      total += static_cast<std::uint64_t>(k * (config.session_iterations + 1) +
                                          k * k * config.method_options.sinapov.pg_iterations);
    return total;
  };
  e.run = [](TrialContext& ctx, Tables& out) {
    out.runtime = RunRuntime(ctx.config, ctx.trial, ctx.tasks, ctx.threads, ctx.tick);
  };
  registry.Add("runtime",
               "per-task CPU time of TaDeLL and Sinapov et al. for 5..40 tasks (Figure 2)", e);
}

}  // namespace tadell
