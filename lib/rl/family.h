// The RL protocol as a problem family of the run machinery (runs/family.h):
// a config's units are its trials (rl/trial.h), a unit's body is the
// trial's tables, models, coherence and timings, and the result files are
// the CSV tables, models/ and summary.json (docs/results.md).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rl/config.h"
#include "rl/trial.h"
#include "runs/family.h"
#include "runs/runner.h"

namespace tadell {

class RlRunConfig : public RunConfig {
 public:
  explicit RlRunConfig(ExperimentConfig config);

  const ExperimentConfig& config() const { return config_; }

  const std::string& Name() const override { return config_.name; }
  std::uint64_t Seed() const override { return config_.seed; }
  std::string ResolvedYaml() const override;
  std::string Describe() const override;
  std::vector<std::string> Warnings() const override;
  int CountUnits() const override { return config_.trials; }
  std::uint64_t UnitWork(int unit) const override;
  nlohmann::json RunUnit(int unit, int threads, const Tick& tick,
                         Progress& progress) const override;
  void CheckUnit(const nlohmann::json& body, int unit) const override;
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
  ExperimentConfig config_;     // as loaded: config.yaml, the hash
  ExperimentConfig effective_;  // EffectiveConfig(config_): what the trials run
};

// LoadExperimentConfig as a RunConfig (a ConfigLoader).
std::unique_ptr<RunConfig> LoadRlConfig(const std::string& file,
                                        const std::vector<std::string>& overrides);

// The number of units of a config (its trials), and its config hash.
int CountUnits(const ExperimentConfig& config);
std::string ConfigHash(const ExperimentConfig& config);

// Run (runs/runner.h) of an RL config.
RunSummary RunExperiment(const ExperimentConfig& config, const RunOptions& options);

// A trial's result as a unit body, and back; FromJson throws
// std::runtime_error naming what is missing or of the wrong type.
nlohmann::json TrialResultToJson(const TrialResult& result);
TrialResult TrialResultFromJson(const nlohmann::json& j);

// The headline numbers of a run, per-step rewards averaged over tasks and
// trials, read from its summary.json, for every phase it has:
//   <m>_learning    mean over iterations 0..N of method m's mean learning
//                   curve (every method of config.methods with curves),
//   <m>_final       the curve's last iteration,
//   <m>_zero_shot   the mean zero-shot reward (zero-shot methods),
//   <m>_warm_start  mean over iterations of the mean warm-start curve.
// A null (non-finite) entry is NaN.
std::vector<std::pair<std::string, double>> HeadlineNumbers(const nlohmann::json& summary,
                                                            const ExperimentConfig& config);

}  // namespace tadell
