// The table of a sweep's points: sweep.csv and the table printed at its end.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "runs/family.h"
#include "runs/sweep_plan.h"

namespace tadell {

struct SweepRow {
  SweepPoint point;
  std::string dir;  // the point's run directory
  nlohmann::json summary;
  std::vector<std::pair<std::string, double>> numbers;  // HeadlineNumbers
};

struct SweepResult {
  std::string out_dir;
  SweepKind kind = SweepKind::kSweep;  // who made the directory
  SweepPlan plan;
  std::vector<std::shared_ptr<const RunConfig>> configs;  // per point
  bool complete = false;                  // every point completed (rows filled)
  std::vector<SweepRow> rows;             // grid order; empty for a shard
  int units_computed = 0;
};

// sweep.csv: `point,label,<axis names>,<headline names>`, one row per point
// in grid order (values as YAML text, quoted when they hold a comma).
std::string SweepCsv(const SweepResult& result);
// The same as an aligned text table, then where the files are.
std::string SweepTable(const SweepResult& result);

}  // namespace tadell
