// The JSON results of a run: summary.json and the saved models
// (docs/results.md); the CSV files are the tables of experiment/rows.h.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "domains/domain.h"
#include "experiment/protocol.h"
#include "experiment/rows.h"
#include "learners/learner.h"

namespace tadell {

// The learning curves of one phase and method: values[trial][task][iteration].
struct CurveSet {
  std::string phase;
  std::string method;
  std::vector<std::vector<std::vector<double>>> values;
};

// The curve sets of curves.csv rows, in first-seen (phase, method) order,
// each with `trials` entries (a trial without rows is empty).
std::vector<CurveSet> CurveSets(const std::vector<CurveRow>& rows, int trials);

// The bootstrap intervals of summary.json (SPEC section 5, "Statistics"):
// BootstrapMeanInterval (experiment/statistics.h) with this many resamples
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
// The aggregates of rliable (Agarwal et al. 2021; experiment/statistics.h)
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
                       const std::vector<ZeroShotRow>& zero_shot, std::uint64_t seed);

// Per method: across-trial mean, s.e. and bootstrap interval (streams above)
// of the per-trial task-mean reward and jumpstart, the reward's aggregates
// over its (trial, task) rewards (iqm, iqm_ci, median, n_scores), and
// `unstable_fraction`, the share of its rows with spectral_radius >=
// kUnstableSpectralRadius (control/stability.h); `seed` is the run's root seed.
nlohmann::json ZeroShotSummary(const std::vector<ZeroShotRow>& rows, std::uint64_t seed);

// {"trial", "L", "D", "K"}: the mutual coherence of L, D and K = [L; D].
nlohmann::json Coherence(const LearnedModel& model, int trial);

// A saved model (models/<method>_trial<r>.json): L (and D), and for every
// training task its latest alpha, Gamma, phi, s, rho and theta = L s; for
// every test task its phi, zero-shot code s and theta. Beside them the
// settings that made those inputs, from `config`: pg.gamma_weight and the
// Gamma batch's episode length, and for descriptor methods
// descriptor.constant and how rho(t) was set (rho_auto, rho_scale), so the
// file alone re-computes L and D and says what its Gamma, rho and phi are.
nlohmann::json ModelJson(const std::string& method, int trial, const LearnedModel& model,
                         const ExperimentConfig& config, const std::vector<Presentation>& stream,
                         const std::vector<Eigen::VectorXd>& train_phi,
                         const std::vector<Eigen::VectorXd>& test_phi,
                         const std::vector<ZeroShotPolicy>* zero_shot);

// JSON text with a trailing newline; NaN and the infinities become null
// (nlohmann's rule; in summary.json a null is an undefined statistic).
std::string DumpJson(const nlohmann::json& j);

}  // namespace tadell
