// The interface through which a problem family (the RL protocol of lib/rl/,
// or any other: docs/design.md, "Problem families") plugs into the run
// machinery of lib/runs/: a loaded, validated config that knows its units,
// runs one unit into a JSON body, writes the result files of all its units,
// and names the numbers that sweeps tabulate and tune scores.
//
// Everything generic about a run (its directory and lock, meta.json, the
// unit files, shards, resume, merge, sweeps, the tune driver) is written
// once in lib/runs/ over this interface; nothing there knows a domain, a
// learner or a policy.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/progress.h"

namespace tadell {

struct SweepPlan;   // runs/sweep_plan.h
struct SweepPoint;  // runs/sweep_plan.h

// A point's tune score and the parts it averages, in order.
struct TuneScore {
  double score = 0.0;
  std::vector<std::pair<std::string, double>> parts;  // e.g. {"tadell_learning", -0.51}
};

// What writing a run's result files gives back.
struct WrittenResults {
  nlohmann::json summary;                          // what summary.json holds
  nlohmann::json meta = nlohmann::json::object();  // extra meta.json entries (e.g. timings)
};

// One loaded config of a problem family. Its units are independent: any
// process may compute any subset of them, in any order, and the result
// files are a function of all their bodies (in unit order) alone.
class RunConfig {
 public:
  virtual ~RunConfig() = default;

  // The run's name (results/<name>/ by default) and root seed.
  virtual const std::string& Name() const = 0;
  virtual std::uint64_t Seed() const = 0;
  // The resolved config as YAML: config.yaml of the run; its hash
  // (ConfigHash, runs/units.h) tells runs of different configs apart.
  virtual std::string ResolvedYaml() const = 0;
  // The resolved config with every value in one form where the family has
  // several for it (a column range x1..x3 and its columns), for telling
  // configs of equal values apart (sweep points); ResolvedYaml by default.
  virtual std::string CanonicalYaml() const { return ResolvedYaml(); }
  // For the log line of a run, e.g. "7 trials, domain sm".
  virtual std::string Describe() const = 0;
  // One sentence per thing the user should hear before the run (e.g. a
  // selected experiment that will record nothing with these settings).
  virtual std::vector<std::string> Warnings() const = 0;

  // The number of units, and the work of unit `unit` (its progress total).
  virtual int CountUnits() const = 0;
  virtual std::uint64_t UnitWork(int unit) const = 0;
  // Runs unit `unit`; `tick` is told of the work done, `progress` gets the
  // stage names. The body is stored in units/ and read back by the merge.
  virtual nlohmann::json RunUnit(int unit, int threads, const Tick& tick,
                                 Progress& progress) const = 0;
  // Throws std::runtime_error when `body` is not a complete unit body of
  // this family and format, or not of unit `unit`.
  virtual void CheckUnit(const nlohmann::json& body, int unit) const = 0;

  // The files a run of this config reads besides its config (its data):
  // --force never moves aside a directory that holds one.
  virtual std::vector<std::string> InputFiles() const { return {}; }

  // Every result file a run of this config may write besides config.yaml
  // and meta.json (for removing an earlier state's), and the directories of
  // such files (removed whole).
  virtual std::vector<std::string> ResultFiles() const = 0;
  virtual std::vector<std::string> ResultDirs() const = 0;
  // Writes the result files of the unit bodies (in unit order) into `dir`.
  virtual WrittenResults WriteResults(const std::filesystem::path& dir,
                                      const std::vector<nlohmann::json>& units) const = 0;

  // What a finished run prints at its end: a one-screen table of the run in
  // `dir` (the family's headline), ending with the line that names
  // `tadell report DIR` for the full report.
  virtual std::string Headline(const std::filesystem::path& dir) const = 0;
  // The headline numbers of a run's summary.json for sweep.csv, in order
  // (a missing or null number is NaN).
  virtual std::vector<std::pair<std::string, double>> HeadlineNumbers(
      const nlohmann::json& summary) const = 0;
  // `tadell tune`: the score of a point's summary.json (throws InputError
  // naming a missing entry), and the columns that name the point in
  // tune.csv before its score.
  virtual TuneScore Score(const nlohmann::json& summary) const = 0;
  virtual std::vector<std::pair<std::string, std::string>> TuneColumns(
      const SweepPlan& plan, const SweepPoint& point) const = 0;
};

// Reads a config file with overrides into the RunConfig of its family;
// throws config::ConfigError naming file, line and key.
using ConfigLoader = std::function<std::unique_ptr<RunConfig>(
    const std::string& file, const std::vector<std::string>& overrides)>;

// The plan of `tadell tune` for a config file (what the family tunes and
// how), from the command line's arguments and grid file.
using TunePlanner = std::function<SweepPlan(const std::string& config_file,
                                            const std::vector<std::string>& args,
                                            const std::string& grid_file)>;

}  // namespace tadell
