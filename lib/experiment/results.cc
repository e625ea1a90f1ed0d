#include "experiment/results.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

#include "experiment/statistics.h"
#include "sparse/basis.h"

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

std::vector<CurveSet> CurveSets(const std::vector<CurveRow>& rows, int trials) {
  std::vector<CurveSet> sets;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (const CurveRow& row : rows) {
    auto [it, added] = index.emplace(std::make_pair(row.phase, row.method), sets.size());
    if (added)
      sets.push_back(
          {row.phase, row.method, std::vector<std::vector<std::vector<double>>>(trials)});
    auto& trial = sets[it->second].values.at(static_cast<std::size_t>(row.trial));
    if (trial.size() <= static_cast<std::size_t>(row.task)) trial.resize(row.task + 1);
    auto& task = trial[row.task];
    if (task.size() <= static_cast<std::size_t>(row.iteration)) task.resize(row.iteration + 1);
    task[row.iteration] = row.reward;
  }
  return sets;
}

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

ZeroShotTrialMeans ComputeZeroShotTrialMeans(const std::vector<ZeroShotRow>& rows) {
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

nlohmann::json SummaryImpl(const std::string& name, const std::string& domain, int trials,
                           const std::vector<CurveSet>& curves,
                           const std::vector<ZeroShotRow>* zero_shot, std::uint64_t seed) {
  nlohmann::json phases = nlohmann::json::object();
  // Phases and their methods in the order of `curves` (= curves.csv).
  std::vector<std::pair<std::string, std::vector<const CurveSet*>>> order;
  for (const auto& c : curves) {
    const std::size_t iterations = CurveLength(c);
    nlohmann::json entry;
    entry["iterations"] = iterations == 0 ? 0 : iterations - 1;
    if (iterations > 0) {
      const auto stream = [&](std::size_t i) {
        return Rng::ForStream(seed, {StreamLabel("bootstrap"), StreamLabel(c.phase),
                                     StreamLabel(c.method), static_cast<std::uint64_t>(i)});
      };
      entry["first"] = CellJson(TrialMeans(c, 0), stream(0));
      entry["last"] = CellJson(TrialMeans(c, iterations - 1), stream(iterations - 1));
      entry["auc"] = CellJson(Values(PerTrial(c, iterations, -1)),
                              Rng::ForStream(seed, {StreamLabel("bootstrap"), StreamLabel(c.phase),
                                                    StreamLabel(c.method), StreamLabel("auc")}));
      nlohmann::json mean = nlohmann::json::array(), se = nlohmann::json::array();
      nlohmann::json ci_lo = nlohmann::json::array(), ci_hi = nlohmann::json::array();
      for (std::size_t i = 0; i < iterations; ++i) {
        const std::vector<double> v = TrialMeans(c, i);
        const MeanSe s = ComputeMeanSe(v);
        Rng rng = stream(i);
        const ConfidenceInterval ci =
            BootstrapMeanInterval(v, rng, kSummaryBootstrapResamples, kSummaryBootstrapLevel);
        mean.push_back(Number(s.mean));
        se.push_back(Number(s.se));
        ci_lo.push_back(Number(ci.lo));
        ci_hi.push_back(Number(ci.hi));
      }
      entry["curve"] = {{"mean", mean}, {"se", se}, {"ci_lo", ci_lo}, {"ci_hi", ci_hi}};
    }
    phases[c.phase][c.method] = entry;
    auto it = std::find_if(order.begin(), order.end(),
                           [&c](const auto& p) { return p.first == c.phase; });
    if (it == order.end()) it = order.insert(order.end(), {c.phase, {}});
    it->second.push_back(&c);
  }

  // Every pair (a before b) of a phase's methods with curves of one length.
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

  nlohmann::json out = {
      {"name", name},
      {"domain", domain},
      {"trials", trials},
      {"statistic",
       "per trial, the mean over tasks of the per-step reward; across trials, mean, standard error "
       "(ddof = 1) and percentile-bootstrap interval of the mean"},
      {"bootstrap",
       {{"resamples", kSummaryBootstrapResamples},
        {"level", kSummaryBootstrapLevel},
        {"seed", seed},
        {"rule",
         "k = floor((B - 1) * (1 - level) / 2 + 1e-9); [m_(k), m_(B-1-k)] of the B sorted resample "
         "means "
         "(experiment/statistics.h)"}}},
      {"phases", phases}};
  if (zero_shot) {
    out["zero_shot"] = ZeroShotSummary(*zero_shot, seed);
    const ZeroShotTrialMeans z = ComputeZeroShotTrialMeans(*zero_shot);
    for (std::size_t i = 0; i < z.order.size(); ++i)
      for (std::size_t j = i + 1; j < z.order.size(); ++j)
        comparisons.push_back(PairedComparisonJson("zero_shot", "reward", nullptr, z.order[i],
                                                   z.order[j], z.reward.at(z.order[i]),
                                                   z.reward.at(z.order[j]), seed));
  }
  out["comparisons"] = comparisons;
  // Each zero-shot policy against PG trained on the test task (the
  // warm-start pg curve's last iteration): the quadrotor claim of SPEC 6.
  if (zero_shot) {
    nlohmann::json trained = nlohmann::json::array();
    const auto pg = std::find_if(curves.begin(), curves.end(), [](const CurveSet& c) {
      return c.phase == "warm_start" && c.method == "pg";
    });
    if (pg != curves.end() && CurveLength(*pg) > 0) {
      const std::size_t length = CurveLength(*pg);
      const std::map<int, double> last = PerTrial(*pg, length, static_cast<int>(length) - 1);
      const ZeroShotTrialMeans z = ComputeZeroShotTrialMeans(*zero_shot);
      for (const auto& method : z.order)
        trained.push_back(PairedComparisonJson("zero_shot_vs_trained", "reward-last",
                                               static_cast<int>(length) - 1, method, "pg",
                                               z.reward.at(method), last, seed));
    }
    out["zero_shot_vs_trained"] = trained;
  }
  return out;
}

}  // namespace

nlohmann::json Summary(const std::string& name, const std::string& domain, int trials,
                       const std::vector<CurveSet>& curves,
                       const std::vector<ZeroShotRow>& zero_shot, std::uint64_t seed) {
  return SummaryImpl(name, domain, trials, curves, &zero_shot, seed);
}

nlohmann::json ZeroShotSummary(const std::vector<ZeroShotRow>& rows, std::uint64_t seed) {
  const ZeroShotTrialMeans z = ComputeZeroShotTrialMeans(rows);
  nlohmann::json out = nlohmann::json::object();
  for (const auto& method : z.order) {
    const auto stream = [&](const char* statistic) {
      return Rng::ForStream(seed, {StreamLabel("bootstrap"), StreamLabel("zero_shot"),
                                   StreamLabel(method), StreamLabel(statistic)});
    };
    out[method] = {{"reward", CellJson(Values(z.reward.at(method)), stream("reward"))},
                   {"jumpstart", CellJson(Values(z.jumpstart.at(method)), stream("jumpstart"))}};
  }
  return out;
}

nlohmann::json Coherence(const LearnedModel& model, int trial) {
  nlohmann::json j = {
      {"trial", trial}, {"L", MutualCoherence(model.l)}, {"D", nullptr}, {"K", nullptr}};
  if (model.d.size() > 0) {
    Eigen::MatrixXd k(model.l.rows() + model.d.rows(), model.l.cols());
    k << model.l, model.d;
    j["D"] = MutualCoherence(model.d);
    j["K"] = MutualCoherence(k);
  }
  return j;
}

namespace {
nlohmann::json VectorJson(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}
nlohmann::json MatrixJson(const Eigen::MatrixXd& m) {  // a list of rows
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) a.push_back(VectorJson(m.row(i).transpose()));
  return a;
}
}  // namespace

nlohmann::json ModelJson(const std::string& method, int trial, const LearnedModel& model,
                         const ExperimentConfig& config, const std::vector<Presentation>& stream,
                         const std::vector<Eigen::VectorXd>& train_phi,
                         const std::vector<Eigen::VectorXd>& test_phi,
                         const std::vector<ZeroShotPolicy>* zero_shot) {
  // The latest presentation of each task holds the alpha and Gamma of its
  // latest contribution to the bases.
  std::map<int, const Presentation*> latest;
  for (const Presentation& p : stream) latest[p.task] = &p;
  nlohmann::json train = nlohmann::json::array();
  for (const auto& [task, s] : model.codes) {
    const Presentation& p = *latest.at(task);
    nlohmann::json t = {{"task", task},
                        {"alpha", VectorJson(p.alpha)},
                        {"gamma", MatrixJson(p.gamma)},
                        {"phi", VectorJson(train_phi.at(task))},
                        {"s", VectorJson(s)},
                        {"theta", VectorJson(model.l * s)}};
    if (auto it = model.rhos.find(task); it != model.rhos.end()) t["rho"] = it->second;
    train.push_back(t);
  }
  nlohmann::json j = {{"method", method},
                      {"trial", trial},
                      {"k", model.l.cols()},
                      {"mu", model.mu},
                      {"zero_shot_mu", model.zero_shot_mu},
                      {"lambda", model.lambda},
                      {"L", MatrixJson(model.l)},
                      {"train", train},
                      {"gamma_weight", config.pg.gamma_weight},
                      {"hessian_horizon", config.pg.hessian_horizon > 0 ? config.pg.hessian_horizon
                                                                        : config.domain.horizon}};
  if (model.d.size() > 0) {
    j["D"] = MatrixJson(model.d);
    j["descriptor_constant"] = config.descriptor.constant;
    j["rho_auto"] = model.rho_auto;
    j["rho_scale"] = model.rho_scale;
  }
  if (!model.objective.empty()) j["objective"] = model.objective;
  if (zero_shot) {
    nlohmann::json test = nlohmann::json::array();
    for (std::size_t t = 0; t < zero_shot->size(); ++t)
      test.push_back({{"task", t},
                      {"phi", VectorJson(test_phi.at(t))},
                      {"s", VectorJson((*zero_shot)[t].code)},
                      {"theta", VectorJson((*zero_shot)[t].theta)}});
    j["test"] = test;
  }
  return j;
}

std::string DumpJson(const nlohmann::json& j) { return j.dump(2) + "\n"; }

}  // namespace tadell
