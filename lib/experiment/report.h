// `tadell report`: a finished run's summary.json read back as tables — per
// phase and method the first, last and area-under-the-curve rewards, per
// zero-shot method its reward and jumpstart (each the mean over trials with
// its 95% bootstrap interval) and the share of its unstable policies, beside
// the rewards an IQM column (rliable's interquartile mean of the
// per-(trial, task) scores with its trial-bootstrap interval), per phase a
// table of the probability of improvement P(row > column), and the paired
// comparisons with their direction spelled out ("tadell − pg_ella"). Several
// runs side by side, labelled by directory. Nothing is recomputed: every
// number is summary.json's; a summary without the newer fields shows none
// of them. `tadell run` ends with the shorter headline of
// experiment/headline.h instead.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tadell {

enum class ReportFormat { kText, kMarkdown, kJson };

// Throws InputError for a name other than text, markdown or json.
ReportFormat ParseReportFormat(const std::string& name);

// The report of the run directories `dirs` (each holding summary.json).
// Throws InputError naming a directory without a readable summary.json.
std::string Report(const std::vector<std::string>& dirs, ReportFormat format);

// The parsed summary.json of the run directory `dir`. Throws InputError
// naming `dir` when it is no directory or holds no summary.json, or the
// file when it is no JSON object.
nlohmann::json ReadRunSummary(const std::string& dir);

}  // namespace tadell
