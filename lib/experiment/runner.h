// `tadell run`: the whole experiment of a config, written atomically into a
// results directory (docs/results.md).
#pragma once

#include <string>
#include <vector>

#include "experiment/config.h"

namespace tadell {

struct RunOptions {
  std::string out_dir;        // results directory (created)
  int threads = 1;            // worker threads; results do not depend on it
  std::string command_line;   // recorded in meta.json
  bool progress = true;       // progress display / log lines on stderr
};

// Runs every method and experiment of `config`. meta.json says `running`
// while it works, then `completed`, or `failed` with the error (which is
// rethrown).
void RunExperiment(const ExperimentConfig& config, const RunOptions& options);

}  // namespace tadell
