#include "experiment/runner.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "core/files.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "core/version.h"
#include "experiment/descriptors.h"
#include "experiment/protocol.h"
#include "experiment/results.h"
#include "experiment/runtime.h"
#include "learners/learner.h"

namespace tadell {

namespace fs = std::filesystem;

namespace {

// Files a run writes; stale copies are removed before a run starts so a
// failed run never sits beside an older run's results.
const char* const kResultFiles[] = {"config.yaml", "tasks.csv",     "curves.csv",
                                    "sessions.csv", "zero_shot.csv", "runtime.csv",
                                    "summary.json"};

std::string IsoTime(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string HostName() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof(buf) - 1) != 0) return "unknown";
  return buf;
}

// Removes every stale result file it can, then reports the first it could
// not: a failed run then leaves as little of an older run as possible, and
// the error lands in meta.json rather than before it is written.
void RemoveStaleResults(const fs::path& dir) {
  std::error_code first;
  fs::path first_path;
  for (const char* f : kResultFiles) {
    std::error_code ec;
    fs::remove(dir / f, ec);
    if (ec && !first) {
      first = ec;
      first_path = dir / f;
    }
  }
  std::error_code ec;
  fs::remove_all(dir / "models", ec);
  if (ec && !first) {
    first = ec;
    first_path = dir / "models";
  }
  if (first) throw fs::filesystem_error("cannot remove a stale result file", first_path, first);
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

struct Meta {
  nlohmann::json j;
  fs::path path;
  std::chrono::steady_clock::time_point start;

  void Write(const std::string& status) {
    j["status"] = status;
    WriteFileAtomic(path, DumpJson(j));
  }
  void Finish(const std::string& status) {
    j["end_time"] = IsoTime(std::chrono::system_clock::now());
    j["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Write(status);
  }
};

// Everything a run computes, before any of it is written.
struct RunData {
  std::vector<TrialTasks> tasks;
  std::vector<std::vector<int>> schedules;
  std::vector<std::vector<Presentation>> streams;
  std::vector<CurveSet> curves;
  std::vector<ZeroShotRow> zero_shot;
  std::vector<RuntimeRow> runtime;
  nlohmann::json coherence = nlohmann::json::object();  // method -> per-trial M(L), M(D), M(K)
  std::vector<std::pair<std::string, nlohmann::json>> models;  // file name -> model
};

// The PG curves of one phase (training tasks for kLearning, test tasks for
// kWarmStart) for `methods`, one unit per (method, trial, task), appended to
// `curves` in method order; start(m, r, t) is the starting policy.
void RunCurves(const ExperimentConfig& config, CurvePhase phase,
               const std::vector<std::size_t>& methods, const std::vector<TrialTasks>& tasks,
               int iterations, int threads,
               const std::function<Eigen::VectorXd(std::size_t, int, int)>& start,
               const std::function<void(std::uint64_t)>& tick, std::vector<CurveSet>* curves) {
  const bool learning = phase == CurvePhase::kLearning;
  const int trials = static_cast<int>(tasks.size());
  const int n = learning ? config.tasks.train : config.tasks.test;
  const std::size_t per_method = static_cast<std::size_t>(trials) * n;
  const std::size_t base = curves->size();
  for (std::size_t m : methods) {
    CurveSet c{learning ? "learning" : "warm_start", config.methods[m], {}};
    c.values.assign(trials, std::vector<std::vector<double>>(n));
    curves->push_back(std::move(c));
  }
  ParallelFor(methods.size() * per_method, threads, [&](std::size_t unit) {
    const std::size_t c = unit / per_method;
    const int r = static_cast<int>((unit % per_method) / n);
    const int t = static_cast<int>(unit % n);
    const Task& task = learning ? tasks[r].train[t] : tasks[r].test[t];
    (*curves)[base + c].values[r][t] =
        PgCurve(config, r, phase, t, task, start(methods[c], r, t), iterations, tick);
  });
}

// The stream root of a learner: its own, so its random draws (initial bases,
// column redraws) depend on nothing else.
std::uint64_t LearnerSeed(std::uint64_t seed, int trial, const std::string& method) {
  return Rng::ForStream(seed, {static_cast<std::uint64_t>(trial), StreamLabel("method"),
                               StreamLabel(method)})
      .NextU64();
}

RunData Compute(const ExperimentConfig& config, const RunOptions& options, nlohmann::json& timings) {
  const Domain& domain = GetDomain(config.domain.name);
  const DomainSpec& spec = domain.spec();
  const int trials = config.trials;
  const int threads = std::max(1, options.threads);
  const int d = spec.policy_dim();
  const Eigen::VectorXd theta_init = config.pg.ThetaInit(d);
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };

  RunData data;
  // Steps 1-2: tasks and schedules (cheap, serial, each from its own stream).
  std::vector<DescriptorMap> descriptors;
  for (int r = 0; r < trials; ++r) {
    data.tasks.push_back(SampleTrialTasks(config, r));
    data.schedules.push_back(LifelongSchedule(config.seed, r, config.tasks.train));
    descriptors.emplace_back(spec, config.descriptor, data.tasks[r].train);
  }
  auto phis = [&](int r, const std::vector<Task>& tasks) {
    std::vector<Eigen::VectorXd> out;
    for (const Task& t : tasks) out.push_back(descriptors[r].Phi(t));
    return out;
  };

  // Methods with a zero-shot policy, and those whose warm starts are run:
  // every zero-shot method, and pg (from theta_init) when it is listed.
  std::vector<std::size_t> zero_shot_methods, warm_methods;
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    const bool zs = Methods().Get(config.methods[m]).zero_shot;
    if (zs) zero_shot_methods.push_back(m);
    if (zs || config.methods[m] == "pg") warm_methods.push_back(m);
  }
  const bool learning = Contains(config.experiments, "learning");
  const bool zero_shot = Contains(config.experiments, "zero_shot");
  const bool warm_start = Contains(config.experiments, "warm_start");

  // Progress is counted in PG iterations (each one a batch of episodes).
  std::uint64_t total = 0;
  for (const auto& s : data.schedules) total += s.size() * (config.session_iterations + 1ull);
  const std::uint64_t tr = static_cast<std::uint64_t>(trials);
  std::vector<std::size_t> curve_methods;  // methods with learning-curve rows
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    const MethodInfo& info = Methods().Get(config.methods[m]);
    if (info.learning_curve) curve_methods.push_back(m);
    if (info.probes_tasks) {
      const std::uint64_t n = static_cast<std::uint64_t>(config.tasks.train);
      total += tr * n * n * static_cast<std::uint64_t>(config.method_options.sinapov.pg_iterations);
    }
  }
  if (learning)
    total += tr * curve_methods.size() * config.tasks.train * (config.evaluation.iterations + 1ull);
  if (warm_start)
    total += tr * warm_methods.size() * config.tasks.test * (config.warm_start.iterations + 1ull);
  if (Contains(config.experiments, "runtime"))
    for (double n : config.runtime.tasks)
      total += tr * static_cast<std::uint64_t>(
                        n * (config.session_iterations + 1) +
                        n * n * config.method_options.sinapov.pg_iterations);
  Progress progress(config.name, total, options.progress);
  auto tick = [&progress](std::uint64_t n) { progress.Add(n); };

  // Step 3: the lifelong sessions; the stream is the same for every method.
  auto t0 = Clock::now();
  progress.SetStage("sessions");
  data.streams.resize(trials);
  for (int r = 0; r < trials; ++r)
    data.streams[r] = RunSessions(config, r, data.tasks[r].train, data.schedules[r], threads, tick);
  timings["sessions_seconds"] = seconds_since(t0);

  // The learners consume each trial's stream in schedule order.
  t0 = Clock::now();
  std::vector<std::vector<std::unique_ptr<Learner>>> learners(config.methods.size());
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    const MethodInfo& info = Methods().Get(config.methods[m]);
    nlohmann::json per_trial = nlohmann::json::array();
    for (int r = 0; r < trials; ++r) {
      LearnerContext ctx;
      ctx.policy_dim = d;
      ctx.descriptor_dim = descriptors[r].dim();
      ctx.train_tasks = config.tasks.train;
      ctx.theta_init = theta_init;
      ctx.seed = LearnerSeed(config.seed, r, config.methods[m]);
      ctx.threads = threads;
      if (info.probes_tasks) {
        // PG on a training task; streams {trial, "probe", target, i} do not
        // depend on the start policy, so warm and scratch runs share them.
        ctx.transfer_probe = [&config, &data, &tick, r](int target, const Eigen::VectorXd& theta,
                                                         int iterations) {
          return ProbeTask(config, r, target, data.tasks[r].train[target], theta, iterations, tick);
        };
      }
      auto learner = info.make(ctx, config.method_options);
      const std::vector<Eigen::VectorXd> phi = phis(r, data.tasks[r].train);
      for (const Presentation& p : data.streams[r])
        learner->Observe({p.task, p.alpha, p.gamma, phi[p.task]});
      learner->Finish();
      if (const auto model = learner->Model()) per_trial.push_back(Coherence(*model, r));
      learners[m].push_back(std::move(learner));
    }
    if (!per_trial.empty()) data.coherence[config.methods[m]] = per_trial;
  }
  timings["learners_seconds"] = seconds_since(t0);

  // Step 4: learning curves from each method's policy, one unit per
  // (method, trial, task).
  if (learning) {
    t0 = Clock::now();
    progress.SetStage("learning curves");
    RunCurves(config, CurvePhase::kLearning, curve_methods, data.tasks,
              config.evaluation.iterations, threads,
              [&](std::size_t m, int r, int t) { return learners[m][r]->Policy(t); }, tick,
              &data.curves);
    timings["learning_seconds"] = seconds_since(t0);
  }

  // Step 5: zero-shot policies on the test tasks (Alg. 2).
  // zs[m][r][t]: method m's zero-shot policy of test task t, theta_init for pg.
  std::vector<std::vector<std::vector<ZeroShotPolicy>>> zs(config.methods.size());
  std::vector<std::vector<Eigen::VectorXd>> test_phi(trials);
  for (int r = 0; r < trials; ++r) test_phi[r] = phis(r, data.tasks[r].test);
  for (std::size_t m : warm_methods) {
    zs[m].resize(trials);
    for (int r = 0; r < trials; ++r)
      for (int t = 0; t < config.tasks.test; ++t) {
        std::optional<ZeroShotPolicy> z = learners[m][r]->ZeroShot(test_phi[r][t]);
        zs[m][r].push_back(z ? *z : ZeroShotPolicy{Eigen::VectorXd(), theta_init});
      }
  }
  if (zero_shot) {
    t0 = Clock::now();
    progress.SetStage("zero-shot");
    const std::size_t n = static_cast<std::size_t>(trials) * config.tasks.test;
    std::vector<double> baseline(n);
    std::vector<std::vector<double>> reward(warm_methods.size(), std::vector<double>(n));
    ParallelFor(n, threads, [&](std::size_t unit) {
      const int r = static_cast<int>(unit / config.tasks.test);
      const int t = static_cast<int>(unit % config.tasks.test);
      const Task& task = data.tasks[r].test[t];
      baseline[unit] = ZeroShotReward(config, r, t, task, theta_init);
      for (std::size_t w = 0; w < warm_methods.size(); ++w)
        reward[w][unit] = ZeroShotReward(config, r, t, task, zs[warm_methods[w]][r][t].theta);
    });
    for (std::size_t w = 0; w < warm_methods.size(); ++w)
      for (std::size_t unit = 0; unit < n; ++unit)
        data.zero_shot.push_back({static_cast<int>(unit / config.tasks.test),
                                  static_cast<int>(unit % config.tasks.test),
                                  config.methods[warm_methods[w]], reward[w][unit],
                                  reward[w][unit] - baseline[unit]});
    timings["zero_shot_seconds"] = seconds_since(t0);
  }

  // Step 6: PG on the test tasks from each zero-shot policy (pg: theta_init).
  if (warm_start) {
    t0 = Clock::now();
    progress.SetStage("warm starts");
    RunCurves(config, CurvePhase::kWarmStart, warm_methods, data.tasks,
              config.warm_start.iterations, threads,
              [&](std::size_t m, int r, int t) { return zs[m][r][t].theta; }, tick, &data.curves);
    timings["warm_start_seconds"] = seconds_since(t0);
  }
  // Step 7: the runtime study, last and on one thread, so nothing else runs
  // while it is timed.
  if (Contains(config.experiments, "runtime")) {
    t0 = Clock::now();
    progress.SetStage("runtime (1 thread)");
    data.runtime = RunRuntime(config, data.tasks, tick);
    timings["runtime_seconds"] = seconds_since(t0);
  }
  progress.Finish();

  // Saved models of the dictionary learners (docs/results.md).
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    for (int r = 0; r < trials; ++r) {
      const std::string file = config.methods[m] + "_trial" + std::to_string(r) + ".json";
      const bool has_zs = !zs[m].empty();
      if (const auto model = learners[m][r]->Model()) {
        data.models.emplace_back(
            file, ModelJson(config.methods[m], r, *model, data.streams[r],
                            phis(r, data.tasks[r].train), test_phi[r], has_zs ? &zs[m][r] : nullptr));
      } else if (nlohmann::json report = learners[m][r]->Report(); !report.is_null()) {
        report["method"] = config.methods[m];
        report["trial"] = r;
        if (has_zs) {
          nlohmann::json test = nlohmann::json::array();
          for (std::size_t t = 0; t < zs[m][r].size(); ++t)
            test.push_back({{"task", t}, {"source", zs[m][r][t].source}});
          report["test"] = test;
        }
        data.models.emplace_back(file, report);
      }
    }
  }
  return data;
}

}  // namespace

void RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  const fs::path dir(options.out_dir);
  fs::create_directories(dir);

  Meta meta;
  meta.path = dir / "meta.json";
  meta.start = std::chrono::steady_clock::now();
  meta.j = {{"tadell_version", Version()},
            {"git_revision", GitRevision()},
            {"build_type", BuildType()},
            {"compiler", Compiler()},
            {"host", HostName()},
            {"command_line", options.command_line},
            {"name", config.name},
            {"seed", config.seed},
            {"threads", options.threads},
            {"start_time", IsoTime(std::chrono::system_clock::now())},
            {"end_time", nullptr},
            {"wall_seconds", nullptr},
            {"error", nullptr}};
  // Written first, so an older run's `completed` never outlives this run.
  meta.Write("running");
  try {
    RemoveStaleResults(dir);
    WriteFileAtomic(dir / "config.yaml", ResolvedYaml(config));
    nlohmann::json timings = nlohmann::json::object();
    const RunData data = Compute(EffectiveConfig(config), options, timings);
    const DomainSpec& spec = GetDomain(config.domain.name).spec();
    WriteFileAtomic(dir / "tasks.csv", TasksCsv(spec, data.tasks));
    WriteFileAtomic(dir / "sessions.csv", SessionsCsv(data.streams));
    WriteFileAtomic(dir / "curves.csv", CurvesCsv(data.curves));
    if (Contains(config.experiments, "zero_shot"))
      WriteFileAtomic(dir / "zero_shot.csv", ZeroShotCsv(data.zero_shot));
    if (!data.models.empty()) {
      fs::create_directories(dir / "models");
      for (const auto& [file, model] : data.models) WriteFileAtomic(dir / "models" / file, DumpJson(model));
    }
    if (Contains(config.experiments, "runtime"))
      WriteFileAtomic(dir / "runtime.csv", RuntimeCsv(data.runtime));
    nlohmann::json summary = Summary(config.name, config.domain.name, config.trials, data.curves);
    summary["zero_shot"] = ZeroShotSummary(data.zero_shot);
    summary["coherence"] = data.coherence;
    if (!data.runtime.empty()) meta.j["runtime"] = RuntimeSummary(data.runtime);
    WriteFileAtomic(dir / "summary.json", DumpJson(summary));
    meta.j["timings"] = timings;
    meta.Finish("completed");
  } catch (const std::exception& e) {
    meta.j["error"] = e.what();
    try {
      meta.Finish("failed");
    } catch (const std::exception& e2) {
      spdlog::error("could not record the failure in {}: {}", meta.path.string(), e2.what());
    }
    throw;
  }
}

}  // namespace tadell
