#include "rl/config.h"

#include <algorithm>
#include <cmath>

#include "config/loader.h"
#include "core/format.h"
#include "core/text.h"
#include "rl/experiment.h"
#include "learners/dictionary.h"
#include "learners/learner.h"

namespace tadell {

std::vector<std::string> ExperimentNames() {
  std::vector<std::string> names;
  for (const auto* e : ExperimentsInRunOrder()) names.push_back(e->name);
  return names;
}

std::vector<Interval> ExperimentConfig::StartBox() const {
  if (domain.start_box.empty()) return GetDomain(domain.name).spec().start_box;
  std::vector<Interval> box;
  for (const auto& row : domain.start_box) box.push_back({row[0], row[1]});
  return box;
}

RolloutOptions ExperimentConfig::Rollout() const {
  RolloutOptions o;
  o.horizon = domain.horizon;
  o.sigma = pg.sigma;
  o.gamma = pg.gamma;
  o.start_noise = domain.start_noise;
  o.reward.action_cost = domain.action_cost;
  o.reward.fail_reward = domain.fail_reward;
  if (domain.start == EpisodeStart::kBox) o.start_box = StartBox();
  return o;
}

namespace {

bool Selected(const ExperimentConfig& c, const std::string& experiment) {
  return std::find(c.experiments.begin(), c.experiments.end(), experiment) != c.experiments.end();
}

// The key a message starts with ("'tune.k' repeats a value" -> "tune.k")
// if it lies under `section`, else `section`.
std::string QuotedKeyOf(const std::string& message, const std::string& section) {
  if (!message.starts_with("'" + section + ".")) return section;
  const auto end = message.find('\'', 1);
  return end == std::string::npos ? section : message.substr(1, end - 1);
}

// The keys whose sizes or names the domain fixes: pg.theta_init (d
// entries), domain.start_box (ds rows), descriptor.features (task
// parameters); and pg.sigma's floor.
void ValidateAgainstDomain(const ExperimentConfig& c, const DomainSpec& spec,
                           config::Context& ctx) {
  // pg.sigma below kMinPgSigma overflows Gamma (~1/sigma^2): refused at load
  // time, not only when the first PG iteration runs. (sigma <= 0 the schema
  // reports already.)
  if (std::string e; c.pg.sigma > 0 && !c.pg.IsValid(&e)) ctx.Error("pg.sigma", e);
  if (!c.pg.theta_init.empty() && static_cast<int>(c.pg.theta_init.size()) != spec.policy_dim())
    ctx.Error("pg.theta_init", "'pg.theta_init' has " + std::to_string(c.pg.theta_init.size()) +
                                   " entries; domain '" + spec.name + "' needs d = ds * da = " +
                                   std::to_string(spec.policy_dim()) + " (or [] for zeros)");
  if (!c.domain.start_box.empty() &&
      static_cast<int>(c.domain.start_box.size()) != spec.state_dim())
    ctx.Error("domain.start_box", "'domain.start_box' has " +
                                      std::to_string(c.domain.start_box.size()) +
                                      " rows; domain '" + spec.name + "' has " +
                                      std::to_string(spec.state_dim()) + " state coordinates");
  for (const auto& f : c.descriptor.features) {
    bool known = false;
    std::string names;
    for (const auto& p : spec.params) {
      known = known || p.name == f;
      names += (names.empty() ? "" : ", ") + p.name;
    }
    if (!known)
      ctx.Error("descriptor.features", "'descriptor.features' entry '" + f +
                                           "' is not a task parameter of '" + spec.name +
                                           "'; allowed: " + names);
  }
}

// runtime.tasks and studies.train_tasks: whole numbers, and at most the
// run's training tasks when their experiment runs.
void ValidateStudyTaskCounts(const ExperimentConfig& c, config::Context& ctx) {
  // An experiment's keys are checked against the rest of the config only
  // when it runs (their types and ranges always are): a config that does not
  // select `runtime` may keep runtime.tasks beyond its tasks.train. The
  // bound is the run's training tasks, which `tuning` replaces.
  const int train = EffectiveConfig(c).tasks.train;
  const std::string bound = c.tuning ? "the tuning run's training tasks (" +
                                           std::to_string(train) + ", from tasks.tune)"
                                     : "tasks.train (" + std::to_string(train) + ")";
  const bool runtime = Selected(c, "runtime");
  for (double n : c.runtime.tasks)
    if (n != std::floor(n) || (runtime && n > train))
      ctx.Error("runtime.tasks",
                "'runtime.tasks' entries must be whole numbers <= " + bound + ", got " +
                    FormatDouble(n));
  const bool train_tasks_study = Selected(c, "train_tasks");
  for (double n : c.studies.train_tasks)
    if (n != std::floor(n) || (train_tasks_study && n > train))
      ctx.Error("studies.train_tasks",
                "'studies.train_tasks' entries must be whole numbers <= " + bound + ", got " +
                    FormatDouble(n));
}

// The basis size limit k <= 4 d (learners/dictionary.h), at load time for
// every tunable method the run will build (the trial checks it again).
void ValidateMethodBasisSizes(const ExperimentConfig& c, const DomainSpec& spec,
                              config::Context& ctx) {
  const int d = spec.policy_dim();
  std::vector<std::string> built = c.methods;
  if (Selected(c, "feature_subsets") || Selected(c, "train_tasks"))
    built.insert(built.end(), c.studies.methods.begin(), c.studies.methods.end());
  if (Selected(c, "runtime")) built.push_back("tadell");
  std::sort(built.begin(), built.end());
  built.erase(std::unique(built.begin(), built.end()), built.end());
  MethodOptions options = c.method_options;
  for (const std::string& name : built) {
    if (!Methods().Contains(name)) continue;  // reported above with a did-you-mean
    const MethodInfo& info = Methods().Get(name);
    if (!info.tunable()) continue;
    const std::string key = info.options_section + ".k";
    if (const std::string e = BasisSizeError(key, info.tuned_options(options)->k, d, spec.name);
        !e.empty())
      ctx.Error(key, e);
  }
}

// The feature-subset study's own k (studies.subset_k: auto): at most the
// number of features + 1, for the subset of every feature. (The limit is in
// the policy dimension d, so the constant feature, a descriptor dimension,
// does not enter it.)
void ValidateSubsetK(const ExperimentConfig& c, const DomainSpec& spec, config::Context& ctx) {
  const int d = spec.policy_dim();
  if (Selected(c, "feature_subsets") && c.studies.subset_k == SubsetKRule::kAuto) {
    const int features = c.descriptor.features.empty()
                             ? static_cast<int>(spec.params.size())
                             : static_cast<int>(c.descriptor.features.size());
    if (features + 1 > kMaxBasisPerPolicyDim * d)
      ctx.Error("studies.subset_k",
                "'studies.subset_k: auto' gives the subset of all " + std::to_string(features) +
                    " descriptor features k = " + std::to_string(features + 1) +
                    ", above the limit " + std::to_string(kMaxBasisPerPolicyDim) +
                    " d = " + std::to_string(kMaxBasisPerPolicyDim * d) +
                    " for the policy dimension d = " + std::to_string(d) + " of domain " +
                    spec.name + "; use 'keep' (each method's k) or fewer descriptor.features");
  }
}

// The tune grid's k, against the same limit k <= 4 d.
void ValidateTuneK(const ExperimentConfig& c, const DomainSpec& spec, config::Context& ctx) {
  const int d = spec.policy_dim();
  const double limit = static_cast<double>(kMaxBasisPerPolicyDim) * d;
  for (double k : c.tune.k)
    if (k > limit)
      ctx.Error("tune.k", "'tune.k' entry " + FormatDouble(k) + " exceeds the limit " +
                              std::to_string(kMaxBasisPerPolicyDim) + " d = " +
                              FormatDouble(limit) + " for the policy dimension d = " +
                              std::to_string(d) + " of domain " + spec.name);
}

// The cross-field checks the schema cannot express, each error in this
// order (config::Load reports them all).
void Validate(const ExperimentConfig& c, config::Context& ctx) {
  const DomainSpec& spec = GetDomain(c.domain.name).spec();
  ValidateAgainstDomain(c, spec, ctx);
  ValidateStudyTaskCounts(c, ctx);
  ValidateMethodBasisSizes(c, spec, ctx);
  ValidateSubsetK(c, spec, ctx);
  ValidateTuneK(c, spec, ctx);
  // TuneOptions::IsValid names the key it rejects first ("'tune.k' ..."):
  // blame that key, so that an override `tune.k=[1,1]` is named, not the
  // file's `tune:` line.
  if (std::string e; !c.tune.IsValid(&e)) ctx.Error(QuotedKeyOf(e, "tune"), e);
  if (c.tuning && c.tasks.tune < 2)
    ctx.Error("tasks.tune", "'tuning: true' needs at least 2 tuning tasks ('tasks.tune')");
  if (c.methods.empty()) ctx.Error("methods", "'methods' must name at least one method");
  if (c.name.empty() || c.name.find('/') != std::string::npos)
    ctx.Error("name", "'name' must be a non-empty name without '/'");
  else if (const std::string why = config::RunNameProblem(c.name); !why.empty())
    ctx.Error("name", "'name' = '" + PrintableCut(c.name) + "' " + why +
                          " (it names the results directory results/<name>/)");
}

}  // namespace

ExperimentConfig EffectiveConfig(const ExperimentConfig& config) {
  ExperimentConfig c = config;
  if (c.tuning) {
    c.tasks.train = (c.tasks.tune + 1) / 2;
    c.tasks.test = c.tasks.tune - c.tasks.train;
  }
  return c;
}

ExperimentConfig LoadExperimentConfig(const std::string& file,
                                      const std::vector<std::string>& overrides) {
  ExperimentConfig c;
  config::Load(file, overrides, c, Validate);
  return c;
}

std::string ResolvedYaml(const ExperimentConfig& config) {
  ExperimentConfig copy = config;
  return config::ToYaml(copy, /*comments=*/true);
}

}  // namespace tadell
