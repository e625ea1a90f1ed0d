#include "results/summary.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

#include "results/statistics.h"

namespace tadell {

namespace {

nlohmann::json Number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v;
}

nlohmann::json ToJson(const MeanSe& s) {
  return {{"mean", Number(s.mean)}, {"se", Number(s.se)}, {"n", s.n}};
}

// Per-trial task-mean at iteration i.
std::vector<double> TrialMeans(const CurveSet& c, std::size_t i) {
  std::vector<double> out;
  for (const auto& trial : c.values) {
    if (trial.empty()) continue;
    double sum = 0;
    for (const auto& task : trial) sum += task.at(i);
    out.push_back(sum / static_cast<double>(trial.size()));
  }
  return out;
}

}  // namespace

nlohmann::json PairedComparisonJson(const std::string& phase, const std::string& statistic,
                                    nlohmann::json iteration, const std::string& a,
                                    const std::string& b, const std::map<int, double>& va,
                                    const std::map<int, double>& vb, std::uint64_t seed) {
  std::vector<double> xa, xb;
  for (const auto& [trial, x] : va) {
    const auto it = vb.find(trial);
    if (it == vb.end()) continue;
    xa.push_back(x);
    xb.push_back(it->second);
  }
  Rng rng = Rng::ForStream(seed, {StreamLabel("sign_flip"), StreamLabel(phase),
                                  StreamLabel(statistic), StreamLabel(a), StreamLabel(b)});
  const PairedTest p = PairedCompare(xa, xb, rng);
  return {{"phase", phase},
          {"statistic", statistic},
          {"iteration", iteration},
          {"a", a},
          {"b", b},
          {"n", p.n},
          {"mean", Number(p.mean)},
          {"se", Number(p.se)},
          {"t", Number(p.t)},
          {"t_p", Number(p.t_p)},
          {"wins", p.wins},
          {"losses", p.losses},
          {"sign_flip_p", Number(p.sign_flip_p)},
          {"sign_flip", p.sign_flip_exact ? "exact" : "monte_carlo"},
          {"sign_flip_patterns", p.sign_flip_patterns}};
}

namespace {

// {"mean", "se", "n", "ci": [lo, hi], "values": [...]} of per-trial values,
// the interval from `rng` (its cell's own stream, results.h).
nlohmann::json CellJson(const std::vector<double>& v, Rng rng) {
  nlohmann::json j = ToJson(ComputeMeanSe(v));
  const ConfidenceInterval ci =
      BootstrapMeanInterval(v, rng, kSummaryBootstrapResamples, kSummaryBootstrapLevel);
  j["ci"] = {Number(ci.lo), Number(ci.hi)};
  nlohmann::json values = nlohmann::json::array();
  for (double x : v) values.push_back(Number(x));
  j["values"] = values;
  return j;
}

std::size_t CurveLength(const CurveSet& c) {
  std::size_t iterations = 0;
  for (const auto& trial : c.values)
    for (const auto& task : trial) iterations = std::max(iterations, task.size());
  return iterations;
}

// Per trial (trials without tasks left out), the statistic a comparison
// pairs: the task-mean at iteration `at` (as TrialMeans), or with at < 0
// ("auc") the mean over iterations 0..length-1 of the task-means, summed in
// iteration order.
std::map<int, double> PerTrial(const CurveSet& c, std::size_t length, int at) {
  std::map<int, double> out;
  for (std::size_t r = 0; r < c.values.size(); ++r) {
    const auto& trial = c.values[r];
    if (trial.empty()) continue;
    const auto task_mean = [&trial](std::size_t i) {
      double sum = 0;
      for (const auto& task : trial) sum += task.at(i);
      return sum / static_cast<double>(trial.size());
    };
    if (at >= 0) {
      out[static_cast<int>(r)] = task_mean(static_cast<std::size_t>(at));
    } else {
      double sum = 0;
      for (std::size_t i = 0; i < length; ++i) sum += task_mean(i);
      out[static_cast<int>(r)] = sum / static_cast<double>(length);
    }
  }
  return out;
}

// Per method (first-seen order) and trial: the mean over its test tasks of
// the reward and of the jumpstart, summed in row order.
struct ZeroShotTrialMeans {
  std::vector<std::string> order;
  std::map<std::string, std::map<int, double>> reward, jumpstart;
};

ZeroShotTrialMeans ComputeZeroShotTrialMeans(const std::vector<ZeroShotScore>& rows) {
  // method -> trial -> (sum reward, sum jumpstart, count).
  std::map<std::string, std::map<int, std::array<double, 3>>> acc;
  ZeroShotTrialMeans out;
  for (const auto& row : rows) {
    if (!acc.count(row.method)) out.order.push_back(row.method);
    auto& a = acc[row.method][row.trial];
    a[0] += row.reward;
    a[1] += row.jumpstart;
    a[2] += 1;
  }
  for (const auto& [method, trials] : acc)
    for (const auto& [trial, a] : trials) {
      out.reward[method][trial] = a[0] / a[2];
      out.jumpstart[method][trial] = a[1] / a[2];
    }
  return out;
}

std::vector<double> Values(const std::map<int, double>& m) {
  std::vector<double> out;
  for (const auto& [trial, x] : m) out.push_back(x);
  return out;
}

// trial -> task -> the (trial, task)'s score (the aggregates of results.h).
using TaskScores = std::map<int, std::map<int, double>>;

// Per trial with tasks, each task's mean reward over iterations 0..length-1,
// summed in iteration order (the per-task area under the curve / (N + 1)).
TaskScores CurveTaskScores(const CurveSet& c, std::size_t length) {
  TaskScores out;
  for (std::size_t r = 0; r < c.values.size(); ++r)
    for (std::size_t t = 0; t < c.values[r].size(); ++t) {
      double sum = 0;
      for (std::size_t i = 0; i < length; ++i) sum += c.values[r][t].at(i);
      out[static_cast<int>(r)][static_cast<int>(t)] = sum / static_cast<double>(length);
    }
  return out;
}

// method -> the zero-shot reward of each (trial, task).
std::map<std::string, TaskScores> ZeroShotTaskScores(const std::vector<ZeroShotScore>& rows) {
  std::map<std::string, TaskScores> out;
  for (const auto& row : rows) out[row.method][row.trial][row.task] = row.reward;
  return out;
}

// Adds to a cell the aggregates of `scores` (results.h): iqm, its trial
// bootstrap interval iqm_ci from `rng`, median and n_scores.
void AddAggregates(nlohmann::json& cell, const TaskScores& scores, Rng rng) {
  std::vector<std::vector<double>> clusters;
  std::vector<double> all;
  for (const auto& [trial, tasks] : scores) {
    clusters.emplace_back();
    for (const auto& [task, x] : tasks) clusters.back().push_back(x);
    all.insert(all.end(), clusters.back().begin(), clusters.back().end());
  }
  const ConfidenceInterval ci =
      BootstrapIqmInterval(clusters, rng, kSummaryBootstrapResamples, kSummaryBootstrapLevel);
  cell["iqm"] = Number(InterquartileMean(all));
  cell["iqm_ci"] = {Number(ci.lo), Number(ci.hi)};
  cell["median"] = Number(Median(all));
  cell["n_scores"] = all.size();
}

Rng IqmStream(std::uint64_t seed, const std::string& phase, const std::string& method) {
  return Rng::ForStream(seed, {StreamLabel("iqm"), StreamLabel(phase), StreamLabel(method)});
}

// The probability_of_improvement entries of a phase: P(a > b) for every
// ordered pair of `methods` (a in order, then b in order, b != a) that
// `comparable` admits, on the (trial, task) pairs both have; the pair's draws
// from its stream in method order (results.h), so (a, b) and (b, a) mirror.
void AppendImprovements(const std::string& phase, const std::string& score,
                        const std::vector<std::string>& methods,
                        const std::map<std::string, TaskScores>& scores,
                        const std::function<bool(std::size_t, std::size_t)>& comparable,
                        std::uint64_t seed, nlohmann::json& out) {
  for (std::size_t i = 0; i < methods.size(); ++i)
    for (std::size_t j = 0; j < methods.size(); ++j) {
      if (i == j || !comparable(i, j)) continue;
      const TaskScores& a = scores.at(methods[i]);
      const TaskScores& b = scores.at(methods[j]);
      std::vector<std::vector<double>> x, y;
      for (const auto& [trial, tasks] : a) {
        const auto other = b.find(trial);
        if (other == b.end()) continue;
        x.emplace_back();
        y.emplace_back();
        for (const auto& [task, score_a] : tasks)
          if (const auto it = other->second.find(task); it != other->second.end()) {
            x.back().push_back(score_a);
            y.back().push_back(it->second);
          }
      }
      const std::string& first = methods[std::min(i, j)];
      const std::string& second = methods[std::max(i, j)];
      Rng rng = Rng::ForStream(seed, {StreamLabel("improvement"), StreamLabel(phase),
                                      StreamLabel(first), StreamLabel(second)});
      const Improvement p =
          ProbabilityOfImprovement(x, y, rng, kSummaryBootstrapResamples, kSummaryBootstrapLevel);
      out.push_back({{"phase", phase},
                     {"score", score},
                     {"a", methods[i]},
                     {"b", methods[j]},
                     {"direction", methods[i] + " > " + methods[j]},
                     {"p", Number(p.p)},
                     {"ci", {Number(p.ci.lo), Number(p.ci.hi)}},
                     {"pairs", p.pairs},
                     {"wins", p.wins},
                     {"ties", p.ties},
                     {"losses", p.losses}});
    }
}

// The phases and their curve sets, both in the order of `curves` (=
// curves.csv), each phase where its first curve set is.
using PhaseOrder = std::vector<std::pair<std::string, std::vector<const CurveSet*>>>;

PhaseOrder OrderByPhase(const std::vector<CurveSet>& curves) {
  PhaseOrder order;
  for (const auto& c : curves) {
    auto it = std::find_if(order.begin(), order.end(),
                           [&c](const auto& p) { return p.first == c.phase; });
    if (it == order.end()) it = order.insert(order.end(), {c.phase, {}});
    it->second.push_back(&c);
  }
  return order;
}

// The bootstrap stream of a curve's iteration i (summary.h).
Rng CurveStream(std::uint64_t seed, const CurveSet& c, std::size_t i) {
  return Rng::ForStream(seed, {StreamLabel("bootstrap"), StreamLabel(c.phase),
                               StreamLabel(c.method), static_cast<std::uint64_t>(i)});
}

// phases.<phase>.<method>.curve: per iteration 0..iterations-1, the mean,
// se and bootstrap interval of the per-trial task-means.
nlohmann::json CurveBands(const CurveSet& c, std::size_t iterations, std::uint64_t seed) {
  nlohmann::json mean = nlohmann::json::array(), se = nlohmann::json::array();
  nlohmann::json ci_lo = nlohmann::json::array(), ci_hi = nlohmann::json::array();
  for (std::size_t i = 0; i < iterations; ++i) {
    const std::vector<double> v = TrialMeans(c, i);
    const MeanSe s = ComputeMeanSe(v);
    Rng rng = CurveStream(seed, c, i);
    const ConfidenceInterval ci =
        BootstrapMeanInterval(v, rng, kSummaryBootstrapResamples, kSummaryBootstrapLevel);
    mean.push_back(Number(s.mean));
    se.push_back(Number(s.se));
    ci_lo.push_back(Number(ci.lo));
    ci_hi.push_back(Number(ci.hi));
  }
  return {{"mean", mean}, {"se", se}, {"ci_lo", ci_lo}, {"ci_hi", ci_hi}};
}

// phases.<phase>.<method>: the last iteration's number and, for a curve
// with any, the first, last and auc cells (auc with its aggregates) and the
// curve.
nlohmann::json PhaseEntry(const CurveSet& c, std::uint64_t seed) {
  const std::size_t iterations = CurveLength(c);
  nlohmann::json entry;
  entry["iterations"] = iterations == 0 ? 0 : iterations - 1;
  if (iterations == 0) return entry;
  entry["first"] = CellJson(TrialMeans(c, 0), CurveStream(seed, c, 0));
  entry["last"] = CellJson(TrialMeans(c, iterations - 1), CurveStream(seed, c, iterations - 1));
  entry["auc"] = CellJson(Values(PerTrial(c, iterations, -1)),
                          Rng::ForStream(seed, {StreamLabel("bootstrap"), StreamLabel(c.phase),
                                                StreamLabel(c.method), StreamLabel("auc")}));
  AddAggregates(entry["auc"], CurveTaskScores(c, iterations), IqmStream(seed, c.phase, c.method));
  entry["curve"] = CurveBands(c, iterations, seed);
  return entry;
}

// The comparisons of the phases: for every pair (a before b) of a phase's
// methods with curves of one length, the paired tests at the first and
// last iteration and on the auc.
nlohmann::json PhaseComparisons(const PhaseOrder& order, std::uint64_t seed) {
  nlohmann::json comparisons = nlohmann::json::array();
  for (const auto& [phase, sets] : order)
    for (std::size_t i = 0; i < sets.size(); ++i)
      for (std::size_t j = i + 1; j < sets.size(); ++j) {
        const std::size_t length = CurveLength(*sets[i]);
        if (length == 0 || CurveLength(*sets[j]) != length) continue;
        const std::array<std::pair<const char*, int>, 3> statistics = {
            {{"first", 0}, {"last", static_cast<int>(length) - 1}, {"auc", -1}}};
        for (const auto& [statistic, at] : statistics)
          comparisons.push_back(PairedComparisonJson(
              phase, statistic, at >= 0 ? nlohmann::json(at) : nlohmann::json(), sets[i]->method,
              sets[j]->method, PerTrial(*sets[i], length, at), PerTrial(*sets[j], length, at),
              seed));
      }
  return comparisons;
}

// rliable's probability of improvement on the auc scores, between the
// methods of a phase with curves of one length (as the comparisons).
nlohmann::json PhaseImprovements(const PhaseOrder& order, std::uint64_t seed) {
  nlohmann::json improvements = nlohmann::json::array();
  for (const auto& [phase, sets] : order) {
    std::vector<std::string> methods;
    std::map<std::string, TaskScores> scores;
    for (const CurveSet* c : sets) {
      methods.push_back(c->method);
      scores[c->method] = CurveTaskScores(*c, CurveLength(*c));
    }
    AppendImprovements(
        phase, "auc", methods, scores,
        [&sets = sets](std::size_t i, std::size_t j) {
          const std::size_t length = CurveLength(*sets[i]);
          return length > 0 && CurveLength(*sets[j]) == length;
        },
        seed, improvements);
  }
  return improvements;
}

// Appends the zero-shot tests: the paired comparison of the rewards of
// every two methods (a before b) and the probability of improvement of
// every ordered pair.
void AppendZeroShotTests(const std::vector<ZeroShotScore>& zero_shot, std::uint64_t seed,
                         nlohmann::json& comparisons, nlohmann::json& improvements) {
  const ZeroShotTrialMeans z = ComputeZeroShotTrialMeans(zero_shot);
  for (std::size_t i = 0; i < z.order.size(); ++i)
    for (std::size_t j = i + 1; j < z.order.size(); ++j)
      comparisons.push_back(PairedComparisonJson("zero_shot", "reward", nullptr, z.order[i],
                                                 z.order[j], z.reward.at(z.order[i]),
                                                 z.reward.at(z.order[j]), seed));
  AppendImprovements(
      "zero_shot", "reward", z.order, ZeroShotTaskScores(zero_shot),
      [](std::size_t, std::size_t) { return true; }, seed, improvements);
}

// zero_shot_vs_trained: each zero-shot policy against PG trained on the
// test task (the warm-start pg curve's last iteration): the paper's
// quadrotor claim (docs/reproduction.md). Empty without such a curve.
nlohmann::json ZeroShotVsTrained(const std::vector<CurveSet>& curves,
                                 const std::vector<ZeroShotScore>& zero_shot, std::uint64_t seed) {
  nlohmann::json trained = nlohmann::json::array();
  const auto pg = std::find_if(curves.begin(), curves.end(), [](const CurveSet& c) {
    return c.phase == "warm_start" && c.method == "pg";
  });
  if (pg == curves.end() || CurveLength(*pg) == 0) return trained;
  const std::size_t length = CurveLength(*pg);
  const std::map<int, double> last = PerTrial(*pg, length, static_cast<int>(length) - 1);
  const ZeroShotTrialMeans z = ComputeZeroShotTrialMeans(zero_shot);
  for (const auto& method : z.order)
    trained.push_back(PairedComparisonJson("zero_shot_vs_trained", "reward-last",
                                           static_cast<int>(length) - 1, method, "pg",
                                           z.reward.at(method), last, seed));
  return trained;
}

// summary.json's "bootstrap": the settings and rule of every interval.
nlohmann::json BootstrapDescription(std::uint64_t seed) {
  return {{"resamples", kSummaryBootstrapResamples},
          {"level", kSummaryBootstrapLevel},
          {"seed", seed},
          {"rule",
           "k = floor((B - 1) * (1 - level) / 2 + 1e-9); [m_(k), m_(B-1-k)] of the B sorted "
           "resample means (experiment/statistics.h)"}};
}

// summary.json's "aggregates": what rliable's aggregates are and how they
// are drawn (summary.h).
nlohmann::json AggregatesDescription() {
  return {
      {"scores",
       "one per (trial, task) of a method: in phases.<phase>, its mean reward over iterations "
       "0..N (the auc cell's); in zero_shot, its reward"},
      {"iqm",
       "interquartile mean, scipy.stats.trim_mean(scores, 0.25): the mean of the sorted scores "
       "without int(0.25 n) at each end"},
      {"median", "the middle score, or the mean of the two middle ones"},
      {"interval",
       "trial bootstrap: the trials resampled with replacement, each with all its scores, B = "
       "bootstrap.resamples times; bootstrap.rule's percentile interval; null with fewer than 2 "
       "trials"},
      {"probability_of_improvement",
       "P(a > b): over the (trial, task) pairs both methods have, the mean of 1 if a's score is "
       "higher, 1/2 if equal, 0 if lower; its interval from the same trial bootstrap"},
      {"streams",
       "iqm_ci: Rng::ForStream(seed, {StreamLabel(\"iqm\"), StreamLabel(phase), "
       "StreamLabel(method)}); probability_of_improvement: Rng::ForStream(seed, "
       "{StreamLabel(\"improvement\"), StreamLabel(phase), StreamLabel(m1), StreamLabel(m2)}), "
       "m1 before m2 in the phase's method order"},
      {"unstable_fraction",
       "zero_shot.<method>: the share of its zero-shot policies whose closed loop on the task's "
       "sampled linearisation has spectral radius >= 1 (zero_shot.csv spectral_radius)"}};
}

nlohmann::json SummaryImpl(const std::string& name, const std::string& domain, int trials,
                           const std::vector<CurveSet>& curves,
                           const std::vector<ZeroShotScore>* zero_shot, std::uint64_t seed) {
  nlohmann::json phases = nlohmann::json::object();
  for (const auto& c : curves) phases[c.phase][c.method] = PhaseEntry(c, seed);
  const PhaseOrder order = OrderByPhase(curves);
  nlohmann::json comparisons = PhaseComparisons(order, seed);
  nlohmann::json improvements = PhaseImprovements(order, seed);
  nlohmann::json out = {
      {"name", name},
      {"domain", domain},
      {"trials", trials},
      {"statistic",
       "per trial, the mean over tasks of the per-step reward; across trials, mean, standard error "
       "(ddof = 1) and percentile-bootstrap interval of the mean"},
      {"bootstrap", BootstrapDescription(seed)},
      {"phases", phases}};
  if (zero_shot) {
    out["zero_shot"] = ZeroShotSummary(*zero_shot, seed);
    AppendZeroShotTests(*zero_shot, seed, comparisons, improvements);
  }
  out["comparisons"] = comparisons;
  out["probability_of_improvement"] = improvements;
  out["aggregates"] = AggregatesDescription();
  if (zero_shot) out["zero_shot_vs_trained"] = ZeroShotVsTrained(curves, *zero_shot, seed);
  return out;
}

}  // namespace

nlohmann::json Summary(const std::string& name, const std::string& domain, int trials,
                       const std::vector<CurveSet>& curves,
                       const std::vector<ZeroShotScore>& zero_shot, std::uint64_t seed) {
  return SummaryImpl(name, domain, trials, curves, &zero_shot, seed);
}

nlohmann::json ZeroShotSummary(const std::vector<ZeroShotScore>& rows, std::uint64_t seed) {
  const ZeroShotTrialMeans z = ComputeZeroShotTrialMeans(rows);
  const std::map<std::string, TaskScores> scores = ZeroShotTaskScores(rows);
  // method -> (policies with spectral radius >= 1, policies).
  std::map<std::string, std::pair<int, int>> unstable_count;
  for (const auto& row : rows) {
    auto& [unstable, policies] = unstable_count[row.method];
    unstable += row.unstable;
    ++policies;
  }
  nlohmann::json out = nlohmann::json::object();
  for (const auto& method : z.order) {
    const auto stream = [&](const char* statistic) {
      return Rng::ForStream(seed, {StreamLabel("bootstrap"), StreamLabel("zero_shot"),
                                   StreamLabel(method), StreamLabel(statistic)});
    };
    out[method] = {{"reward", CellJson(Values(z.reward.at(method)), stream("reward"))},
                   {"jumpstart", CellJson(Values(z.jumpstart.at(method)), stream("jumpstart"))}};
    AddAggregates(out[method]["reward"], scores.at(method), IqmStream(seed, "zero_shot", method));
    const auto [unstable, policies] = unstable_count.at(method);
    out[method]["unstable_fraction"] =
        Number(static_cast<double>(unstable) / static_cast<double>(policies));
  }
  return out;
}

std::string DumpJson(const nlohmann::json& j) {
  // A byte that is not UTF-8 (a path given on the command line, say) is
  // written as U+FFFD rather than failing the run; valid text is unchanged.
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace tadell
