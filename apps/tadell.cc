// tadell: the command line. Argument parsing only; the work is in lib/.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "config/loader.h"
#include "core/check.h"
#include "core/interrupt.h"
#include "core/version.h"
#include "domains/domain.h"
#include "experiment/config.h"
#include "experiment/experiment.h"
#include "experiment/run_dir.h"
#include "experiment/runner.h"
#include "experiment/predict.h"
#include "experiment/report.h"
#include "experiment/selection.h"
#include "experiment/simulate.h"
#include "experiment/sweep.h"
#include "experiment/tune.h"
#include "learners/learner.h"
#include "pg/estimators.h"

namespace {

constexpr int kInputErrorStatus = 2;

template <class R>
void PrintRegistry(const std::string& title, const R& registry) {
  std::printf("%s:\n", title.c_str());
  for (const auto& e : registry.entries())
    std::printf("  %-12s %s\n", e.name.c_str(), e.summary.c_str());
}

// Levenshtein distance, for "did you mean".
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// The message for a first argument that is no subcommand: the closest name
// within 2 edits, or the list of them.
std::string UnknownCommand(const std::string& arg, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_distance = 3;
  for (const auto& n : names) {
    const std::size_t d = EditDistance(arg, n);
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

// --threads N: a positive whole number.
int ParseThreads(const std::string& text) {
  const bool digits =
      !text.empty() && text.size() <= 9 &&
      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  const int n = digits ? std::stoi(text) : 0;
  if (n < 1) throw tadell::InputError("--threads must be a positive integer, got '" + text + "'");
  return n;
}

// --shard I/N into options.
void ParseShard(const std::string& shard, tadell::RunOptions* options) {
  const auto slash = shard.find('/');
  std::size_t end_i = 0, end_n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    options->shard_index = std::stoi(shard.substr(0, slash), &end_i);
    options->shard_count = std::stoi(shard.substr(slash + 1), &end_n);
  } catch (const std::exception&) {
    throw tadell::InputError("--shard '" + shard + "': expected I/N with whole numbers, e.g. 0/4");
  }
  if (end_i != slash || end_n != shard.size() - slash - 1 || options->shard_count < 1 ||
      options->shard_index < 0 || options->shard_index >= options->shard_count)
    throw tadell::InputError("--shard '" + shard + "': expected I/N with 0 <= I < N, e.g. 0/4");
}

// `sweep|tune [CONFIG] [args] --resume DIR`: the config is DIR/base.yaml
// when CONFIG is not given (the first key=value argument took its place).
void ResolveSweepConfig(const std::string& command, std::string* config_file,
                        std::vector<std::string>* args, const std::string& resume_dir) {
  std::error_code ec;
  if (!resume_dir.empty() && config_file->find('=') != std::string::npos &&
      !std::filesystem::exists(*config_file, ec)) {
    args->insert(args->begin(), *config_file);
    config_file->clear();
  }
  if (!config_file->empty()) return;
  if (resume_dir.empty())
    throw tadell::InputError(command + ": give the CONFIG (or --resume DIR to continue a " +
                             command + "); see tadell " + command + " --help");
  if (!tadell::IsSweepDir(resume_dir))
    throw tadell::InputError("--resume " + resume_dir + ": it holds no " + command +
                             " (no sweep.json); give the config: tadell " + command +
                             " CONFIG ... --resume " + resume_dir);
}

// A config argument that names a directory (a forgotten file name) is an
// input error, before the loader tries to read it.
void CheckConfigFile(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw tadell::InputError("config " + file + " is a directory, not a YAML file");
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("tadell"));
  spdlog::set_pattern("[%H:%M:%S] %v");

  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app{"tadell: task-descriptor lifelong learning (TaDeLL, IJCAI 2016) experiments",
               "tadell"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print version and git revision");

  std::string config_file, out_dir;
  std::vector<std::string> overrides;
  // Checked after parsing (ParseThreads): CLI::PositiveNumber's message
  // prints the whole range of a double.
  std::string threads_arg = std::to_string(std::max(1u, std::thread::hardware_concurrency()));
  bool force = false;
  const std::string force_help =
      "move whatever the output directory holds aside to <dir>.old-<UTC time> first (a "
      "rename; nothing is deleted) and start afresh";

  auto* run = app.add_subcommand("run", "run every method and experiment of a config");
  run->add_option("config", config_file,
                  "experiment YAML file (with --resume DIR: default DIR/config.yaml)");
  run->add_option("overrides", overrides, "key.path=value overrides (e.g. trials=2)");
  run->add_option("--out", out_dir,
                  "results directory (default results/<name>/): new, empty, or holding a run of "
                  "this config");
  run->add_option("--threads", threads_arg, "worker threads (results do not depend on it)")
      ->type_name("N");
  std::string shard, resume_dir;
  run->add_option("--shard", shard,
                  "I/N: run only the units (trials) whose index modulo N is I; combine the shards "
                  "with `tadell merge`");
  run->add_option("--resume", resume_dir,
                  "results directory of an interrupted run of this config: keep its complete "
                  "units, run the rest");
  run->add_flag("--force", force, force_help);

  std::vector<std::string> merge_dirs;
  auto* merge =
      app.add_subcommand("merge", "combine the units of sharded runs into the result files");
  merge->add_option("dirs", merge_dirs, "run directories holding units/ (the same config)")
      ->required();
  merge->add_option("--out", out_dir, "results directory (default: the first DIR)");
  merge->add_flag("--force", force, force_help + " (not one of the DIRs)");

  auto* units = app.add_subcommand("units", "print the number of units (trials) of a config");
  units->add_option("config", config_file, "experiment YAML file")->required();
  units->add_option("overrides", overrides, "key.path=value overrides");

  std::string grid_file;
  bool count_units = false;
  auto* sweep = app.add_subcommand(
      "sweep", "a run per combination of config values (docs/configuration.md, Sweeps)");
  sweep->add_option("config", config_file,
                    "experiment YAML file (with --resume DIR: default DIR/base.yaml)");
  sweep->add_option("overrides", overrides,
                    "key=v1,v2,... (an axis; 'key=[0,1]|[1,0]' for list values; k1,k2=... sets "
                    "keys together) or key=value (every point)");
  sweep->add_option("--grid", grid_file, "YAML file of axes, key: [values to try]");
  sweep->add_option("--out", out_dir,
                    "sweep directory (default results/<name>-sweep/): new, empty, or holding "
                    "this sweep");
  sweep->add_option("--threads", threads_arg, "worker threads (results do not depend on it)")
      ->type_name("N");
  sweep->add_option("--shard", shard,
                    "I/N: run only the units whose index modulo N is I, numbering the units of "
                    "all points in a row; combine with `tadell merge DIR`");
  sweep->add_option("--resume", resume_dir,
                    "sweep directory of an interrupted sweep: keep its complete units, run the "
                    "rest");
  sweep->add_flag("--force", force, force_help);
  sweep->add_flag("--units", count_units,
                  "print the number of units of the whole sweep and exit (for --shard)");
  bool dry_run = false;
  sweep->add_flag("--dry-run", dry_run,
                  "print the points, their units and the directory, and exit");

  auto* tune = app.add_subcommand(
      "tune", "a sweep on the tuning tasks, scored: k, mu, lambda and any key (docs/tuning.md)");
  tune->add_option("config", config_file,
                   "experiment YAML file (with --resume DIR: default DIR/base.yaml)");
  tune->add_option("overrides", overrides,
                   "key.path=value overrides (e.g. 'tune.k=[1,2]'), or key=v1,v2 axes swept "
                   "beside k, mu, lambda");
  tune->add_option("--grid", grid_file, "YAML file of further axes, key: [values to try]");
  tune->add_option("--out", out_dir, "tuning directory (default results/<name>-tune/)");
  tune->add_option("--threads", threads_arg, "worker threads (results do not depend on it)")
      ->type_name("N");
  tune->add_option("--shard", shard, "I/N, as for sweep; `tadell merge DIR` scores the whole");
  tune->add_option("--resume", resume_dir,
                   "tuning directory of an interrupted tune: keep its complete units");
  tune->add_flag("--force", force, force_help);
  tune->add_flag("--units", count_units, "print the number of units of the tune and exit");
  tune->add_flag("--dry-run", dry_run, "print the grid points, their units and the directory");

  auto* validate = app.add_subcommand("validate", "check a config and print it resolved");
  validate->add_option("config", config_file, "experiment YAML file")->required();
  validate->add_option("overrides", overrides, "key.path=value overrides");

  app.add_subcommand("list", "list registered domains, base learners, methods, experiments");

  tadell::SimulateRequest sim;
  auto* simulate = app.add_subcommand("simulate", "one trajectory as CSV on stdout");
  simulate->add_option("--domain", sim.domain, "domain name")->required();
  simulate->add_option("--task", sim.task, "task parameters, name=value,...")->required();
  simulate->add_option("--x0", sim.x0, "start state, comma-separated")->required();
  auto* theta_opt =
      simulate->add_option("--theta", sim.theta, "policy gains, action-major, comma-separated");
  auto* actions_opt =
      simulate->add_option("--actions", sim.actions_file, "file of actions, one row per step");
  theta_opt->excludes(actions_opt);
  simulate->add_option("--sigma", sim.sigma, "policy noise std (default 0: deterministic)");
  simulate->add_option("--steps", sim.steps,
                       "steps (default 100 with --theta, all rows with --actions)");
  simulate->add_option("--seed", sim.seed, "seed of the policy noise");
  simulate->add_option("--action-cost", sim.action_cost, "c_u of the reward (default 0.1)");
  simulate->add_option("--fail-reward", sim.fail_reward, "r_fail (default -10)");

  tadell::PredictRequest pred;
  auto* predict = app.add_subcommand(
      "predict", "zero-shot policy of a saved TaDeLL/TaDeMTL model for a new task, as JSON");
  predict->add_option("--model", pred.model, "RUN/models/<method>_trial<r>.json")->required();
  predict->add_option("--task", pred.task, "task parameters, name=value,... (all of them)")
      ->required();
  predict->add_flag("--simulate", pred.simulate, "also roll the policy out (its average reward)");
  predict->add_option("--x0", pred.x0, "start state for --simulate (default: the box's centre)");
  predict->add_option("--steps", pred.steps, "steps for --simulate (default: the run's horizon)");
  predict->add_option("--sigma", pred.sigma, "policy noise for --simulate (default 0)");
  predict->add_option("--seed", pred.seed, "seed of --simulate's noise");

  std::vector<std::string> report_dirs;
  std::string report_format = "text";
  auto* report =
      app.add_subcommand("report", "tables of finished runs' summary.json, side by side");
  report->add_option("dirs", report_dirs,
                     "run directories (each with summary.json); a sweep directory stands for its "
                     "points")
      ->required();
  report->add_option("--format", report_format, "text, markdown or json (default text)");

  // No arguments: the help, as an error (a script that forgot its command
  // must not pass).
  if (argc < 2) {
    std::cout << app.help();
    return kInputErrorStatus;
  }
  // An unknown command would be CLI11's "argument was not expected".
  if (argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::fprintf(stderr, "tadell: error: %s\n", UnknownCommand(argv[1], names).c_str());
      return kInputErrorStatus;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kInputErrorStatus;
  }

  try {
    if (show_version) {
      std::printf("tadell %s (git %s, %s build, %s)\n", tadell::Version().c_str(),
                  tadell::GitRevision().c_str(), tadell::BuildType().c_str(),
                  tadell::Compiler().c_str());
      return 0;
    }
    if (*run) {
      const int threads = ParseThreads(threads_arg);
      if (!out_dir.empty()) tadell::CheckDirArgument("--out", out_dir);
      if (!resume_dir.empty()) {
        tadell::CheckDirArgument("--resume", resume_dir);
        if (!out_dir.empty() && out_dir != resume_dir)
          throw tadell::InputError("--resume DIR and --out name different directories (" +
                                   resume_dir + ", " + out_dir +
                                   "); --resume is the output directory");
        // `run --resume DIR [overrides]`: the first override took CONFIG's place.
        std::error_code ec;
        if (config_file.find('=') != std::string::npos &&
            !std::filesystem::exists(config_file, ec)) {
          overrides.insert(overrides.begin(), config_file);
          config_file.clear();
        }
        if (config_file.empty()) {
          std::error_code ec2;
          if (!std::filesystem::is_directory(resume_dir, ec2))
            throw tadell::InputError("--resume " + resume_dir +
                                     ": no such directory, so there is no run to resume");
          config_file = (std::filesystem::path(resume_dir) / "config.yaml").string();
          if (!std::filesystem::is_regular_file(config_file, ec2))
            throw tadell::InputError("--resume " + resume_dir +
                                     ": it holds no run to resume (no config.yaml); give the "
                                     "config: tadell run CONFIG --resume " +
                                     resume_dir);
        }
      }
      if (config_file.empty())
        throw tadell::InputError(
            "run: give the CONFIG to run (or --resume DIR to continue a run); see tadell run "
            "--help");
      CheckConfigFile(config_file);
      const tadell::ExperimentConfig config = tadell::LoadExperimentConfig(config_file, overrides);
      tadell::CheckRunName(config.name);
      tadell::RunOptions options;
      options.out_dir = out_dir.empty() ? "results/" + config.name : out_dir;
      options.force = force;
      if (!resume_dir.empty()) {
        options.out_dir = resume_dir;
        options.resume = true;
      }
      if (!shard.empty()) ParseShard(shard, &options);
      options.threads = threads;
      options.command_line = command_line;
      for (const auto& w : tadell::NothingToComputeWarnings(config)) spdlog::warn("{}", w);
      tadell::InstallInterruptHandlers();
      const tadell::RunSummary summary = tadell::RunExperiment(config, options);
      const std::string finished =
          summary.completed_at.empty() ? "" : " (finished " + summary.completed_at + ")";
      if (summary.unchanged && options.shard_count > 1)
        spdlog::info(
            "{} already holds this config's shard {}, completed{}: nothing was run or written",
            options.out_dir, shard, finished);
      else if (summary.unchanged)
        spdlog::info(
            "{} already holds the completed run of this config{}: nothing was run or written; "
            "--resume {} rewrites its result files from its units, --force moves it aside and "
            "runs again",
            options.out_dir, finished, options.out_dir);
      else if (options.shard_count > 1)
        spdlog::info("shard done: {} (merge with `tadell merge`)", options.out_dir);
      else
        spdlog::info("done: {}", options.out_dir);
      // The finished run's tables (`tadell report DIR` prints them again).
      if (options.shard_count == 1)
        std::cout << tadell::Report({options.out_dir}, tadell::ReportFormat::kText);
      return 0;
    }
    if (*merge) {
      if (!out_dir.empty()) tadell::CheckDirArgument("--out", out_dir);
      tadell::RunOptions options;
      options.command_line = command_line;
      options.force = force;
      if (std::any_of(merge_dirs.begin(), merge_dirs.end(), tadell::IsSweepDir)) {
        // A sweep's shards share its directory: one at a time, merged in place.
        if (merge_dirs.size() != 1 || !out_dir.empty() || force)
          throw tadell::InputError(
              "merge of a sweep: name its one directory (its shards share it), without --out "
              "or --force");
        const tadell::SweepResult result = tadell::MergeSweep(merge_dirs[0], options);
        if (result.kind == tadell::SweepKind::kTune) {
          const tadell::TuneResult tuned = tadell::FinishTune(result);
          std::cout << tadell::TuneReport(tuned.rows, tuned.plan);
        } else {
          std::cout << tadell::SweepTable(result);
        }
        spdlog::info("merged the sweep: {}", merge_dirs[0]);
        return 0;
      }
      const tadell::RunSummary summary = tadell::MergeRuns(merge_dirs, out_dir, options);
      if (summary.unchanged)
        spdlog::info(
            "{} already holds the completed run of this config{}: nothing was written",
            summary.out_dir,
            summary.completed_at.empty() ? "" : " (finished " + summary.completed_at + ")");
      else
        spdlog::info("merged: {}", summary.out_dir);
      return 0;
    }
    if (*units) {
      CheckConfigFile(config_file);
      const tadell::ExperimentConfig config = tadell::LoadExperimentConfig(config_file, overrides);
      std::printf("%d\n", tadell::CountUnits(config));
      return 0;
    }
    if (*sweep || *tune) {
      const tadell::SweepKind kind = *sweep ? tadell::SweepKind::kSweep : tadell::SweepKind::kTune;
      const std::string command = tadell::ToString(kind);
      const int threads = ParseThreads(threads_arg);
      if (!out_dir.empty()) tadell::CheckDirArgument("--out", out_dir);
      if (!resume_dir.empty()) {
        tadell::CheckDirArgument("--resume", resume_dir);
        if (!out_dir.empty() && out_dir != resume_dir)
          throw tadell::InputError("--resume DIR and --out name different directories (" +
                                   resume_dir + ", " + out_dir +
                                   "); --resume is the output directory");
      }
      ResolveSweepConfig(command, &config_file, &overrides, resume_dir);
      tadell::SweepPlan plan;
      if (config_file.empty()) {
        // --resume DIR alone: the plan and config it was started with.
        if (!overrides.empty() || !grid_file.empty())
          throw tadell::InputError("--resume " + resume_dir +
                                   " without CONFIG continues its own plan: give CONFIG with "
                                   "the arguments to check them against it");
        const tadell::StoredSweep stored = tadell::ReadStoredSweep(resume_dir);
        if (stored.kind != kind)
          throw tadell::InputError(resume_dir + " was made by `tadell " +
                                   tadell::ToString(stored.kind) + "`: continue it with tadell " +
                                   tadell::ToString(stored.kind) + " --resume " + resume_dir);
        config_file = stored.config_file;
        plan = stored.plan;
      } else {
        CheckConfigFile(config_file);
        plan = *sweep ? tadell::PlanFromArguments(overrides, grid_file)
                      : tadell::TunePlan(config_file, overrides, grid_file);
      }
      // Every point's config first, so that a bad override is named even
      // when nothing varies.
      const std::vector<tadell::ExperimentConfig> configs =
          tadell::LoadPointConfigs(config_file, plan);
      if (*sweep && plan.axes.empty())
        throw tadell::InputError(
            "sweep: nothing varies; give an axis key=v1,v2 (or --grid FILE), or use tadell run");
      if (count_units) {
        std::printf("%d\n", tadell::CountSweepUnits(configs));
        return 0;
      }
      tadell::RunOptions options;
      options.out_dir = !resume_dir.empty() ? resume_dir
                        : !out_dir.empty()  ? out_dir
                                            : "results/" +
                                                 tadell::LoadExperimentConfig(config_file,
                                                                              plan.fixed)
                                                     .name +
                                                 "-" + command;
      if (dry_run) {
        // The first line is read by scripts/slurm/submit.sh.
        std::printf("%s: %zu points, %d units into %s\n", command.c_str(), plan.points.size(),
                    tadell::CountSweepUnits(configs), options.out_dir.c_str());
        for (std::size_t i = 0; i < plan.points.size(); ++i)
          std::printf("  %zu  %s  (%d units)\n", i, plan.points[i].label.c_str(),
                      tadell::CountUnits(configs[i]));
        return 0;
      }
      options.resume = !resume_dir.empty();
      options.threads = threads;
      options.force = force;
      options.command_line = command_line;
      if (!shard.empty()) ParseShard(shard, &options);
      for (const auto& w : tadell::NothingToComputeWarnings(configs.front())) spdlog::warn("{}", w);
      spdlog::info("{} {} points ({} units) into {}", *sweep ? "sweeping" : "tuning",
                   plan.points.size(), tadell::CountSweepUnits(configs), options.out_dir);
      tadell::InstallInterruptHandlers();
      if (*tune) {
        const tadell::TuneResult result =
            tadell::RunTune(config_file, plan, options);
        if (options.shard_count > 1) {
          spdlog::info("shard done: {} (merge and score with `tadell merge {}`)", options.out_dir,
                       options.out_dir);
          return 0;
        }
        std::cout << tadell::TuneReport(result.rows, result.plan);
        spdlog::info("done: {}/tune.csv, {}/best.yaml", options.out_dir, options.out_dir);
        return 0;
      }
      const tadell::SweepResult result =
          tadell::RunSweep(config_file, plan, options, tadell::SweepKind::kSweep);
      if (options.shard_count > 1) {
        spdlog::info("shard done: {} (merge with `tadell merge {}`)", options.out_dir,
                     options.out_dir);
        return 0;
      }
      std::cout << tadell::SweepTable(result);
      return 0;
    }
    if (*validate) {
      CheckConfigFile(config_file);
      const tadell::ExperimentConfig config = tadell::LoadExperimentConfig(config_file, overrides);
      std::cout << tadell::ResolvedYaml(config);
      return 0;
    }
    if (app.got_subcommand("list")) {
      PrintRegistry("domains", tadell::Domains());
      PrintRegistry("base learners", tadell::BaseLearners());
      std::printf("methods:\n");
      for (const auto& e : tadell::Methods().entries()) {
        const tadell::MethodInfo& m = e.value;
        std::string traits;
        auto add = [&traits](bool on, const char* what) {
          if (on) traits += (traits.empty() ? "" : ", ") + std::string(what);
        };
        add(m.theta_init_baseline, "theta_init baseline");
        add(m.zero_shot, "zero-shot");
        add(m.uses_descriptors, "descriptors");
        add(m.tunable(), "tunable");
        add(m.studied, "studied");
        add(m.probes_tasks, "probes tasks");
        add(!m.learning_curve, "no learning curve");
        std::printf("  %-12s %s%s\n", e.name.c_str(), e.summary.c_str(),
                    traits.empty() ? "" : (" [" + traits + "]").c_str());
      }
      std::printf("experiments (in the order a trial runs them):\n");
      for (const auto* e : tadell::ExperimentsInRunOrder())
        std::printf("  %-16s %s\n", e->name.c_str(), e->summary.c_str());
      return 0;
    }
    if (*predict) {
      std::cout << tadell::Predict(pred).dump(2) << "\n";
      return 0;
    }
    if (*report) {
      // A sweep directory stands for its points, in grid order.
      std::vector<std::string> dirs;
      for (const std::string& d : report_dirs) {
        if (!tadell::IsSweepDir(d)) {
          dirs.push_back(d);
          continue;
        }
        for (const auto& p : tadell::ReadStoredSweep(d).plan.points)
          dirs.push_back((std::filesystem::path(d) / "points" / p.label).string());
      }
      std::cout << tadell::Report(dirs, tadell::ParseReportFormat(report_format));
      return 0;
    }
    if (*simulate) {
      std::cout << tadell::SimulateCsv(sim);
      return 0;
    }
    std::cout << app.help();
    return kInputErrorStatus;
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
