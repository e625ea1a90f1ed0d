// The subcommands of `tadell`, one function each, over the arguments the
// command line parsed (tadell.cc). Each returns the process's exit status
// and lets InputError and other errors through to main's one handler.
#pragma once

#include <string>
#include <vector>

#include "rl/predict.h"
#include "rl/simulate.h"

namespace tadell::cli {

// Every option of every subcommand (CLI11 binds them here).
struct Args {
  std::string command_line;  // recorded in meta.json
  std::string config_file, out_dir, resume_dir, shard, grid_file, threads;
  std::vector<std::string> overrides;
  bool force = false;
  bool count_units = false;
  bool dry_run = false;
  std::vector<std::string> dirs;  // merge and report
  std::string report_format = "text";
  SimulateRequest simulate;
  PredictRequest predict;
};

int Run(Args args);
int Merge(const Args& args);
int Units(const Args& args);
int Sweep(Args args, bool tune);
int Validate(const Args& args);
int List();
int Predict(const Args& args);
int Report(const Args& args);
int Simulate(const Args& args);

}  // namespace tadell::cli
