// The few lines `tadell run` ends with: the run's summary.json as one table
// of each method's learning, zero-shot and warm-start means with their 95%
// intervals, the comparisons the paper makes (docs/reproduction.md's claim
// table) among the methods the run has, and the `tadell report DIR` line
// that prints everything else. Nothing is recomputed: every number is
// summary.json's.
#pragma once

#include <string>

namespace tadell {

// The headline of the run directory `dir`: at most about 30 lines of at most
// 100 columns, whatever the run holds; the phases and methods a run lacks
// are left out. Throws InputError as Report does (no directory, no readable
// summary.json, or one of the wrong shape: ReadRunSummary).
std::string HeadlineReport(const std::string& dir);

}  // namespace tadell
