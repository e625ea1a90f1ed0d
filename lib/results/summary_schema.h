// The shape of summary.json (docs/results.md, "summary.json"), checked whole
// before `tadell report` or the end-of-run headline reads a number of it
// (ReadRunSummary, results/report.h): a hand-edited file whose statistic is
// a string, or that lacks a key tadell always writes, is an input error
// naming the file and the key, never a table of "-".
//
// Required: what every summary.json tadell has written has (every version
// in the repository's history; Summary, results/summary.h): name, domain,
// trials, statistic, phases (per phase and method `iterations`; a cell's
// mean, se and n; a curve's mean and se), zero_shot (per method `reward`
// and `jumpstart`), and every key of an entry of a list (comparisons and
// the like, probability_of_improvement, coherence). Required once the
// summary has intervals (it has `bootstrap` or `comparisons`, which came
// with them, as has every committed summary but the first of
// results/runtime): bootstrap, comparisons, each cell's ci and each curve's
// ci_lo and ci_hi. Optional: what only some runs have (the cells first,
// last, auc and curve of a phase's method, absent for an empty curve; the
// keys the RL family adds beside Summary's, rl/family.cc: coherence, and
// with the appendix studies studies and study_comparisons) and what later
// versions added (zero_shot_vs_trained, a cell's values, iqm, iqm_ci,
// median and n_scores, a zero-shot method's unstable_fraction,
// probability_of_improvement, aggregates). Present, each is checked as
// strictly. A key the schema does not name is left alone (a later
// version's addition), as the report leaves it.
//
// Where a statistic belongs: a finite number or null (an undefined
// statistic); an interval (ci, iqm_ci): a list of two of them; a count (n,
// trials, wins, iteration, ...): an integer from 0 to 2^31 - 1 (the report
// reads them as int); bootstrap.seed: an integer from 0 to 2^64 - 1.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace tadell {

// Throws InputError "<file>: <path> is missing" for a required key that
// `summary` lacks, or "<file>: <path> is <what it is>, not <what belongs
// there>" (e.g. "phases.learning.tadell.curve.mean[3] is a string, not a
// number or null"), for the first such place it meets (top-level keys
// first, then phases, zero_shot, the lists and the optional maps). A key of
// the path that is not a plain name (letters, digits, _ and -) is quoted:
// studies.feature_subsets["m+d"].tadell.reward.mean.
void ValidateSummary(const nlohmann::json& summary, const std::string& file);

// ":line:column, key 'k', 1e400" of the first number in the JSON `text`
// that overflows a double (nlohmann's "number overflow" names no place), or
// "" when none does.
std::string JsonOverflowPlace(const std::string& text);

}  // namespace tadell
