// The supervised variant as a problem family of the run machinery
// (runs/family.h; docs/supervised.md): a config's units are its trials
// (supervised/trial.h), a unit's body is the trial's rows, saved models and
// timings, and the result files are supervised.csv, models/ and
// summary.json (docs/results.md, "Supervised runs").
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "runs/family.h"
#include "runs/sweep_plan.h"
#include "supervised/config.h"
#include "supervised/synthetic.h"
#include "supervised/task.h"

namespace tadell {

class SupervisedRunConfig : public RunConfig {
 public:
  // Loads the config's data (throws InputError naming file, column and
  // task for bad data).
  explicit SupervisedRunConfig(SupervisedConfig config);
  // With the data already loaded (LoadSupervisedRunConfig).
  SupervisedRunConfig(SupervisedConfig config, SupervisedData data, SyntheticTruth truth);

  const SupervisedConfig& config() const { return config_; }
  const SupervisedData& data() const { return data_; }

  const std::string& Name() const override { return config_.name; }
  std::uint64_t Seed() const override { return config_.seed; }
  std::string ResolvedYaml() const override;
  // ResolvedYaml with the CSV column ranges expanded (x1..x3 = x1, x2, x3).
  std::string CanonicalYaml() const override;
  std::string Describe() const override;
  std::vector<std::string> Warnings() const override;
  int CountUnits() const override { return config_.trials; }
  std::uint64_t UnitWork(int unit) const override;
  nlohmann::json RunUnit(int unit, int threads, const Tick& tick,
                         Progress& progress) const override;
  void CheckUnit(const nlohmann::json& body, int unit) const override;
  // The CSV data file and descriptor file (none for synthetic data).
  std::vector<std::string> InputFiles() const override;
  std::vector<std::string> ResultFiles() const override;
  std::vector<std::string> ResultDirs() const override { return {"models"}; }
  WrittenResults WriteResults(const std::filesystem::path& dir,
                              const std::vector<nlohmann::json>& units) const override;
  std::string Headline(const std::filesystem::path& dir) const override;
  std::vector<std::pair<std::string, double>> HeadlineNumbers(
      const nlohmann::json& summary) const override;
  TuneScore Score(const nlohmann::json& summary) const override;
  std::vector<std::pair<std::string, std::string>> TuneColumns(
      const SweepPlan& plan, const SweepPoint& point) const override;

 private:
  SupervisedConfig config_;
  SupervisedData data_;
  SyntheticTruth truth_;  // synthetic data only
};

// A ConfigLoader of supervised configs.
std::unique_ptr<RunConfig> LoadSupervisedRunConfig(const std::string& file,
                                                   const std::vector<std::string>& overrides);

// The plan of `tadell tune` for a supervised config (docs/tuning.md): the
// config with tuning=true, experiments=[learning, zero_shot] (and
// trials=tune.trials when not 0), the axes k, mu, lambda over tune.methods,
// then the axes of `args` and `grid_file`.
SweepPlan SupervisedTunePlan(const std::string& config_file, const std::vector<std::string>& args,
                             const std::string& grid_file);

// The tune score (docs/tuning.md, "Supervised"): the mean of the primary
// metric's <m>_learning for every learning method of config.methods and
// <m>_zero_shot for every zero-shot method but single_task.
TuneScore SupervisedScore(const nlohmann::json& summary, const SupervisedConfig& config);

// The end-of-run table of a supervised run's summary.json.
std::string SupervisedHeadline(const nlohmann::json& summary, const std::string& dir);

}  // namespace tadell
