// summary.json (docs/results.md): the statistics of a run's score tables,
// written over plain scores, not over any problem family's types: learning
// curves per (phase, method, trial, task, iteration) and one zero-shot score
// per (method, trial, task). A family turns its rows into these (the RL
// protocol: rl/models.h, CurveSets).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tadell {

// The learning curves of one phase and method: values[trial][task][iteration].
struct CurveSet {
  std::string phase;
  std::string method;
  std::vector<std::vector<std::vector<double>>> values;
};

// One zero-shot score: a method's policy (or model) for test task `task` of
// trial `trial`, its reward (higher is better), its jumpstart over the
// family's baseline, and whether it is flagged unstable.
struct ZeroShotScore {
  std::string method;
  int trial = 0;
  int task = 0;
  double reward = 0;
  double jumpstart = 0;
  bool unstable = false;
};

// The bootstrap intervals of summary.json (docs/method.md, section 7):
// BootstrapMeanInterval (results/statistics.h) with this many resamples
// at this level. The resamples of a cell (phase, method, iteration; or
// zero-shot method and statistic) draw from their own stream, so no number
// depends on the order of anything:
//   curves:    Rng::ForStream(seed, {StreamLabel("bootstrap"), StreamLabel(phase),
//                                    StreamLabel(method), iteration})
//   zero-shot: Rng::ForStream(seed, {StreamLabel("bootstrap"), StreamLabel("zero_shot"),
//                                    StreamLabel(method), StreamLabel("reward" or "jumpstart")})
// and the Monte Carlo sign-flip tests (more than kSignFlipExactMaxN trials) from
//   Rng::ForStream(seed, {StreamLabel("sign_flip"), StreamLabel(phase),
//                         StreamLabel(statistic), StreamLabel(a), StreamLabel(b)}).
// The aggregates of rliable (Agarwal et al. 2021; results/statistics.h)
// use the same B and level, over one score per (trial, task) of a method:
// in a phase of curves its mean reward over iterations 0..N (summed in
// iteration order), in zero_shot its reward. Their trial-bootstrap draws:
//   iqm_ci:      Rng::ForStream(seed, {StreamLabel("iqm"), StreamLabel(phase),
//                                      StreamLabel(method)})   (phase "zero_shot" too)
//   improvement: Rng::ForStream(seed, {StreamLabel("improvement"), StreamLabel(phase),
//                                      StreamLabel(m1), StreamLabel(m2)}),
// m1 before m2 in the phase's method order, for (m1, m2) and (m2, m1) alike.
inline constexpr int kSummaryBootstrapResamples = 2000;
inline constexpr double kSummaryBootstrapLevel = 0.95;

// The paired test of a - b on the trials both have (ascending trial order),
// as a comparisons entry of summary.json: n, mean, se, t, t_p, wins, losses
// and the sign-flip p from Rng::ForStream(seed, {StreamLabel("sign_flip"),
// StreamLabel(phase), StreamLabel(statistic), StreamLabel(a), StreamLabel(b)}).
nlohmann::json PairedComparisonJson(const std::string& phase, const std::string& statistic,
                                    nlohmann::json iteration, const std::string& a,
                                    const std::string& b, const std::map<int, double>& va,
                                    const std::map<int, double>& vb, std::uint64_t seed);

// summary.json (docs/results.md): per phase and method, the across-trial
// mean, standard error (ddof = 1) and bootstrap interval of the per-trial
// task-mean reward at every iteration; `comparisons`, the paired tests
// (PairedCompare) between every two methods of a phase at the first and last
// iteration and on the mean over iterations ("auc"), and of the zero-shot
// rewards; `zero_shot` (ZeroShotSummary); `zero_shot_vs_trained`, each
// zero-shot method's reward against the warm-start pg curve's last iteration
// (PG trained on the test task). Every cell (first, last, auc, zero-shot
// reward and jumpstart) also lists its per-trial `values` (trials with rows,
// in trial order). The auc and zero-shot reward cells also hold rliable's
// aggregates of the per-(trial, task) scores: `iqm` (InterquartileMean),
// `iqm_ci` (BootstrapIqmInterval), `median` and `n_scores`; the list
// `probability_of_improvement` holds P(a > b) (ProbabilityOfImprovement) for
// every ordered pair of a phase's methods with curves of one length (score
// "auc") and of the zero-shot methods (score "reward"), as {phase, score, a,
// b, direction "a > b", p, ci, pairs, wins, ties, losses}; `aggregates`
// describes them in words. `seed` is the run's root seed.
nlohmann::json Summary(const std::string& name, const std::string& domain, int trials,
                       const std::vector<CurveSet>& curves,
                       const std::vector<ZeroShotScore>& zero_shot, std::uint64_t seed);

// Per method: across-trial mean, s.e. and bootstrap interval (streams above)
// of the per-trial task-mean reward and jumpstart, the reward's aggregates
// over its (trial, task) rewards (iqm, iqm_ci, median, n_scores), and
// `unstable_fraction`, the share of its rows flagged unstable; `seed` is the
// run's root seed.
nlohmann::json ZeroShotSummary(const std::vector<ZeroShotScore>& rows, std::uint64_t seed);

// JSON text with a trailing newline; NaN and the infinities become null
// (nlohmann's rule; in summary.json a null is an undefined statistic).
std::string DumpJson(const nlohmann::json& j);

}  // namespace tadell
