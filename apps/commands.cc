#include "commands.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <spdlog/spdlog.h>

#include "core/check.h"
#include "core/interrupt.h"
#include "domains/domain.h"
#include "families/families.h"
#include "learners/learner.h"
#include "pg/estimators.h"
#include "results/report.h"
#include "rl/experiment.h"
#include "runs/arguments.h"
#include "runs/run_dir.h"
#include "runs/runner.h"
#include "runs/sweep.h"
#include "runs/tune.h"

namespace tadell::cli {

namespace {

template <class R>
void PrintRegistry(const std::string& title, const R& registry) {
  std::printf("%s:\n", title.c_str());
  for (const auto& e : registry.entries())
    std::printf("  %-12s %s\n", e.name.c_str(), e.summary.c_str());
}

// What a finished (or already complete) run says on stderr.
void LogRunEnd(const RunSummary& summary, const RunOptions& options, const std::string& shard) {
  const std::string finished =
      summary.completed_at.empty() ? "" : " (finished " + summary.completed_at + ")";
  if (summary.unchanged && options.shard_count > 1)
    spdlog::info("{} already holds this config's shard {}, completed{}: nothing was run or written",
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
}

// The sweep's or tune's plan and base config: from the arguments, or with
// --resume DIR alone the ones DIR stored.
SweepPlan SweepPlanOf(Args& args, const std::string& command, bool tune) {
  if (!args.config_file.empty()) {
    return tune ? AnyTunePlan(args.config_file, args.overrides, args.grid_file)
                : PlanFromArguments(args.overrides, args.grid_file);
  }
  if (!args.overrides.empty() || !args.grid_file.empty())
    throw InputError("--resume " + args.resume_dir +
                     " without CONFIG continues its own plan: give CONFIG with the arguments to "
                     "check them against it");
  const StoredSweep stored = ReadStoredSweep(args.resume_dir);
  if (ToString(stored.kind) != command)
    throw InputError(args.resume_dir + " was made by `tadell " + ToString(stored.kind) +
                     "`: continue it with tadell " + ToString(stored.kind) + " --resume " +
                     args.resume_dir);
  args.config_file = stored.config_file;
  return stored.plan;
}

// `--dry-run`: the points, their units and the directory.
void PrintPlan(const std::string& command, const SweepPlan& plan,
               const std::vector<std::shared_ptr<const RunConfig>>& configs,
               const std::string& out_dir) {
  // The first line is read by scripts/slurm/submit.sh.
  std::printf("%s: %zu points, %d units into %s\n", command.c_str(), plan.points.size(),
              CountSweepUnits(configs), out_dir.c_str());
  for (std::size_t i = 0; i < plan.points.size(); ++i)
    std::printf("  %zu  %s  (%d units)\n", i, plan.points[i].label.c_str(),
                configs[i]->CountUnits());
}

// Runs a planned sweep or tune and prints its table.
int RunPlannedSweep(const Args& args, const SweepPlan& plan, const RunOptions& options,
                    bool tune) {
  InstallInterruptHandlers();
  if (tune) {
    const TuneResult result = RunTune(args.config_file, plan, options, LoadAnyConfig);
    if (options.shard_count > 1) {
      spdlog::info("shard done: {} (merge and score with `tadell merge {}`)", options.out_dir,
                   options.out_dir);
      return 0;
    }
    std::cout << TuneReport(result.rows, result.plan);
    spdlog::info("done: {}/tune.csv, {}/best.yaml", options.out_dir, options.out_dir);
    return 0;
  }
  const SweepResult result =
      RunSweep(args.config_file, plan, options, LoadAnyConfig, SweepKind::kSweep);
  if (options.shard_count > 1) {
    spdlog::info("shard done: {} (merge with `tadell merge {}`)", options.out_dir,
                 options.out_dir);
    return 0;
  }
  std::cout << SweepTable(result);
  return 0;
}

}  // namespace

int Run(Args args) {
  const int threads = ParseThreads(args.threads);
  CheckOutAndResume(args.out_dir, args.resume_dir);
  ResolveConfigArgument("run", ResumeKind::kRun, args.resume_dir, &args.config_file,
                        &args.overrides);
  const std::unique_ptr<RunConfig> config = LoadAnyConfig(args.config_file, args.overrides);
  CheckRunName(config->Name());
  RunOptions options;
  options.out_dir = args.out_dir.empty() ? "results/" + config->Name() : args.out_dir;
  options.force = args.force;
  options.inputs = {args.config_file};
  if (!args.resume_dir.empty()) {
    options.out_dir = args.resume_dir;
    options.resume = true;
  }
  if (!args.shard.empty()) ParseShard(args.shard, &options);
  options.threads = threads;
  options.command_line = args.command_line;
  for (const auto& w : config->Warnings()) spdlog::warn("{}", w);
  InstallInterruptHandlers();
  const RunSummary summary = tadell::Run(*config, options);
  LogRunEnd(summary, options, args.shard);
  // The finished run's headline (`tadell report DIR` prints every table).
  if (options.shard_count == 1) std::cout << config->Headline(options.out_dir);
  return 0;
}

int Merge(const Args& args) {
  if (!args.out_dir.empty()) CheckDirArgument("--out", args.out_dir);
  RunOptions options;
  options.command_line = args.command_line;
  options.force = args.force;
  if (std::any_of(args.dirs.begin(), args.dirs.end(), IsSweepDir)) {
    // A sweep's shards share its directory: one at a time, merged in place.
    if (args.dirs.size() != 1 || !args.out_dir.empty() || args.force)
      throw InputError(
          "merge of a sweep: name its one directory (its shards share it), without --out or "
          "--force");
    const SweepResult result = MergeSweep(args.dirs[0], options, LoadAnyConfig);
    if (result.kind == SweepKind::kTune) {
      const TuneResult tuned = FinishTune(result);
      std::cout << TuneReport(tuned.rows, tuned.plan);
    } else {
      std::cout << SweepTable(result);
    }
    spdlog::info("merged the sweep: {}", args.dirs[0]);
    return 0;
  }
  const RunSummary summary = MergeRuns(args.dirs, args.out_dir, options, LoadAnyConfig);
  if (summary.unchanged)
    spdlog::info("{} already holds the completed run of this config{}: nothing was written",
                 summary.out_dir,
                 summary.completed_at.empty() ? "" : " (finished " + summary.completed_at + ")");
  else
    spdlog::info("merged: {}", summary.out_dir);
  return 0;
}

int Units(const Args& args) {
  std::string file = args.config_file;
  std::vector<std::string> overrides = args.overrides;
  ResolveConfigArgument("units", ResumeKind::kRun, "", &file, &overrides);
  std::printf("%d\n", LoadAnyConfig(file, overrides)->CountUnits());
  return 0;
}

int Sweep(Args args, bool tune) {
  const std::string command = tune ? "tune" : "sweep";
  const int threads = ParseThreads(args.threads);
  CheckOutAndResume(args.out_dir, args.resume_dir);
  ResolveConfigArgument(command, ResumeKind::kSweep, args.resume_dir, &args.config_file,
                        &args.overrides);
  const SweepPlan plan = SweepPlanOf(args, command, tune);
  // Every point's config first, so that a bad override is named even when
  // nothing varies.
  const auto configs = LoadPointConfigs(args.config_file, plan, LoadAnyConfig);
  if (!tune && plan.axes.empty())
    throw InputError(
        "sweep: nothing varies; give an axis key=v1,v2 (or --grid FILE), or use tadell run");
  // Every check of the real run, before --units and --dry-run answer.
  RunOptions options;
  if (!args.shard.empty()) ParseShard(args.shard, &options);
  if (args.count_units) {
    std::printf("%d\n", CountSweepUnits(configs));
    return 0;
  }
  options.out_dir = !args.resume_dir.empty() ? args.resume_dir
                    : !args.out_dir.empty()  ? args.out_dir
                                             : "results/" +
                                                  LoadAnyConfig(args.config_file, plan.fixed)->Name() +
                                                  "-" + command;
  if (args.dry_run) {
    PrintPlan(command, plan, configs, options.out_dir);
    return 0;
  }
  options.resume = !args.resume_dir.empty();
  options.threads = threads;
  options.force = args.force;
  options.command_line = args.command_line;
  for (const auto& c : configs)
    for (const std::string& f : c->InputFiles()) options.inputs.push_back(f);
  for (const auto& w : configs.front()->Warnings()) spdlog::warn("{}", w);
  spdlog::info("{} {} points ({} units) into {}", tune ? "tuning" : "sweeping",
               plan.points.size(), CountSweepUnits(configs), options.out_dir);
  return RunPlannedSweep(args, plan, options, tune);
}

int Validate(const Args& args) {
  std::string file = args.config_file;
  std::vector<std::string> overrides = args.overrides;
  ResolveConfigArgument("validate", ResumeKind::kRun, "", &file, &overrides);
  std::cout << LoadAnyConfig(file, overrides)->ResolvedYaml();
  return 0;
}

int List() {
  PrintRegistry("problem families", Families());
  PrintRegistry("domains", Domains());
  PrintRegistry("base learners", BaseLearners());
  std::printf("methods:\n");
  for (const auto& e : Methods().entries()) {
    const MethodInfo& m = e.value;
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
  for (const auto* e : ExperimentsInRunOrder())
    std::printf("  %-16s %s\n", e->name.c_str(), e->summary.c_str());
  return 0;
}

int Predict(const Args& args) {
  // predict is the RL family's: a model of another family's run is named
  // as such, not read with the RL config's rules.
  const std::filesystem::path config = std::filesystem::path(args.predict.model).parent_path().parent_path() / "config.yaml";
  std::error_code ec;
  if (std::filesystem::is_regular_file(config, ec))
    if (const std::string family = FamilyOf(config.string()); family != "rl")
      throw InputError("--model " + args.predict.model + ": a model of a " + family + " run (" +
                       config.string() + " says family: " + family +
                       "); predict gives the zero-shot policy of an RL run's saved TaDeLL or "
                       "TaDeMTL model for new task parameters (--task); a " + family +
                       " model file holds its test tasks' zero-shot models itself (test[].theta)");
  std::cout << tadell::Predict(args.predict).dump(2) << "\n";
  return 0;
}

int Report(const Args& args) {
  // A sweep directory stands for its points, in grid order.
  std::vector<std::string> dirs;
  for (const std::string& d : args.dirs) {
    if (!IsSweepDir(d)) {
      dirs.push_back(d);
      continue;
    }
    for (const auto& p : ReadStoredSweep(d).plan.points)
      dirs.push_back((std::filesystem::path(d) / "points" / p.label).string());
  }
  std::cout << tadell::Report(dirs, ParseReportFormat(args.report_format));
  return 0;
}

int Simulate(const Args& args) {
  std::cout << SimulateCsv(args.simulate);
  return 0;
}

}  // namespace tadell::cli
