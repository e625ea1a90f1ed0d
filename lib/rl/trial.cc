#include "rl/trial.h"

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <set>

#include <spdlog/spdlog.h>

#include "control/lqr.h"
#include "core/check.h"
#include "core/finite.h"
#include "core/format.h"
#include "core/parallel.h"
#include "rl/experiment.h"
#include "rl/models.h"
#include "learners/method_options.h"

namespace tadell {

namespace {

bool Selected(const ExperimentConfig& config, const std::string& experiment) {
  return std::find(config.experiments.begin(), config.experiments.end(), experiment) !=
         config.experiments.end();
}

// The k of a tunable method's options (nullopt for methods without a basis).
std::optional<int> MethodBasisSize(const MethodInfo& info, const MethodOptions& options) {
  if (!info.tunable()) return std::nullopt;
  MethodOptions copy = options;  // tuned_options hands out a mutable pointer
  return info.tuned_options(copy)->k;
}

// Each warning once per process (by `id`): a run's trials, tune's grid
// points and the studies would otherwise repeat it.
void WarnOncePerProcess(const std::string& id, const std::string& warning) {
  static std::mutex mutex;
  static std::set<std::string> warned;
  std::lock_guard<std::mutex> lock(mutex);
  if (warned.insert(id).second) spdlog::warn("warning: {}", warning);
}

// Throws InputError when `method`'s k is above the limit; warns when it is
// above d.
void CheckBasisSize(const std::string& method, const MethodOptions& options, int d,
                    const std::string& domain) {
  const MethodInfo& info = Methods().Get(method);
  const std::optional<int> k = MethodBasisSize(info, options);
  if (!k) return;
  const std::string key = info.options_section + ".k";
  if (std::string error = BasisSizeError(key, *k, d, domain); !error.empty())
    throw InputError(error);
  if (std::string warning = BasisSizeWarning(key, *k, d, domain); !warning.empty())
    WarnOncePerProcess(key + "=" + std::to_string(*k) + "/" + std::to_string(d), warning);
}

// Fills in the subject (when no layer below named one), the trial and the
// likely causes of a divergence of trial `trial`.
void ExplainDivergence(DivergenceError& e, const ExperimentConfig& config, int trial) {
  e.SetSubject("PG");
  e.SetTrial(trial);
  e.SetCauses(LikelyDivergenceCauses(config, e.subject()),
              "no setting stands out; pg.sigma, pg.learning_rate, pg.theta_init, "
              "domain.start_noise and the method's init_scale, lambda and rho shape the "
              "magnitudes");
}

// Whether j holds a non-finite number. A null is not a number: Sinapov's
// report writes its documented markers (the transferability diagonal, an
// undefined R^2) as null itself.
bool HasNonFiniteNumber(const nlohmann::json& j) {
  if (j.is_number_float()) return !std::isfinite(j.get<double>());
  if (j.is_structured())
    for (const auto& value : j)
      if (HasNonFiniteNumber(value)) return true;
  return false;
}

// The JSON path ("train[2].s[0]") of the first non-finite number in j, or ""
// (building the paths costs: only called once HasNonFiniteNumber says so).
std::string NonFiniteNumberPath(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    return std::isfinite(v) ? "" : path + " = " + FormatDouble(v);
  }
  if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i)
      if (std::string bad = NonFiniteNumberPath(j[i], path + "[" + std::to_string(i) + "]");
          !bad.empty())
        return bad;
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items())
      if (std::string bad = NonFiniteNumberPath(value, path.empty() ? key : path + "." + key);
          !bad.empty())
        return bad;
  }
  return "";
}

}  // namespace

void RequireFiniteResults(const TrialResult& result) {
  // The guard of last resort: the checks where the numbers are made should
  // have caught it, naming the method and the step.
  if (const auto [file, cell] = FirstNonFiniteCell(result.tables); !file.empty())
    throw std::move(DivergenceError(cell).SetSubject(file));
  for (const auto& [file, model] : result.models)
    if (HasNonFiniteNumber(model))
      throw std::move(DivergenceError(NonFiniteNumberPath(model, "")).SetSubject("models/" + file));
}

void CheckBasisSizes(const ExperimentConfig& config) {
  const DomainSpec& spec = GetDomain(config.domain.name).spec();
  for (const std::string& method : config.methods)
    CheckBasisSize(method, config.method_options, spec.policy_dim(), spec.name);
}

std::vector<std::string> LikelyDivergenceCauses(const ExperimentConfig& config,
                                                const std::string& subject) {
  // Far outside the scale of every shipped config (docs/results.md, "Finite
  // results"); only for the message, never a limit.
  constexpr double kLarge = 1e3;
  std::vector<std::string> causes;
  const auto add = [&causes](const std::string& key, double value) {
    causes.push_back(key + "=" + FormatDouble(value));
  };
  const auto largest = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::abs(x));
    return m;
  };
  if (config.pg.sigma < 1 / kLarge || config.pg.sigma > kLarge) add("pg.sigma", config.pg.sigma);
  if (config.pg.learning_rate > kLarge) add("pg.learning_rate", config.pg.learning_rate);
  if (largest(config.pg.theta_init) > kLarge)
    causes.push_back("pg.theta_init (an entry of " + FormatDouble(largest(config.pg.theta_init)) +
                     ")");
  if (config.domain.start_noise > kLarge) add("domain.start_noise", config.domain.start_noise);
  double box = 0;
  for (const auto& row : config.domain.start_box) box = std::max(box, largest(row));
  if (box > kLarge) causes.push_back("domain.start_box (a bound of " + FormatDouble(box) + ")");
  if (config.domain.action_cost > kLarge * kLarge)
    add("domain.action_cost", config.domain.action_cost);
  if (std::abs(config.domain.fail_reward) > kLarge * kLarge)
    add("domain.fail_reward", config.domain.fail_reward);
  if (Methods().Contains(subject)) {
    const MethodInfo& info = Methods().Get(subject);
    if (info.tunable()) {
      MethodOptions copy = config.method_options;
      const DictionaryOptions& o = *info.tuned_options(copy);
      if (o.init_scale > kLarge) add(info.options_section + ".init_scale", o.init_scale);
      if (o.lambda < 1e-9) add(info.options_section + ".lambda", o.lambda);
      if (!o.rho.is_auto && o.rho.value > kLarge * kLarge)
        add(info.options_section + ".rho", o.rho.value);
      if (o.rho_scale > kLarge * kLarge) add(info.options_section + ".rho_scale", o.rho_scale);
    }
  }
  return causes;
}

std::vector<std::unique_ptr<Learner>> MakeLearners(const std::vector<std::string>& methods,
                                                   const LearnerSetup& setup,
                                                   const MethodOptions& options,
                                                   const std::vector<Presentation>& stream,
                                                   const std::vector<Eigen::VectorXd>& phi) {
  std::vector<std::unique_ptr<Learner>> learners;
  for (const std::string& method : methods) {
    const MethodInfo& info = Methods().Get(method);
    LearnerContext ctx;
    ctx.policy_dim = setup.policy_dim;
    ctx.descriptor_dim = setup.descriptor_dim;
    ctx.descriptor_constant_features = setup.descriptor_constant_features;
    ctx.train_tasks = setup.train_tasks;
    ctx.theta_init = setup.theta_init;
    ctx.seed = setup.seed(method);
    ctx.threads = setup.threads;
    if (info.probes_tasks) ctx.transfer_probe = setup.transfer_probe;
    CheckBasisSize(method, options, setup.policy_dim, setup.domain);
    try {
      std::unique_ptr<Learner> learner = info.make(ctx, options);
      for (std::size_t i = 0; i < stream.size(); ++i) {
        const Presentation& p = stream[i];
        if (p.task >= setup.train_tasks) continue;
        AddingWhere(
            [&] {
              return "presentation " + std::to_string(i) + " (training task " +
                     std::to_string(p.task) + ", visit " + std::to_string(p.visit) + ")";
            },
            [&] {
              learner->Observe({p.task, p.alpha, p.gamma, phi[p.task]});
            });
      }
      AddingWhere([] { return std::string("its fit after the stream"); },
                  [&] { learner->Finish(); });
      learners.push_back(std::move(learner));
    } catch (DivergenceError& e) {
      e.SetSubject(method);
      throw;
    }
  }
  return learners;
}

MethodSets GetMethodSets(const ExperimentConfig& config) {
  MethodSets s;
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    const MethodInfo& info = Methods().Get(config.methods[m]);
    if (info.learning_curve) s.curve.push_back(m);
    if (info.zero_shot) s.zero_shot.push_back(m);
    // Warm starts: every zero-shot method, and pg from theta_init (the
    // baseline every jumpstart is measured against).
    if (info.zero_shot || info.theta_init_baseline) s.warm.push_back(m);
  }
  return s;
}

TrialContext::TrialContext(const ExperimentConfig& config_in, int trial_in, int threads_in,
                           Tick tick_in)
    : config(config_in),
      trial(trial_in),
      threads(threads_in),
      tick(std::move(tick_in)),
      domain(GetDomain(config_in.domain.name)),
      theta_init(config_in.pg.ThetaInit(domain.spec().policy_dim())),
      tasks(SampleTrialTasks(config_in, trial_in)),
      schedule(LifelongSchedule(config_in.seed, trial_in, config_in.tasks.train)),
      descriptors(domain.spec(), config_in.descriptor, tasks.train) {
  for (const Task& t : tasks.train) train_phi.push_back(descriptors.Phi(t));
  for (const Task& t : tasks.test) test_phi.push_back(descriptors.Phi(t));
  const MethodSets sets = GetMethodSets(config);
  curve_methods = sets.curve;
  zero_shot_methods = sets.zero_shot;
  warm_methods = sets.warm;
}

std::vector<std::string> TrialContext::Names(const std::vector<std::size_t>& methods) const {
  std::vector<std::string> v;
  for (std::size_t m : methods) v.push_back(config.methods[m]);
  return v;
}

const std::vector<double>& TrialContext::Baseline() {
  if (!baseline_) {
    std::vector<double> b(tasks.test.size());
    ParallelFor(b.size(), threads, [&](std::size_t t) {
      b[t] = ZeroShotReward(config, trial, static_cast<int>(t), tasks.test[t], theta_init);
    });
    baseline_ = std::move(b);
  }
  return *baseline_;
}

void AppendCurves(TrialContext& ctx, CurvePhase phase, const std::vector<std::string>& methods,
                  const std::vector<Task>& tasks, int iterations,
                  const std::function<Eigen::VectorXd(std::size_t, int)>& start,
                  std::vector<CurveRow>* rows) {
  const std::string phase_name = phase == CurvePhase::kLearning ? "learning" : "warm_start";
  const std::size_t n = tasks.size();
  std::vector<std::vector<double>> values(methods.size() * n);
  ParallelFor(values.size(), ctx.threads, [&](std::size_t item) {
    const std::size_t c = item / n;
    const int t = static_cast<int>(item % n);
    try {
      values[item] =
          PgCurve(ctx.config, ctx.trial, phase, t, tasks[t], start(c, t), iterations, ctx.tick);
    } catch (DivergenceError& e) {
      e.SetSubject("PG from the " + methods[c] + " policy");
      throw;
    }
  });
  for (std::size_t c = 0; c < methods.size(); ++c)
    for (std::size_t t = 0; t < n; ++t) {
      const std::vector<double>& curve = values[c * n + t];
      for (std::size_t i = 0; i < curve.size(); ++i)
        rows->push_back({phase_name, methods[c], ctx.trial, static_cast<int>(t),
                         static_cast<int>(i), curve[i]});
    }
}

std::uint64_t TrialWork(const ExperimentConfig& config, int trial) {
  std::uint64_t total = LifelongSchedule(config.seed, trial, config.tasks.train).size() *
                        (config.session_iterations + 1ull);
  const std::uint64_t n = StreamIndex(config.tasks.train);
  for (const auto& m : config.methods)
    if (Methods().Get(m).probes_tasks)
      total += n * n * StreamIndex(config.method_options.sinapov.pg_iterations);
  for (const auto* e : ExperimentsInRunOrder())
    if (Selected(config, e->name) && e->value.work) total += e->value.work(config, trial);
  return total;
}

namespace {

// Steps 1-2's rows: every task of every split, in split order.
void AppendTaskRows(const TrialContext& ctx, int r, std::vector<TaskRow>* rows) {
  for (std::size_t s = 0; s < kSplitNames.size(); ++s) {
    const std::vector<Task>& tasks = ctx.tasks.Get(static_cast<Split>(s));
    for (std::size_t i = 0; i < tasks.size(); ++i)
      rows->push_back(
          {r, kSplitNames[s], static_cast<int>(i), tasks[i].params,
           std::vector<double>(tasks[i].x0.data(), tasks[i].x0.data() + tasks[i].x0.size())});
  }
}

// Step 3's rows: one per presentation of the lifelong stream.
void AppendSessionRows(const std::vector<Presentation>& stream, int r,
                       std::vector<SessionRow>* rows) {
  for (std::size_t p = 0; p < stream.size(); ++p) {
    const Presentation& s = stream[p];
    rows->push_back({r, static_cast<int>(p), s.task, s.visit, s.reward_first, s.reward_last});
  }
}

// What trial r's learners are built with. The closures keep references to
// `config`, `ctx` and `tick`, which outlive the learners.
LearnerSetup TrialLearnerSetup(const ExperimentConfig& config, int r, int threads,
                               const Tick& tick, const TrialContext& ctx) {
  LearnerSetup setup;
  setup.policy_dim = ctx.domain.spec().policy_dim();
  setup.descriptor_dim = ctx.descriptors.dim();
  setup.descriptor_constant_features = ctx.descriptors.constant_features();
  setup.train_tasks = config.tasks.train;
  setup.theta_init = ctx.theta_init;
  setup.threads = threads;
  setup.domain = config.domain.name;
  setup.seed = [&config, r](const std::string& method) {
    return LearnerSeed(config.seed, r, method);
  };
  // PG on a training task; streams {trial, "probe", target, i} do not depend
  // on the start policy, so warm and scratch runs share them.
  setup.transfer_probe = [&config, &ctx, &tick, r](int target, const Eigen::VectorXd& theta,
                                                   int iterations) {
    return ProbeTask(config, r, target, ctx.tasks.train[target], theta, iterations, tick);
  };
  return setup;
}

// The model-based reference (docs/method.md, section 4.7): each task's LQR
// controller, when `lqr` is set.
void ComputeLqrPolicies(const ExperimentConfig& config, TrialContext& ctx) {
  if (!config.lqr) return;
  for (const Task& t : ctx.tasks.train)
    ctx.lqr_train.push_back(LqrPolicy(ctx.domain, t, config.domain.action_cost));
  for (const Task& t : ctx.tasks.test)
    ctx.lqr_test.push_back(LqrPolicy(ctx.domain, t, config.domain.action_cost));
}

// Step 5's policies (Alg. 2): zero-shot policies of the test tasks; pg:
// theta_init.
void ComputeZeroShotPolicies(const ExperimentConfig& config, TrialContext& ctx) {
  ctx.zero_shot.resize(config.methods.size());
  for (std::size_t m : ctx.warm_methods)
    for (std::size_t t = 0; t < ctx.test_phi.size(); ++t) {
      std::optional<ZeroShotPolicy> z;
      try {
        z = ctx.learners[m]->ZeroShot(ctx.test_phi[t]);
      } catch (DivergenceError& e) {
        e.AddWhere("the zero-shot policy of test task " + std::to_string(t));
        e.SetSubject(config.methods[m]);
        throw;
      }
      ctx.zero_shot[m].push_back(z ? *z : ZeroShotPolicy{Eigen::VectorXd(), ctx.theta_init, -1, {}});
    }
}

// Saved models of the dictionary learners, reports of the others (with every
// test task's phi and zero-shot theta), as (file name, JSON) in method order.
void AppendModels(const ExperimentConfig& config, int r, const TrialContext& ctx,
                  std::vector<std::pair<std::string, nlohmann::json>>* models) {
  for (std::size_t m = 0; m < config.methods.size(); ++m) {
    const std::string& method = config.methods[m];
    const std::string file = method + "_trial" + std::to_string(r) + ".json";
    const std::vector<ZeroShotPolicy>& zs = ctx.zero_shot[m];
    if (const auto model = ctx.learners[m]->Model()) {
      models->emplace_back(file, ModelJson(method, r, *model, config, ctx.stream, ctx.train_phi,
                                           ctx.test_phi, zs.empty() ? nullptr : &zs));
    } else if (nlohmann::json report = ctx.learners[m]->Report(); !report.is_null()) {
      report["method"] = method;
      report["trial"] = r;
      if (!zs.empty()) {
        nlohmann::json test = nlohmann::json::array();
        for (std::size_t t = 0; t < zs.size(); ++t) {
          const Eigen::VectorXd& phi = ctx.test_phi[t];
          const Eigen::VectorXd& theta = zs[t].theta;
          nlohmann::json entry = {{"task", t},
                                  {"phi", std::vector<double>(phi.data(), phi.data() + phi.size())},
                                  {"theta", std::vector<double>(theta.data(), theta.data() + theta.size())}};
          if (zs[t].source >= 0) entry["source"] = zs[t].source;  // Sinapov's reused task
          test.push_back(entry);
        }
        report["test"] = test;
      }
      models->emplace_back(file, report);
    }
  }
}

// The steps of rl/trial.h, in the protocol's order (docs/method.md, section
// 6); the results depend on that order, so keep it.
TrialResult ComputeTrial(const ExperimentConfig& config, int r, int threads, const Tick& tick,
                         Progress& progress) {
  using Clock = std::chrono::steady_clock;
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  const std::string trial_label = "trial " + std::to_string(r) + ": ";
  TrialResult out;
  out.trial = r;

  // Steps 1-2: tasks and schedule (cheap, each from its own stream).
  TrialContext ctx(config, r, threads, tick);
  AppendTaskRows(ctx, r, &out.tables.tasks);

  // Step 3: the lifelong sessions; the stream is the same for every method.
  auto t0 = Clock::now();
  progress.SetStage(trial_label + "sessions");
  ctx.stream = RunSessions(config, r, ctx.tasks.train, ctx.schedule, threads, tick);
  AppendSessionRows(ctx.stream, r, &out.tables.sessions);
  out.timings["sessions_seconds"] = seconds_since(t0);

  // The learners consume the stream in schedule order.
  t0 = Clock::now();
  const LearnerSetup setup = TrialLearnerSetup(config, r, threads, tick, ctx);
  ctx.learners =
      MakeLearners(config.methods, setup, config.method_options, ctx.stream, ctx.train_phi);
  for (std::size_t m = 0; m < config.methods.size(); ++m)
    if (const auto model = ctx.learners[m]->Model())
      out.coherence[config.methods[m]] = Coherence(*model, r);
  out.timings["learners_seconds"] = seconds_since(t0);

  ComputeLqrPolicies(config, ctx);
  ComputeZeroShotPolicies(config, ctx);

  // Steps 4-8: the selected experiments, in run order.
  for (const auto* e : ExperimentsInRunOrder()) {
    if (!Selected(config, e->name)) continue;
    t0 = Clock::now();
    progress.SetStage(trial_label + e->value.stage);
    e->value.run(ctx, out.tables);
    out.timings[e->name + "_seconds"] = seconds_since(t0);
  }

  AppendModels(config, r, ctx, &out.models);
  return out;
}

}  // namespace

TrialResult RunTrial(const ExperimentConfig& config, int r, int threads, const Tick& tick,
                     Progress& progress) {
  if (std::string error; !config.pg.IsValid(&error)) throw InputError(error);
  CheckBasisSizes(config);
  try {
    TrialResult out = ComputeTrial(config, r, threads, tick, progress);
    RequireFiniteResults(out);
    return out;
  } catch (DivergenceError& e) {
    ExplainDivergence(e, config, r);
    throw;
  }
}

}  // namespace tadell
