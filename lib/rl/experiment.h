// The registry of experiments: every name a config's `experiments:` list
// can hold (`tadell list` prints them). An experiment is one stage of a
// trial (rl/trial.h): it reads the trial's shared context (tasks,
// stream, learners, zero-shot policies) and appends rows to the trial's
// tables. Each lives in its own file pair and registers itself in
// experiment.cc; CONTRIBUTING.md has the steps to add one.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/registry.h"

namespace tadell {

struct ExperimentConfig;  // config.h
struct TrialContext;      // trial.h
struct Tables;            // rows.h

struct ExperimentInfo {
  // Its place in a trial (the step order of docs/method.md, section 6; ties keep name order):
  // experiments run in ascending `step`, so rows land in a fixed order
  // whatever the order of the config's list.
  double step = 0;
  // The progress label of its stage, e.g. "learning curves".
  std::string stage;
  // The result files its rows go to (the rows' kFile, rows.h).
  std::vector<std::string> files;
  // The PG iterations it does in one trial (the progress total).
  std::function<std::uint64_t(const ExperimentConfig&, int trial)> work;
  // Runs it on one trial, appending to that trial's tables.
  std::function<void(TrialContext&, Tables&)> run;
};

using ExperimentRegistry = Registry<ExperimentInfo>;
const ExperimentRegistry& Experiments();

// The registry's entries in run order (ascending step).
std::vector<const ExperimentRegistry::Entry*> ExperimentsInRunOrder();

}  // namespace tadell
