// tadell: the command line. Argument parsing only: each subcommand's
// options are declared here and its work is one function of commands.h.
#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commands.h"
#include "core/check.h"
#include "core/interrupt.h"
#include "core/kernel.h"
#include "core/text.h"
#include "core/version.h"

namespace {

using tadell::cli::Args;

constexpr int kInputErrorStatus = 2;

// A path option given an empty value (`--out ''`) is an error, not the
// default.
const CLI::Validator kNonEmpty(
    [](std::string& value) {
      return value.empty() ? std::string("is empty; name a file or directory") : std::string();
    },
    "", "NonEmpty");

// --seed: a whole number 0..2^64-1 (CLI11 would wrap -1 to 2^64-1, and its
// range check prints the whole range of a double).
const CLI::Validator kSeed(
    [](std::string& value) {
      const bool digits = !value.empty() && value.size() <= 20 &&
                          std::all_of(value.begin(), value.end(),
                                      [](char c) { return c >= '0' && c <= '9'; });
      errno = 0;
      if (digits) (void)std::strtoull(value.c_str(), nullptr, 10);
      return digits && errno == 0 ? std::string()
                                  : "must be a whole number from 0 to 18446744073709551615, got '" +
                                        value + "'";
    },
    "SEED", "Seed");

const char* const kForceHelp =
    "move whatever the output directory holds aside to <dir>.old-<UTC time> first (a "
    "rename; nothing is deleted) and start afresh";

// The message for a first argument that is no subcommand: the closest name
// within 2 edits, or the list of them.
std::string UnknownCommand(const std::string& arg, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& n : names) {
    const std::size_t d = tadell::EditDistance(arg, n);
    if (d < best_distance) {
      best = n;
      best_distance = d;
    }
  }
  std::string msg = "unknown command '" + arg + "'";
  if (!best.empty()) return msg + "; did you mean '" + best + "'?";
  msg += "; the commands are";
  for (std::size_t i = 0; i < names.size(); ++i) msg += (i ? ", " : " ") + names[i];
  return msg + " (tadell --help)";
}

void AddThreads(CLI::App* sub, Args& a) {
  // Checked after parsing (ParseThreads): CLI::PositiveNumber's message
  // prints the whole range of a double.
  sub->add_option("--threads", a.threads, "worker threads (results do not depend on it)")
      ->type_name("N");
}

CLI::App* AddRun(CLI::App& app, Args& a) {
  auto* run = app.add_subcommand("run", "run every method and experiment of a config");
  run->add_option("config", a.config_file,
                  "experiment YAML file (with --resume DIR: default DIR/config.yaml)");
  run->add_option("overrides", a.overrides, "key.path=value overrides (e.g. trials=2)");
  run->add_option("--out", a.out_dir,
                  "results directory (default results/<name>/): new, empty, or holding a run of "
                  "this config")
      ->check(kNonEmpty);
  AddThreads(run, a);
  run->add_option("--shard", a.shard,
                  "I/N: run only the units (trials) whose index modulo N is I; combine the shards "
                  "with `tadell merge`");
  run->add_option("--resume", a.resume_dir,
                  "results directory of an interrupted run of this config: keep its complete "
                  "units, run the rest")
      ->check(kNonEmpty);
  run->add_flag("--force", a.force, kForceHelp);
  return run;
}

CLI::App* AddMerge(CLI::App& app, Args& a) {
  auto* merge =
      app.add_subcommand("merge", "combine the units of sharded runs into the result files");
  merge->add_option("dirs", a.dirs, "run directories holding units/ (the same config)")
      ->required();
  merge->add_option("--out", a.out_dir, "results directory (default: the first DIR)")
      ->check(kNonEmpty);
  merge->add_flag("--force", a.force, std::string(kForceHelp) + " (not one of the DIRs)");
  return merge;
}

CLI::App* AddConfigCommand(CLI::App& app, Args& a, const char* name, const char* help) {
  auto* sub = app.add_subcommand(name, help);
  sub->add_option("config", a.config_file, "experiment YAML file")->required();
  sub->add_option("overrides", a.overrides, "key.path=value overrides");
  return sub;
}

CLI::App* AddSweep(CLI::App& app, Args& a) {
  auto* sweep = app.add_subcommand(
      "sweep", "a run per combination of config values (docs/configuration.md, Sweeps)");
  sweep->add_option("config", a.config_file,
                    "experiment YAML file (with --resume DIR: default DIR/base.yaml)");
  sweep->add_option("overrides", a.overrides,
                    "key=v1,v2,... (an axis; 'key=[0,1]|[1,0]' for list values; k1,k2=... sets "
                    "keys together) or key=value (every point)");
  sweep->add_option("--grid", a.grid_file, "YAML file of axes, key: [values to try]")
      ->type_name("FILE")
      ->check(kNonEmpty);
  sweep->add_option("--out", a.out_dir,
                    "sweep directory (default results/<name>-sweep/): new, empty, or holding "
                    "this sweep")
      ->check(kNonEmpty);
  AddThreads(sweep, a);
  sweep->add_option("--shard", a.shard,
                    "I/N: run only the units whose index modulo N is I, numbering the units of "
                    "all points in a row; combine with `tadell merge DIR`");
  sweep->add_option("--resume", a.resume_dir,
                    "sweep directory of an interrupted sweep: keep its complete units, run the "
                    "rest")
      ->check(kNonEmpty);
  sweep->add_flag("--force", a.force, kForceHelp);
  sweep->add_flag("--units", a.count_units,
                  "print the number of units of the whole sweep and exit (for --shard)");
  sweep->add_flag("--dry-run", a.dry_run,
                  "print the points, their units and the directory, and exit");
  return sweep;
}

CLI::App* AddTune(CLI::App& app, Args& a) {
  auto* tune = app.add_subcommand(
      "tune", "a sweep on the tuning tasks, scored: k, mu, lambda and any key (docs/tuning.md)");
  tune->add_option("config", a.config_file,
                   "experiment YAML file (with --resume DIR: default DIR/base.yaml)");
  tune->add_option("overrides", a.overrides,
                   "key.path=value overrides (e.g. 'tune.k=[1,2]'), or key=v1,v2 axes swept "
                   "beside k, mu, lambda");
  tune->add_option("--grid", a.grid_file, "YAML file of further axes, key: [values to try]")
      ->type_name("FILE")
      ->check(kNonEmpty);
  tune->add_option("--out", a.out_dir, "tuning directory (default results/<name>-tune/)")
      ->check(kNonEmpty);
  AddThreads(tune, a);
  tune->add_option("--shard", a.shard, "I/N, as for sweep; `tadell merge DIR` scores the whole");
  tune->add_option("--resume", a.resume_dir,
                   "tuning directory of an interrupted tune: keep its complete units")
      ->check(kNonEmpty);
  tune->add_flag("--force", a.force, kForceHelp);
  tune->add_flag("--units", a.count_units, "print the number of units of the tune and exit");
  tune->add_flag("--dry-run", a.dry_run, "print the grid points, their units and the directory");
  return tune;
}

CLI::App* AddSimulate(CLI::App& app, Args& a) {
  tadell::SimulateRequest& sim = a.simulate;
  auto* simulate = app.add_subcommand("simulate", "one trajectory as CSV on stdout");
  simulate->add_option("--domain", sim.domain, "domain name")->required();
  simulate->add_option("--task", sim.task, "task parameters, name=value,...")->required();
  simulate->add_option("--x0", sim.x0, "start state, comma-separated")->required();
  auto* theta_opt =
      simulate->add_option("--theta", sim.theta, "policy gains, action-major, comma-separated");
  auto* actions_opt =
      simulate->add_option("--actions", sim.actions_file, "file of actions, one row per step")
      ->check(kNonEmpty);
  theta_opt->excludes(actions_opt);
  simulate->add_option("--sigma", sim.sigma, "policy noise std (default 0: deterministic)");
  simulate->add_option("--steps", sim.steps,
                       "steps (default 100 with --theta, all rows with --actions)");
  simulate->add_option("--seed", sim.seed, "seed of the policy noise")
      ->check(kSeed);
  simulate->add_option("--action-cost", sim.action_cost, "c_u of the reward (default 0.1)");
  simulate->add_option("--fail-reward", sim.fail_reward, "r_fail (default -10)");
  return simulate;
}

CLI::App* AddPredict(CLI::App& app, Args& a) {
  tadell::PredictRequest& pred = a.predict;
  auto* predict = app.add_subcommand(
      "predict", "zero-shot policy of a saved TaDeLL/TaDeMTL model for a new task, as JSON");
  predict->add_option("--model", pred.model, "RUN/models/<method>_trial<r>.json")->required()
      ->check(kNonEmpty);
  predict->add_option("--task", pred.task, "task parameters, name=value,... (all of them)")
      ->required();
  predict->add_flag("--simulate", pred.simulate, "also roll the policy out (its average reward)");
  predict->add_option("--x0", pred.x0, "start state for --simulate (default: the box's centre)");
  predict->add_option("--steps", pred.steps, "steps for --simulate (default: the run's horizon)");
  predict->add_option("--sigma", pred.sigma, "policy noise for --simulate (default 0)");
  predict->add_option("--seed", pred.seed, "seed of --simulate's noise")
      ->check(kSeed);
  return predict;
}

CLI::App* AddReport(CLI::App& app, Args& a) {
  auto* report =
      app.add_subcommand("report", "tables of finished runs' summary.json, side by side");
  report->add_option("dirs", a.dirs,
                     "run directories (each with summary.json); a sweep directory stands for its "
                     "points")
      ->required();
  report->add_option("--format", a.report_format, "text, markdown or json (default text)");
  return report;
}

// The first argument names no subcommand: CLI11 would say "argument was
// not expected".
bool IsUnknownCommand(CLI::App& app, const char* arg) {
  if (arg[0] == '-') return false;
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  if (std::find(names.begin(), names.end(), arg) != names.end()) return false;
  std::fprintf(stderr, "tadell: error: %s\n", UnknownCommand(arg, names).c_str());
  return true;
}

// The exit status of an error that ended a command.
int ReportError() {
  try {
    throw;
  } catch (const tadell::Interrupted& e) {
    std::fprintf(stderr, "tadell: %s; the finished units are kept: rerun with --resume\n",
                 e.what());
    return 128 + e.signal_number();
  } catch (const tadell::InputError& e) {
    std::fprintf(stderr, "tadell: error: %s\n", e.what());
    return kInputErrorStatus;
  } catch (const tadell::CheckError& e) {
    // A bug, not the user's input or environment: no build paths (ErrorText).
    std::fprintf(stderr, "tadell: %s\n", tadell::ErrorText(e).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "tadell: failed: out of memory\n");
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    // libstdc++'s "filesystem error: <what>: <cause> [<path>]", without its prefix.
    std::string what = e.what();
    const std::string prefix = "filesystem error: ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    std::fprintf(stderr, "tadell: failed: %s\n", what.c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tadell: failed: %s\n", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("tadell"));
  spdlog::set_pattern("[%H:%M:%S] %v");

  Args a;
  for (int i = 0; i < argc; ++i) a.command_line += (i ? " " : "") + std::string(argv[i]);
  a.threads = std::to_string(std::max(1u, std::thread::hardware_concurrency()));

  CLI::App app{"tadell: task-descriptor lifelong learning (TaDeLL, IJCAI 2016) experiments",
               "tadell"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print version, git revision and rollout kernel");
  std::string kernel;
  app.add_option("--kernel", kernel,
                 "rollout kernel: sse2, avx2 or avx512 (default: TADELL_KERNEL, else the widest "
                 "this CPU supports; every kernel gives the same results), before the command")
      ->type_name("K");
  CLI::App* run = AddRun(app, a);
  CLI::App* merge = AddMerge(app, a);
  CLI::App* units =
      AddConfigCommand(app, a, "units", "print the number of units (trials) of a config");
  CLI::App* sweep = AddSweep(app, a);
  CLI::App* tune = AddTune(app, a);
  CLI::App* validate =
      AddConfigCommand(app, a, "validate", "check a config and print it resolved");
  CLI::App* list =
      app.add_subcommand("list", "list registered domains, base learners, methods, experiments");
  CLI::App* simulate = AddSimulate(app, a);
  CLI::App* predict = AddPredict(app, a);
  CLI::App* report = AddReport(app, a);

  // No arguments: the help, as an error (a script that forgot its command
  // must not pass).
  if (argc < 2) {
    std::cout << app.help();
    return kInputErrorStatus;
  }
  if (IsUnknownCommand(app, argv[1])) return kInputErrorStatus;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kInputErrorStatus;
  }
  namespace cli = tadell::cli;
  try {
    // Chosen before any work: a kernel this CPU lacks, or a bad TADELL_KERNEL, fails here.
    if (!kernel.empty())
      tadell::SetActiveKernel(tadell::ParseKernel(kernel, "--kernel"));
    else
      (void)tadell::ActiveKernel();
    if (show_version) {
      std::printf("tadell %s (git %s, %s build, %s)\n%s\n", tadell::Version().c_str(),
                  tadell::GitRevision().c_str(), tadell::BuildType().c_str(),
                  tadell::Compiler().c_str(), tadell::KernelReport().c_str());
      return 0;
    }
    if (*run) return cli::Run(a);
    if (*merge) return cli::Merge(a);
    if (*units) return cli::Units(a);
    if (*sweep || *tune) return cli::Sweep(a, /*tune=*/static_cast<bool>(*tune));
    if (*validate) return cli::Validate(a);
    if (*list) return cli::List();
    if (*predict) return cli::Predict(a);
    if (*report) return cli::Report(a);
    if (*simulate) return cli::Simulate(a);
    std::cout << app.help();
    return kInputErrorStatus;
  } catch (...) {
    return ReportError();
  }
}
