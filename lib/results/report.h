// `tadell report`: a finished run's summary.json read back as tables — per
// phase and method the first, last and area-under-the-curve rewards, per
// zero-shot method its reward and jumpstart (each the mean over trials with
// its 95% bootstrap interval) and the share of its unstable policies, beside
// the rewards an IQM column (rliable's interquartile mean of the
// per-(trial, task) scores with its trial-bootstrap interval), per phase a
// table of the probability of improvement P(row > column), and the paired
// comparisons with their direction spelled out ("tadell − pg_ella"). Several
// runs side by side, each labelled by its name (summary.json's `name`) or,
// a sweep point, by its point's label; where two would share a label, by
// the shortest suffix of their paths that tells them apart. Nothing is
// recomputed: every number is summary.json's; a summary without the newer
// fields shows none of them. `tadell run` ends with the shorter headline of
// rl/headline.h instead.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tadell {

enum class ReportFormat { kText, kMarkdown, kJson };

// Throws InputError for a name other than text, markdown or json.
ReportFormat ParseReportFormat(const std::string& name);

// The report of the run directories `dirs` (each holding summary.json), in
// that order. A directory <sweep>/points/<label>/ of a sweep directory
// (one holding sweep.json) is labelled <label>; any other by its run's
// name, summary.json's (else config.yaml's), else by the directory itself.
// Runs that would share a label are each labelled by the last names of its
// path, as few as tell them apart (the full directory as given when none
// do: the same directory twice). json: per run {label, dir, rows, ...}.
// Throws InputError naming a directory without a readable summary.json,
// or the file and key of a malformed one (ReadRunSummary).
std::string Report(const std::vector<std::string>& dirs, ReportFormat format);

// The parsed summary.json of the run directory `dir`, checked whole
// (ValidateSummary, results/summary_schema.h). Throws InputError naming
// `dir` when it is no directory or holds no summary.json, the file when it
// is no JSON object, and the file and key path ("report: RUN/summary.json:
// phases.learning.tadell.auc.mean is a string, not a number or null") when
// it lacks a required key or holds a value of the wrong type.
nlohmann::json ReadRunSummary(const std::string& dir);

}  // namespace tadell
