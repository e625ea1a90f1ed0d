#include "rl/studies.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include "core/parallel.h"
#include "core/rng.h"
#include "rl/descriptors.h"
#include "results/summary.h"
#include "results/statistics.h"
#include "rl/trial.h"
#include "learners/dictionary.h"
#include "learners/learner.h"
#include "learners/method_options.h"

namespace tadell {

namespace {

// Trains `method` on `stream` (tasks < n_train only) with descriptor
// `options` fitted on the first n_train tasks and the method options
// `method_options`; returns its zero-shot policies of the test tasks.
std::vector<Eigen::VectorXd> ZeroShotPolicies(const ExperimentConfig& config, int trial,
                                              const TrialTasks& tasks,
                                              const std::vector<Presentation>& stream,
                                              const std::string& method,
                                              const DescriptorOptions& options,
                                              const MethodOptions& method_options, int n_train) {
  const DomainSpec& spec = GetDomain(config.domain.name).spec();
  const std::vector<Task> train(tasks.train.begin(), tasks.train.begin() + n_train);
  const DescriptorMap descriptors(spec, options, train);
  LearnerSetup setup;
  setup.policy_dim = spec.policy_dim();
  setup.descriptor_dim = descriptors.dim();
  setup.descriptor_constant_features = descriptors.constant_features();
  setup.train_tasks = n_train;
  setup.theta_init = config.pg.ThetaInit(setup.policy_dim);
  // The learner's own stream, the same as in the main run: variants differ
  // only in what the study varies (common random numbers), and the full
  // setting reproduces the zero-shot experiment exactly.
  setup.seed = [&config, trial](const std::string& m) {
    return LearnerSeed(config.seed, trial, m);
  };
  setup.threads = 1;
  std::vector<Eigen::VectorXd> phi;
  for (const Task& t : train) phi.push_back(descriptors.Phi(t));
  const auto learner =
      std::move(MakeLearners({method}, setup, method_options, stream, phi).front());
  std::vector<Eigen::VectorXd> out;
  for (const Task& t : tasks.test) {
    const auto z = learner->ZeroShot(descriptors.Phi(t));
    out.push_back(z ? z->theta : setup.theta_init);
  }
  return out;
}

struct Variant {
  std::string study, variant, method;
  DescriptorOptions descriptor;
  MethodOptions method_options;  // the config's, with the study's k (feature_subsets)
  int n_train = 0;
};

// Trains every variant (in parallel: each is independent) and measures its
// zero-shot policies with the zero-shot experiment's streams.
std::vector<StudyRow> RunVariants(const ExperimentConfig& config, int trial,
                                  const TrialTasks& tasks, const std::vector<Presentation>& stream,
                                  const std::vector<double>& baseline,
                                  const std::vector<Variant>& variants, int threads) {
  const int n_test = static_cast<int>(tasks.test.size());
  std::vector<std::vector<Eigen::VectorXd>> policies(variants.size());
  ParallelFor(variants.size(), threads, [&](std::size_t v) {
    const Variant& x = variants[v];
    policies[v] = ZeroShotPolicies(config, trial, tasks, stream, x.method, x.descriptor,
                                   x.method_options, x.n_train);
  });
  std::vector<double> reward(variants.size() * n_test);
  ParallelFor(reward.size(), threads, [&](std::size_t i) {
    const std::size_t v = i / n_test;
    const int t = static_cast<int>(i % n_test);
    reward[i] = ZeroShotReward(config, trial, t, tasks.test[t], policies[v][t]);
  });
  std::vector<StudyRow> rows;
  for (std::size_t v = 0; v < variants.size(); ++v)
    for (int t = 0; t < n_test; ++t) {
      const double r = reward[v * n_test + t];
      rows.push_back({variants[v].study, variants[v].variant, variants[v].method, trial, t, r,
                      r - baseline[t]});
    }
  return rows;
}

}  // namespace

std::vector<std::vector<std::string>> FeatureSubsets(const ExperimentConfig& config) {
  std::vector<std::string> features = config.descriptor.features;
  if (features.empty())
    for (const auto& p : GetDomain(config.domain.name).spec().params) features.push_back(p.name);
  std::vector<std::vector<std::string>> out;
  const unsigned n = static_cast<unsigned>(features.size());
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    std::vector<std::string> subset;
    for (unsigned i = 0; i < n; ++i)
      if (mask & (1u << i)) subset.push_back(features[i]);
    out.push_back(subset);
  }
  return out;
}

std::vector<StudyRow> FeatureSubsetStudy(const ExperimentConfig& config, int trial,
                                         const TrialTasks& tasks,
                                         const std::vector<Presentation>& stream,
                                         const std::vector<double>& baseline, int threads) {
  std::vector<Variant> variants;
  for (const auto& subset : FeatureSubsets(config)) {
    std::string name;
    for (const auto& f : subset) name += (name.empty() ? "" : "+") + f;
    for (const auto& method : config.studies.methods) {
      DescriptorOptions d = config.descriptor;
      d.features = subset;
      // studies.subset_k: k = |subset| + 1 by default (the constant feature,
      // if any, is the same for every subset and does not count).
      MethodOptions o = config.method_options;
      if (const MethodInfo& info = Methods().Get(method); info.tunable()) {
        DictionaryOptions& dict = *info.tuned_options(o);
        dict.k = config.studies.SubsetK(static_cast<int>(subset.size()), dict.k);
      }
      variants.push_back({"feature_subsets", name, method, d, o, config.tasks.train});
    }
  }
  return RunVariants(config, trial, tasks, stream, baseline, variants, threads);
}

std::vector<StudyRow> TrainTasksStudy(const ExperimentConfig& config, int trial,
                                      const TrialTasks& tasks,
                                      const std::vector<Presentation>& stream,
                                      const std::vector<double>& baseline, int threads) {
  std::vector<Variant> variants;
  for (double nd : config.studies.train_tasks) {
    const int n = static_cast<int>(nd);
    for (const auto& method : config.studies.methods)
      variants.push_back(
          {"train_tasks", std::to_string(n), method, config.descriptor, config.method_options, n});
  }
  return RunVariants(config, trial, tasks, stream, baseline, variants, threads);
}

nlohmann::json StudiesSummary(const std::vector<StudyRow>& rows) {
  // (study, variant, method) -> trial -> (sum reward, sum jumpstart, count)
  std::map<std::string,
           std::map<std::string, std::map<std::string, std::map<int, std::array<double, 3>>>>>
      acc;
  for (const auto& r : rows) {
    auto& a = acc[r.study][r.variant][r.method][r.trial];
    a[0] += r.reward;
    a[1] += r.jumpstart;
    a[2] += 1;
  }
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); };
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [study, variants] : acc)
    for (const auto& [variant, methods] : variants)
      for (const auto& [method, trials] : methods) {
        std::vector<double> reward, jump;
        for (const auto& [trial, a] : trials) {
          reward.push_back(a[0] / a[2]);
          jump.push_back(a[1] / a[2]);
        }
        const MeanSe rs = ComputeMeanSe(reward), js = ComputeMeanSe(jump);
        auto values = [&](const std::vector<double>& v) {
          nlohmann::json a = nlohmann::json::array();
          for (double x : v) a.push_back(number(x));
          return a;
        };
        out[study][variant][method] = {{"reward",
                                        {{"mean", number(rs.mean)},
                                         {"se", number(rs.se)},
                                         {"n", rs.n},
                                         {"values", values(reward)}}},
                                       {"jumpstart",
                                        {{"mean", number(js.mean)},
                                         {"se", number(js.se)},
                                         {"n", js.n},
                                         {"values", values(jump)}}}};
      }
  return out;
}

nlohmann::json StudyComparisons(const std::vector<StudyRow>& rows, std::uint64_t seed) {
  // (study, method) in first-seen order -> variants in first-seen order ->
  // trial -> (sum reward, count).
  std::vector<std::pair<std::string, std::string>> groups;
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> variants;
  std::map<std::array<std::string, 3>, std::map<int, std::array<double, 2>>> acc;
  for (const auto& r : rows) {
    const auto g = std::make_pair(r.study, r.method);
    if (!variants.count(g)) groups.push_back(g);
    auto& vs = variants[g];
    if (std::find(vs.begin(), vs.end(), r.variant) == vs.end()) vs.push_back(r.variant);
    auto& a = acc[{r.study, r.method, r.variant}][r.trial];
    a[0] += r.reward;
    a[1] += 1;
  }
  auto means = [&](const std::array<std::string, 3>& key) {
    std::map<int, double> m;
    for (const auto& [trial, a] : acc.at(key)) m[trial] = a[0] / a[1];
    return m;
  };
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [study, method] : groups) {
    const auto& vs = variants.at({study, method});
    for (std::size_t i = 0; i < vs.size(); ++i)
      for (std::size_t j = i + 1; j < vs.size(); ++j) {
        nlohmann::json c = PairedComparisonJson(study + "/" + method, "reward", nullptr, vs[i],
                                                vs[j], means({study, method, vs[i]}),
                                                means({study, method, vs[j]}), seed);
        c["study"] = study;
        c["method"] = method;
        out.push_back(std::move(c));
      }
  }
  return out;
}

void RegisterFeatureSubsets(ExperimentRegistry& registry) {
  ExperimentInfo e;
  e.step = 8.1;
  e.stage = "feature subsets";
  e.files = {StudyRow::kFile};
  e.run = [](TrialContext& ctx, Tables& out) {
    auto rows = FeatureSubsetStudy(ctx.config, ctx.trial, ctx.tasks, ctx.stream, ctx.Baseline(),
                                   ctx.threads);
    out.studies.insert(out.studies.end(), rows.begin(), rows.end());
  };
  registry.Add("feature_subsets",
               "zero-shot reward with every subset of the descriptor features (Figure 5)", e);
}

void RegisterTrainTasks(ExperimentRegistry& registry) {
  ExperimentInfo e;
  e.step = 8.2;
  e.stage = "training-task study";
  e.files = {StudyRow::kFile};
  e.run = [](TrialContext& ctx, Tables& out) {
    auto rows =
        TrainTasksStudy(ctx.config, ctx.trial, ctx.tasks, ctx.stream, ctx.Baseline(), ctx.threads);
    out.studies.insert(out.studies.end(), rows.begin(), rows.end());
  };
  registry.Add("train_tasks", "zero-shot reward against the number of training tasks (Figure 6)",
               e);
}

}  // namespace tadell
