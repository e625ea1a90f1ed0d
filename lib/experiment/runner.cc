#include "experiment/runner.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "control/lqr.h"
#include "core/check.h"
#include "core/files.h"
#include "core/interrupt.h"
#include "core/parallel.h"
#include "core/progress.h"
#include "core/version.h"
#include "experiment/descriptors.h"
#include "experiment/protocol.h"
#include "experiment/results.h"
#include "experiment/runtime.h"
#include "experiment/studies.h"
#include "experiment/units.h"
#include "learners/learner.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The result files a merge writes (besides config.yaml and meta.json);
// stale copies are removed first, so a result directory never mixes runs.
const char* const kResultFiles[] = {"tasks.csv",   "curves.csv",   "sessions.csv",
                                    "zero_shot.csv", "runtime.csv", "studies.csv",
                                    "policies.csv", "summary.json"};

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
void RemoveStaleResults(const fs::path& dir, bool with_config = false) {
  std::error_code first;
  fs::path first_path;
  auto remove = [&](const fs::path& p, bool all) {
    std::error_code ec;
    if (all)
      fs::remove_all(p, ec);
    else
      fs::remove(p, ec);
    if (ec && !first) {
      first = ec;
      first_path = p;
    }
  };
  for (const char* f : kResultFiles) remove(dir / f, false);
  remove(dir / "models", true);
  if (with_config) remove(dir / "config.yaml", false);
  if (first) throw fs::filesystem_error("cannot remove a stale result file", first_path, first);
}

bool Contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::uint64_t U(int v) { return static_cast<std::uint64_t>(v); }

struct Meta {
  json j;
  fs::path path;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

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

json NewMeta(const ExperimentConfig& config, const RunOptions& options) {
  return {{"tadell_version", Version()},
          {"git_revision", GitRevision()},
          {"build_type", BuildType()},
          {"compiler", Compiler()},
          {"host", HostName()},
          {"command_line", options.command_line},
          {"name", config.name},
          {"seed", config.seed},
          {"threads", options.threads},
          {"config_hash", ConfigHash(config)},
          {"units", CountUnits(config)},
          {"start_time", IsoTime(std::chrono::system_clock::now())},
          {"end_time", nullptr},
          {"wall_seconds", nullptr},
          {"error", nullptr}};
}

// Runs `body`; records completed, interrupted or failed in `meta`.
template <class F>
void WithMeta(Meta& meta, F&& body) {
  meta.Write("running");
  auto record = [&](const std::string& status, const std::string& what) {
    meta.j["error"] = what;
    try {
      meta.Finish(status);
    } catch (const std::exception& e2) {
      spdlog::error("could not record the {} run in {}: {}", status, meta.path.string(), e2.what());
    }
  };
  try {
    body();
    meta.Finish("completed");
  } catch (const Interrupted& e) {
    record("interrupted", e.what());
    throw;
  } catch (const std::exception& e) {
    record("failed", e.what());
    throw;
  }
}

// Which methods get which rows.
struct MethodSets {
  std::vector<std::size_t> curve;  // learning-curve rows on the training tasks
  std::vector<std::size_t> zero;   // a zero-shot policy
  std::vector<std::size_t> warm;   // warm starts: every zero-shot method, and pg (theta_init)
};

MethodSets GetMethodSets(const ExperimentConfig& config) {
  MethodSets s;
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    const MethodInfo& info = Methods().Get(config.methods[m]);
    if (info.learning_curve) s.curve.push_back(m);
    if (info.zero_shot) s.zero.push_back(m);
    if (info.zero_shot || config.methods[m] == "pg") s.warm.push_back(m);
  }
  return s;
}

// Progress is counted in PG iterations (each one a batch of episodes).
std::uint64_t UnitWork(const ExperimentConfig& config, int r) {
  const MethodSets sets = GetMethodSets(config);
  std::uint64_t total = LifelongSchedule(config.seed, r, config.tasks.train).size() *
                        (config.session_iterations + 1ull);
  const std::uint64_t n = U(config.tasks.train);
  for (const auto& m : config.methods)
    if (Methods().Get(m).probes_tasks)
      total += n * n * U(config.method_options.sinapov.pg_iterations);
  if (Contains(config.experiments, "learning"))
    total += sets.curve.size() * n * (config.evaluation.iterations + 1ull);
  if (Contains(config.experiments, "warm_start"))
    total += sets.warm.size() * U(config.tasks.test) * (config.warm_start.iterations + 1ull);
  if (Contains(config.experiments, "runtime"))
    for (double k : config.runtime.tasks)
      total += static_cast<std::uint64_t>(k * (config.session_iterations + 1) +
                                          k * k * config.method_options.sinapov.pg_iterations);
  return total;
}

// The PG curves of one phase (training tasks for kLearning, test tasks for
// kWarmStart) of one trial for `methods`, one parallel unit per (method,
// task), appended to `out` in method order; start(m, t) is the starting policy.
void RunCurves(const ExperimentConfig& config, int r, CurvePhase phase,
               const std::vector<std::string>& methods, const std::vector<Task>& tasks,
               int iterations, int threads,
               const std::function<Eigen::VectorXd(std::size_t, int)>& start,
               const std::function<void(std::uint64_t)>& tick, std::vector<TrialCurves>* out) {
  const std::string phase_name = phase == CurvePhase::kLearning ? "learning" : "warm_start";
  const std::size_t n = tasks.size();
  const std::size_t base = out->size();
  for (const auto& m : methods)
    out->push_back({phase_name, m, std::vector<std::vector<double>>(n)});
  ParallelFor(methods.size() * n, threads, [&](std::size_t unit) {
    const std::size_t c = unit / n;
    const int t = static_cast<int>(unit % n);
    (*out)[base + c].values[t] = PgCurve(config, r, phase, t, tasks[t], start(c, t), iterations, tick);
  });
}

// One unit: trial r of the protocol (SPEC section 5), every method and
// experiment of `config` (already the EffectiveConfig).
TrialResult ComputeTrial(const ExperimentConfig& config, int r, int threads,
                         const std::function<void(std::uint64_t)>& tick, Progress& progress) {
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  const Domain& domain = GetDomain(config.domain.name);
  const DomainSpec& spec = domain.spec();
  const int d = spec.policy_dim();
  const Eigen::VectorXd theta_init = config.pg.ThetaInit(d);
  const MethodSets sets = GetMethodSets(config);
  const bool learning = Contains(config.experiments, "learning");
  const bool zero_shot = Contains(config.experiments, "zero_shot");
  const bool warm_start = Contains(config.experiments, "warm_start");
  const bool feature_subsets = Contains(config.experiments, "feature_subsets");
  const bool train_tasks = Contains(config.experiments, "train_tasks");
  const bool policies = Contains(config.experiments, "policies");
  const std::string trial_label = "trial " + std::to_string(r) + ": ";

  TrialResult out;
  out.trial = r;
  // Steps 1-2: tasks and schedule (cheap, each from its own stream).
  out.tasks = SampleTrialTasks(config, r);
  const std::vector<int> schedule = LifelongSchedule(config.seed, r, config.tasks.train);
  const DescriptorMap descriptors(spec, config.descriptor, out.tasks.train);
  std::vector<Eigen::VectorXd> train_phi, test_phi;
  for (const Task& t : out.tasks.train) train_phi.push_back(descriptors.Phi(t));
  for (const Task& t : out.tasks.test) test_phi.push_back(descriptors.Phi(t));

  // Step 3: the lifelong sessions; the stream is the same for every method.
  auto t0 = Clock::now();
  progress.SetStage(trial_label + "sessions");
  out.stream = RunSessions(config, r, out.tasks.train, schedule, threads, tick);
  out.timings["sessions_seconds"] = seconds_since(t0);

  // The learners consume the stream in schedule order.
  t0 = Clock::now();
  std::vector<std::unique_ptr<Learner>> learners;
  for (const auto& method : config.methods) {
    const MethodInfo& info = Methods().Get(method);
    LearnerContext ctx;
    ctx.policy_dim = d;
    ctx.descriptor_dim = descriptors.dim();
    ctx.train_tasks = config.tasks.train;
    ctx.theta_init = theta_init;
    ctx.seed = LearnerSeed(config.seed, r, method);
    ctx.threads = threads;
    if (info.probes_tasks) {
      // PG on a training task; streams {trial, "probe", target, i} do not
      // depend on the start policy, so warm and scratch runs share them.
      ctx.transfer_probe = [&config, &out, &tick, r](int target, const Eigen::VectorXd& theta,
                                                      int iterations) {
        return ProbeTask(config, r, target, out.tasks.train[target], theta, iterations, tick);
      };
    }
    auto learner = info.make(ctx, config.method_options);
    for (const Presentation& p : out.stream)
      learner->Observe({p.task, p.alpha, p.gamma, train_phi[p.task]});
    learner->Finish();
    if (const auto model = learner->Model()) out.coherence[method] = Coherence(*model, r);
    learners.push_back(std::move(learner));
  }
  out.timings["learners_seconds"] = seconds_since(t0);

  // The model-based reference (SPEC section 7): each task's LQR controller.
  std::vector<Eigen::VectorXd> lqr_train, lqr_test;
  if (config.lqr) {
    for (const Task& t : out.tasks.train) lqr_train.push_back(LqrPolicy(domain, t, config.domain.action_cost));
    for (const Task& t : out.tasks.test) lqr_test.push_back(LqrPolicy(domain, t, config.domain.action_cost));
  }
  auto names = [&](const std::vector<std::size_t>& idx) {
    std::vector<std::string> v;
    for (std::size_t m : idx) v.push_back(config.methods[m]);
    return v;
  };

  // Step 4: learning curves from each method's policy; the LQR reference is
  // measured at iteration 0 only (a fixed controller, not a learner).
  if (learning) {
    t0 = Clock::now();
    progress.SetStage(trial_label + "learning curves");
    RunCurves(config, r, CurvePhase::kLearning, names(sets.curve), out.tasks.train,
              config.evaluation.iterations, threads,
              [&](std::size_t c, int t) { return learners[sets.curve[c]]->Policy(t); }, tick,
              &out.curves);
    if (config.lqr)
      RunCurves(config, r, CurvePhase::kLearning, {"lqr"}, out.tasks.train, 0, threads,
                [&](std::size_t, int t) { return lqr_train[t]; }, tick, &out.curves);
    out.timings["learning_seconds"] = seconds_since(t0);
  }

  // Step 5: zero-shot policies on the test tasks (Alg. 2); pg: theta_init.
  std::vector<std::vector<ZeroShotPolicy>> zs(config.methods.size());
  for (std::size_t m : sets.warm)
    for (int t = 0; t < config.tasks.test; ++t) {
      std::optional<ZeroShotPolicy> z = learners[m]->ZeroShot(test_phi[t]);
      zs[m].push_back(z ? *z : ZeroShotPolicy{Eigen::VectorXd(), theta_init});
    }
  std::vector<double> baseline;  // theta_init's reward on each test task
  if (zero_shot || feature_subsets || train_tasks) {
    t0 = Clock::now();
    progress.SetStage(trial_label + "zero-shot");
    const int n = config.tasks.test;
    baseline.resize(n);
    std::vector<std::string> zs_methods = names(sets.warm);
    if (config.lqr) zs_methods.push_back("lqr");
    std::vector<std::vector<double>> reward(zs_methods.size(), std::vector<double>(n));
    ParallelFor(n, threads, [&](std::size_t unit) {
      const int t = static_cast<int>(unit);
      const Task& task = out.tasks.test[t];
      baseline[t] = ZeroShotReward(config, r, t, task, theta_init);
      if (!zero_shot) return;
      for (std::size_t w = 0; w < sets.warm.size(); ++w)
        reward[w][t] = ZeroShotReward(config, r, t, task, zs[sets.warm[w]][t].theta);
      if (config.lqr) reward.back()[t] = ZeroShotReward(config, r, t, task, lqr_test[t]);
    });
    if (zero_shot)
      for (std::size_t w = 0; w < zs_methods.size(); ++w)
        for (int t = 0; t < n; ++t)
          out.zero_shot.push_back({r, t, zs_methods[w], reward[w][t], reward[w][t] - baseline[t]});
    out.timings["zero_shot_seconds"] = seconds_since(t0);
  }

  // Step 6: PG on the test tasks from each zero-shot policy (pg: theta_init).
  if (warm_start) {
    t0 = Clock::now();
    progress.SetStage(trial_label + "warm starts");
    RunCurves(config, r, CurvePhase::kWarmStart, names(sets.warm), out.tasks.test,
              config.warm_start.iterations, threads,
              [&](std::size_t c, int t) { return zs[sets.warm[c]][t].theta; }, tick, &out.curves);
    if (config.lqr)
      RunCurves(config, r, CurvePhase::kWarmStart, {"lqr"}, out.tasks.test, 0, threads,
                [&](std::size_t, int t) { return lqr_test[t]; }, tick, &out.curves);
    out.timings["warm_start_seconds"] = seconds_since(t0);
  }

  // Step 8: the appendix studies.
  if (feature_subsets || train_tasks) {
    t0 = Clock::now();
    progress.SetStage(trial_label + "appendix studies");
    if (feature_subsets) {
      auto rows = FeatureSubsetStudy(config, r, out.tasks, out.stream, baseline, threads);
      out.studies.insert(out.studies.end(), rows.begin(), rows.end());
    }
    if (train_tasks) {
      auto rows = TrainTasksStudy(config, r, out.tasks, out.stream, baseline, threads);
      out.studies.insert(out.studies.end(), rows.begin(), rows.end());
    }
    out.timings["studies_seconds"] = seconds_since(t0);
  }
  if (policies) {
    auto add = [&](const std::string& split, int t, const std::string& method, const Eigen::VectorXd& th) {
      out.policies.push_back({r, split, t, method, std::vector<double>(th.data(), th.data() + th.size())});
    };
    std::map<int, const Presentation*> latest;
    for (const Presentation& p : out.stream) latest[p.task] = &p;
    for (const auto& [t, p] : latest) add("train", t, "alpha", p->alpha);
    for (std::size_t m : sets.curve)
      if (config.methods[m] != "pg")
        for (int t = 0; t < config.tasks.train; ++t) add("train", t, config.methods[m], learners[m]->Policy(t));
    for (int t = 0; t < config.tasks.train && config.lqr; ++t) add("train", t, "lqr", lqr_train[t]);
    for (std::size_t m : sets.zero)
      for (int t = 0; t < config.tasks.test; ++t) add("test", t, config.methods[m], zs[m][t].theta);
    for (int t = 0; t < config.tasks.test && config.lqr; ++t) add("test", t, "lqr", lqr_test[t]);
  }

  // Step 7: the runtime study, last and on one thread, so nothing else of
  // this process runs while it is timed.
  if (Contains(config.experiments, "runtime")) {
    t0 = Clock::now();
    progress.SetStage(trial_label + "runtime (1 thread)");
    out.runtime = RunRuntime(config, r, out.tasks, tick);
    out.timings["runtime_seconds"] = seconds_since(t0);
  }

  // Saved models of the dictionary learners, reports of the others.
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    const std::string file = config.methods[m] + "_trial" + std::to_string(r) + ".json";
    const bool has_zs = !zs[m].empty();
    if (const auto model = learners[m]->Model()) {
      out.models.emplace_back(file, ModelJson(config.methods[m], r, *model, out.stream, train_phi,
                                              test_phi, has_zs ? &zs[m] : nullptr));
    } else if (json report = learners[m]->Report(); !report.is_null()) {
      report["method"] = config.methods[m];
      report["trial"] = r;
      if (has_zs) {
        json test = json::array();
        for (std::size_t t = 0; t < zs[m].size(); ++t) test.push_back({{"task", t}, {"source", zs[m][t].source}});
        report["test"] = test;
      }
      out.models.emplace_back(file, report);
    }
  }
  return out;
}

// Everything a run writes, assembled from its units in trial order.
struct RunData {
  std::vector<TrialTasks> tasks;
  std::vector<std::vector<Presentation>> streams;
  std::vector<CurveSet> curves;
  std::vector<ZeroShotRow> zero_shot;
  std::vector<RuntimeRow> runtime;
  std::vector<StudyRow> studies;
  std::vector<PolicyRow> policies;
  json coherence = json::object();  // method -> per-trial M(L), M(D), M(K)
  std::vector<std::pair<std::string, json>> models;
  json timings = json::object();    // summed over units
};

// Rows of every unit, grouped by key (in unit 0's first-seen key order),
// then by trial: the order a single in-memory run used.
template <class Row, class Key>
std::vector<Row> Regroup(const std::vector<TrialResult>& units, std::vector<Row> TrialResult::*rows,
                         Key key) {
  using K = decltype(key(std::declval<const Row&>()));
  std::vector<K> order;
  for (const auto& u : units)
    for (const Row& row : u.*rows)
      if (std::find(order.begin(), order.end(), key(row)) == order.end()) order.push_back(key(row));
  std::vector<Row> out;
  for (const K& k : order)
    for (const auto& u : units)
      for (const Row& row : u.*rows)
        if (key(row) == k) out.push_back(row);
  return out;
}

RunData MergeUnits(std::vector<TrialResult> units) {
  RunData data;
  if (units.empty()) return data;
  for (const auto& u : units) {
    data.tasks.push_back(u.tasks);
    data.streams.push_back(u.stream);
    data.runtime.insert(data.runtime.end(), u.runtime.begin(), u.runtime.end());
    for (const auto& [file, model] : u.models) data.models.emplace_back(file, model);
    for (const auto& [k, v] : u.timings.items())
      data.timings[k] = data.timings.value(k, 0.0) + v.get<double>();
  }
  for (std::size_t k = 0; k < units[0].curves.size(); ++k) {
    CurveSet c{units[0].curves[k].phase, units[0].curves[k].method, {}};
    for (const auto& u : units) {
      TADELL_CHECK_MSG(k < u.curves.size() && u.curves[k].phase == c.phase && u.curves[k].method == c.method,
                   "unit " + std::to_string(u.trial) + " has other curves than unit 0");
      c.values.push_back(u.curves[k].values);
    }
    data.curves.push_back(std::move(c));
  }
  data.zero_shot = Regroup(units, &TrialResult::zero_shot, [](const ZeroShotRow& z) { return z.method; });
  data.studies = Regroup(units, &TrialResult::studies, [](const StudyRow& s) {
    return s.study + "\n" + s.variant + "\n" + s.method;
  });
  data.policies = Regroup(units, &TrialResult::policies,
                          [](const PolicyRow& p) { return p.split + "\n" + p.method; });
  for (const auto& [method, _] : units[0].coherence.items()) {
    json per_trial = json::array();
    for (const auto& u : units) per_trial.push_back(u.coherence.at(method));
    data.coherence[method] = per_trial;
  }
  return data;
}

void WriteResults(const fs::path& dir, const ExperimentConfig& config, const RunData& data, Meta& meta) {
  RemoveStaleResults(dir);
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
  if (Contains(config.experiments, "runtime")) WriteFileAtomic(dir / "runtime.csv", RuntimeCsv(data.runtime));
  if (Contains(config.experiments, "feature_subsets") || Contains(config.experiments, "train_tasks"))
    WriteFileAtomic(dir / "studies.csv", StudiesCsv(data.studies));
  if (Contains(config.experiments, "policies"))
    WriteFileAtomic(dir / "policies.csv", PoliciesCsv(spec, data.policies));
  json summary = Summary(config.name, config.domain.name, config.trials, data.curves, data.zero_shot,
                         config.seed);
  summary["coherence"] = data.coherence;
  if (!data.studies.empty()) summary["studies"] = StudiesSummary(data.studies);
  WriteFileAtomic(dir / "summary.json", DumpJson(summary));
  if (!data.runtime.empty()) meta.j["runtime"] = RuntimeSummary(data.runtime);
  meta.j["timings"] = data.timings;
}

// Leftover temporary files of the atomic writes of a killed process
// (`<file>.tmp.<pid>`), which are never read as results or units. Only the
// files this process may write are cleaned: with `shard` set, its own units
// and shard record and the result files (which no shard writes), so
// concurrent shards of a shared directory keep their in-flight files.
void RemoveTemporaries(const fs::path& dir, const std::set<int>& mine, bool sharded,
                       const std::string& shard_record) {
  auto is_tmp_of = [](const std::string& name, const std::string& file) {
    return name.rfind(file + ".tmp.", 0) == 0;
  };
  auto clean = [&](const fs::path& d, const std::function<bool(const std::string&)>& ours) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) return;
    std::vector<fs::path> doomed;
    for (const auto& e : fs::directory_iterator(d, ec))
      if (ours(e.path().filename().string())) doomed.push_back(e.path());
    for (const auto& p : doomed) fs::remove(p, ec);
  };
  clean(dir, [&](const std::string& name) {
    for (const char* f : kResultFiles)
      if (is_tmp_of(name, f)) return true;
    return is_tmp_of(name, "meta.json") || (!sharded && is_tmp_of(name, "config.yaml"));
  });
  clean(dir / "models", [](const std::string& name) { return name.find(".tmp.") != std::string::npos; });
  clean(dir / "units", [&](const std::string& name) {
    for (int u : mine)
      if (is_tmp_of(name, "trial" + std::to_string(u) + ".json")) return true;
    return false;
  });
  if (sharded) clean(dir / "shards", [&](const std::string& name) { return is_tmp_of(name, shard_record); });
}

}  // namespace

int CountUnits(const ExperimentConfig& config) { return config.trials; }

void RunExperiment(const ExperimentConfig& config, const RunOptions& options) {
  TADELL_CHECK_MSG(options.shard_count >= 1 && options.shard_index >= 0 &&
                   options.shard_index < options.shard_count,
               "--shard I/N needs 0 <= I < N");
  const fs::path dir(options.out_dir);
  fs::create_directories(dir);
  const bool sharded = options.shard_count > 1;
  const std::string hash = ConfigHash(config);
  const int n_units = CountUnits(config);
  std::vector<int> mine;
  for (int u = options.shard_index; u < n_units; u += options.shard_count) mine.push_back(u);

  Meta meta;
  const std::string shard_name = std::to_string(options.shard_index) + "-of-" + std::to_string(options.shard_count);
  if (sharded) {
    fs::create_directories(dir / "shards");
    meta.path = dir / "shards" / (shard_name + ".json");
  } else {
    meta.path = dir / "meta.json";
  }
  meta.j = NewMeta(config, options);
  meta.j["shard"] = sharded ? json(std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count)) : json();
  meta.j["resume"] = options.resume;
  meta.j["units_computed"] = json::array();
  meta.j["units_reused"] = json::array();
  // Written first, so an older run's `completed` never outlives this run.
  WithMeta(meta, [&] {
    // A new run of this directory: no result file of an older run survives,
    // nor (without --resume) any of this process's units.
    // (A fresh whole run also drops the old config.yaml; shards and resumes
    // rewrite the same one.)
    RemoveStaleResults(dir, /*with_config=*/!sharded && !options.resume);
    if (sharded) {
      std::error_code ec;
      fs::remove(dir / "meta.json", ec);
    }
    RemoveTemporaries(dir, std::set<int>(mine.begin(), mine.end()), sharded, shard_name + ".json");
    if (!options.resume) {
      std::error_code ec;
      if (!sharded) {
        fs::remove_all(dir / "units", ec);
      } else {
        for (int u : mine) fs::remove(UnitPath(dir, u), ec);
      }
    }
    WriteFileAtomic(dir / "config.yaml", ResolvedYaml(config));

    std::vector<int> todo;
    for (int u : mine) {
      std::string mismatch;
      if (options.resume && ReadUnit(dir, u, hash, &mismatch)) {
        meta.j["units_reused"].push_back(u);
        continue;
      }
      if (!mismatch.empty()) spdlog::warn("recomputing unit {}: {}", u, mismatch);
      todo.push_back(u);
    }
    if (options.resume)
      spdlog::info("resume: {} of {} units complete, {} to run", mine.size() - todo.size(), mine.size(),
                   todo.size());

    const ExperimentConfig effective = EffectiveConfig(config);
    std::uint64_t total = 0;
    for (int u : todo) total += UnitWork(effective, u);
    {
      Progress progress(config.name, total, options.progress);
      auto tick = [&progress](std::uint64_t n) {
        progress.Add(n);
        ThrowIfInterrupted();
      };
      for (int u : todo) {
        ThrowIfInterrupted();
        const TrialResult result = ComputeTrial(effective, u, std::max(1, options.threads), tick, progress);
        WriteUnit(dir, result, hash);
        meta.j["units_computed"].push_back(u);
        meta.Write("running");
      }
      progress.Finish();
    }
    if (sharded) return;
    // The merge reads the units back from their files, exactly as `tadell
    // merge` does, so every way of running gives the same bytes.
    std::vector<TrialResult> units;
    for (int u = 0; u < n_units; ++u) {
      std::optional<TrialResult> r = ReadUnit(dir, u, hash);
      TADELL_CHECK_MSG(r.has_value(), "unit " + std::to_string(u) + " vanished from " + dir.string());
      units.push_back(std::move(*r));
    }
    WriteResults(dir, effective, MergeUnits(std::move(units)), meta);
  });
}

void MergeRuns(const std::vector<std::string>& dirs, const std::string& out_dir, const RunOptions& options) {
  if (dirs.empty()) throw InputError("merge: name at least one run directory");
  auto load = [](const fs::path& d) {
    const fs::path file = d / "config.yaml";
    std::error_code ec;
    if (!fs::exists(file, ec))
      throw InputError(d.string() + " is not a run directory: it has no config.yaml");
    return LoadExperimentConfig(file.string(), {});
  };
  const ExperimentConfig config = load(dirs[0]);
  const std::string hash = ConfigHash(config);
  for (std::size_t i = 1; i < dirs.size(); ++i)
    if (ConfigHash(load(dirs[i])) != hash)
      throw InputError(dirs[i] + "/config.yaml differs from " + dirs[0] +
                       "/config.yaml: units of different configs cannot be merged");
  const int n_units = CountUnits(config);
  std::vector<TrialResult> units;
  std::vector<std::string> missing, notes;
  json sources = json::array();
  for (int u = 0; u < n_units; ++u) {
    std::optional<TrialResult> found;
    for (const auto& d : dirs) {
      std::string mismatch;
      found = ReadUnit(d, u, hash, &mismatch);
      if (!mismatch.empty()) notes.push_back(mismatch);
      if (found) {
        sources.push_back(d);
        break;
      }
    }
    if (found)
      units.push_back(std::move(*found));
    else
      missing.push_back(std::to_string(u));
  }
  if (!missing.empty()) {
    std::string list;
    for (const auto& m : missing) list += (list.empty() ? "" : ", ") + m;
    std::string msg = "merge: " + std::to_string(missing.size()) + " of " + std::to_string(n_units) +
                      " units are missing (" + list + "); run them with `tadell run CONFIG --resume DIR`"
                      " or the missing --shard";
    for (const auto& n : notes) msg += "\n  " + n;
    throw InputError(msg);
  }
  const fs::path out = out_dir.empty() ? fs::path(dirs[0]) : fs::path(out_dir);
  fs::create_directories(out);
  Meta meta;
  meta.path = out / "meta.json";
  meta.j = NewMeta(config, options);
  meta.j["merged_from"] = dirs;
  meta.j["unit_sources"] = sources;
  WithMeta(meta, [&] {
    RemoveTemporaries(out, {}, /*sharded=*/false, "");
    WriteFileAtomic(out / "config.yaml", ResolvedYaml(config));
    WriteResults(out, EffectiveConfig(config), MergeUnits(std::move(units)), meta);
  });
}

}  // namespace tadell
