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
#include "experiment/protocol.h"
#include "experiment/results.h"
#include "learners/learner.h"

namespace tadell {

namespace fs = std::filesystem;

namespace {

// Files a run writes; stale copies are removed before a run starts so a
// failed run never sits beside an older run's results.
const char* const kResultFiles[] = {"config.yaml", "tasks.csv", "curves.csv", "sessions.csv",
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
};

RunData Compute(const ExperimentConfig& config, const RunOptions& options, nlohmann::json& timings) {
  const Domain& domain = GetDomain(config.domain.name);
  const DomainSpec& spec = domain.spec();
  const int trials = config.trials;
  const int threads = std::max(1, options.threads);
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };

  RunData data;
  // Steps 1-2: tasks and schedules (cheap, serial, each from its own stream).
  for (int r = 0; r < trials; ++r) {
    data.tasks.push_back(SampleTrialTasks(config, r));
    data.schedules.push_back(LifelongSchedule(config.seed, r, config.tasks.train));
  }

  // Progress is counted in PG iterations (each one a batch of episodes).
  std::uint64_t total = 0;
  for (const auto& s : data.schedules) total += s.size() * (config.session_iterations + 1ull);
  const bool learning = Contains(config.experiments, "learning");
  if (learning)
    total += static_cast<std::uint64_t>(trials) * config.methods.size() * config.tasks.train *
             (config.evaluation.iterations + 1ull);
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
  const int d = spec.policy_dim();
  std::vector<std::vector<std::unique_ptr<Learner>>> learners(config.methods.size());
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    const MethodInfo& info = Methods().Get(config.methods[m]);
    for (int r = 0; r < trials; ++r) {
      LearnerContext ctx;
      ctx.policy_dim = d;
      ctx.descriptor_dim = static_cast<int>(spec.params.size());
      ctx.train_tasks = config.tasks.train;
      ctx.theta_init = config.pg.ThetaInit(d);
      ctx.seed = Rng::ForStream(config.seed, {static_cast<std::uint64_t>(r), StreamLabel("method"),
                                              StreamLabel(config.methods[m])})
                     .NextU64();
      auto learner = info.make(ctx);
      const Eigen::VectorXd no_phi;
      for (const Presentation& p : data.streams[r])
        learner->Observe({p.task, p.alpha, p.gamma, no_phi});
      learner->Finish();
      learners[m].push_back(std::move(learner));
    }
  }
  timings["learners_seconds"] = seconds_since(t0);

  // Step 4: learning curves from each method's policy, one unit per
  // (method, trial, task).
  if (learning) {
    t0 = Clock::now();
    progress.SetStage("learning curves");
    const std::size_t methods = config.methods.size();
    const std::size_t per_method = static_cast<std::size_t>(trials) * config.tasks.train;
    for (const auto& name : config.methods) {
      CurveSet c{"learning", name, {}};
      c.values.assign(trials, std::vector<std::vector<double>>(config.tasks.train));
      data.curves.push_back(std::move(c));
    }
    const std::size_t base = data.curves.size() - methods;
    ParallelFor(methods * per_method, threads, [&](std::size_t unit) {
      const std::size_t m = unit / per_method;
      const int r = static_cast<int>((unit % per_method) / config.tasks.train);
      const int t = static_cast<int>(unit % config.tasks.train);
      data.curves[base + m].values[r][t] = LearningCurve(
          config, r, t, data.tasks[r].train[t], learners[m][r]->Policy(t), tick);
    });
    timings["learning_seconds"] = seconds_since(t0);
  }
  progress.Finish();
  return data;
}

}  // namespace

void RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  const fs::path dir(options.out_dir);
  fs::create_directories(dir);
  for (const char* f : kResultFiles) fs::remove(dir / f);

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
  meta.Write("running");
  try {
    WriteFileAtomic(dir / "config.yaml", ResolvedYaml(config));
    nlohmann::json timings = nlohmann::json::object();
    const RunData data = Compute(config, options, timings);
    const DomainSpec& spec = GetDomain(config.domain.name).spec();
    WriteFileAtomic(dir / "tasks.csv", TasksCsv(spec, data.tasks));
    WriteFileAtomic(dir / "sessions.csv", SessionsCsv(data.streams));
    WriteFileAtomic(dir / "curves.csv", CurvesCsv(data.curves));
    WriteFileAtomic(dir / "summary.json",
                    DumpJson(Summary(config.name, config.domain.name, config.trials, data.curves)));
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
