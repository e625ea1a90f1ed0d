#include "supervised/summary.h"

#include <limits>
#include <map>
#include <set>

#include "supervised/metrics.h"

namespace tadell {

namespace {

using json = nlohmann::json;

// The phase of a row's curve set, "" for the zero-shot scores.
std::string PhaseOf(const SupervisedRow& r) {
  if (r.experiment == "learning") return "learning";
  if (r.experiment == "sample_efficiency")
    return r.split == "train" ? "sample_efficiency" : "sample_efficiency_zero_shot";
  if (r.experiment == "tasks_seen") return "tasks_seen";
  return "";
}

// The iteration of a row in its phase: the position of its n (sample
// efficiency) or of its training-task count (tasks seen) among the phase's
// values, ascending.
int IterationOf(const SupervisedRow& r, const std::map<std::string, std::set<int>>& steps) {
  if (r.experiment == "learning") return 0;
  const int key = r.experiment == "tasks_seen" ? r.train_tasks : std::stoi(r.n);
  const std::set<int>& s = steps.at(PhaseOf(r));
  return static_cast<int>(std::distance(s.begin(), s.find(key)));
}

// The sanity test of docs/supervised.md ("Sanity"): every zero-shot model
// learned from the training tasks against the constant model (the training
// rows' mean target or log-odds), by the paired comparison of their
// zero-shot scores; "worse" when it scores below the constant model with a
// sign-flip p < 0.05 (worse than a model that ignores the features, by more
// than the trials' noise).
json Sanity(const json& summary) {
  json methods = json::object();
  json failed = json::array();
  if (!summary.contains("comparisons") || !summary["comparisons"].is_array()) return json();
  for (const auto& c : summary["comparisons"]) {
    if (c.value("phase", "") != "zero_shot" || c.value("statistic", "") != "reward") continue;
    const std::string a = c.value("a", ""), b = c.value("b", "");
    if (a != "constant" && b != "constant") continue;
    const std::string method = a == "constant" ? b : a;
    if (method == "single_task" || !c["mean"].is_number()) continue;
    const double diff = (a == "constant" ? -1.0 : 1.0) * c["mean"].get<double>();
    const double p = c.contains("sign_flip_p") && c["sign_flip_p"].is_number()
                         ? c["sign_flip_p"].get<double>()
                         : 1.0;
    const bool worse = diff < 0.0 && p < 0.05;
    methods[method] = {{"difference", diff}, {"sign_flip_p", p}, {"worse", worse}};
    if (worse) failed.push_back(method);
  }
  if (methods.empty()) return json();
  return {{"reference", "constant"},
          {"rule",
           "a zero-shot method fails when its mean zero-shot score minus the constant model's "
           "is below 0 with a paired sign-flip p < 0.05"},
          {"methods", methods},
          {"failed", failed}};
}

}  // namespace

std::string PrimaryMetric(Problem problem) {
  return problem == Problem::kRegression ? ToString(Metric::kExplainedVariance)
                                         : ToString(Metric::kAuc);
}

std::vector<CurveSet> SupervisedCurveSets(const std::vector<SupervisedRow>& rows,
                                          const std::string& metric, int trials) {
  std::map<std::string, std::set<int>> steps;
  for (const auto& r : rows) {
    const std::string phase = PhaseOf(r);
    if (phase.empty() || r.metric != metric || r.experiment == "learning") continue;
    steps[phase].insert(r.experiment == "tasks_seen" ? r.train_tasks : std::stoi(r.n));
  }
  std::vector<CurveSet> sets;
  std::map<std::pair<std::string, std::string>, std::size_t> index;  // (phase, method)
  // Per set and trial: the tasks in first-seen order.
  std::vector<std::vector<std::map<std::string, std::size_t>>> task_index;
  for (const auto& r : rows) {
    const std::string phase = PhaseOf(r);
    if (phase.empty() || r.metric != metric) continue;
    auto [it, added] = index.emplace(std::make_pair(phase, r.method), sets.size());
    if (added) {
      sets.push_back({phase, r.method, std::vector<std::vector<std::vector<double>>>(
                                           static_cast<std::size_t>(trials))});
      task_index.emplace_back(static_cast<std::size_t>(trials));
    }
    CurveSet& set = sets[it->second];
    auto& tasks = task_index[it->second][static_cast<std::size_t>(r.trial)];
    auto [t, fresh] = tasks.emplace(r.task, tasks.size());
    auto& per_trial = set.values[static_cast<std::size_t>(r.trial)];
    if (fresh) per_trial.emplace_back();
    std::vector<double>& curve = per_trial[t->second];
    const auto i = static_cast<std::size_t>(IterationOf(r, steps));
    if (curve.size() <= i) curve.resize(i + 1, std::numeric_limits<double>::quiet_NaN());
    curve[i] = r.value;
  }
  return sets;
}

std::vector<ZeroShotScore> SupervisedZeroShotScores(const std::vector<SupervisedRow>& rows,
                                                    const std::string& metric) {
  std::map<std::pair<int, std::string>, double> reference;  // (trial, task) -> single_task
  for (const auto& r : rows)
    if (r.experiment == "zero_shot" && r.metric == metric && r.method == "single_task")
      reference[{r.trial, r.task}] = r.value;
  std::vector<ZeroShotScore> out;
  std::map<std::pair<std::string, int>, std::map<std::string, int>> task_ids;
  for (const auto& r : rows) {
    if (r.experiment != "zero_shot" || r.metric != metric) continue;
    auto& ids = task_ids[{r.method, r.trial}];
    const int task = ids.emplace(r.task, static_cast<int>(ids.size())).first->second;
    const auto ref = reference.find({r.trial, r.task});
    out.push_back({r.method, r.trial, task, r.value,
                   ref == reference.end() ? 0.0 : r.value - ref->second, false});
  }
  return out;
}

nlohmann::json SupervisedSummary(const SupervisedConfig& config, Problem problem,
                                 const std::vector<SupervisedRow>& rows) {
  std::vector<std::string> metrics;
  for (Metric m : MetricsOf(problem)) metrics.push_back(ToString(m));
  for (const auto& r : rows)
    if (r.metric == "theta_error") {
      metrics.push_back("theta_error");
      break;
    }
  auto summary_of = [&](const std::string& metric) {
    return Summary(config.name, config.data.name, config.trials,
                   SupervisedCurveSets(rows, metric, config.trials),
                   SupervisedZeroShotScores(rows, metric), config.seed);
  };
  const std::string primary = PrimaryMetric(problem);
  json summary = summary_of(primary);
  summary["methods"] = config.methods;
  summary["family"] = "supervised";
  summary["problem"] = ToString(problem);
  summary["primary_metric"] = primary;
  summary["statistic"] =
      "per trial, the mean over tasks of the " + primary +
      " of each task's model on its evaluation part; across trials, mean, standard error "
      "(ddof = 1) and percentile-bootstrap interval of the mean";
  json all = json::object();
  for (const std::string& m : metrics) {
    json s = m == primary ? summary : summary_of(m);
    json entry = {{"higher_is_better", m != "rmse" && m != "theta_error"},
                  {"phases", s["phases"]},
                  {"zero_shot", s["zero_shot"]},
                  {"comparisons", s["comparisons"]},
                  {"probability_of_improvement", s["probability_of_improvement"]}};
    all[m] = entry;
  }
  summary["metrics"] = all;
  if (json sanity = Sanity(summary); !sanity.is_null()) summary["sanity"] = sanity;
  // The x axis of the curve phases: iteration i is the i-th of these.
  std::set<int> n, seen;
  for (const auto& r : rows) {
    if (r.experiment == "sample_efficiency") n.insert(std::stoi(r.n));
    if (r.experiment == "tasks_seen") seen.insert(r.train_tasks);
  }
  summary["steps"] = {{"sample_efficiency", std::vector<int>(n.begin(), n.end())},
                      {"sample_efficiency_zero_shot", std::vector<int>(n.begin(), n.end())},
                      {"tasks_seen", std::vector<int>(seen.begin(), seen.end())}};
  return summary;
}

}  // namespace tadell
