// tadell: the command line. Argument parsing only; the work is in lib/.
#include <cstdio>
#include <iostream>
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
#include "experiment/runner.h"
#include "experiment/simulate.h"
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

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("tadell"));
  spdlog::set_pattern("[%H:%M:%S] %v");

  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);

  CLI::App app{"tadell: task-descriptor lifelong learning (TaDeLL, IJCAI 2016) experiments"};
  app.require_subcommand(0, 1);
  bool show_version = false;
  app.add_flag("--version", show_version, "print version and git revision");

  std::string config_file, out_dir;
  std::vector<std::string> overrides;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  auto* run = app.add_subcommand("run", "run every method and experiment of a config");
  run->add_option("config", config_file, "experiment YAML file")->required();
  run->add_option("overrides", overrides, "key.path=value overrides (e.g. trials=2)");
  run->add_option("--out", out_dir, "results directory (default results/<name>/)");
  run->add_option("--threads", threads, "worker threads (results do not depend on it)")
      ->check(CLI::PositiveNumber);
  std::string shard, resume_dir;
  run->add_option("--shard", shard,
                  "I/N: run only the units (trials) whose index modulo N is I; combine the shards "
                  "with `tadell merge`");
  run->add_option("--resume", resume_dir,
                  "results directory of an interrupted run: keep its complete units, run the rest");

  std::vector<std::string> merge_dirs;
  auto* merge =
      app.add_subcommand("merge", "combine the units of sharded runs into the result files");
  merge->add_option("dirs", merge_dirs, "run directories holding units/ (the same config)")
      ->required();
  merge->add_option("--out", out_dir, "results directory (default: the first DIR)");

  auto* units = app.add_subcommand("units", "print the number of units (trials) of a config");
  units->add_option("config", config_file, "experiment YAML file")->required();
  units->add_option("overrides", overrides, "key.path=value overrides");

  auto* tune =
      app.add_subcommand("tune", "grid over k, mu, lambda on the tuning tasks (docs/tuning.md)");
  tune->add_option("config", config_file, "experiment YAML file")->required();
  tune->add_option("overrides", overrides, "key.path=value overrides (e.g. 'tune.k=[1,2]')");
  tune->add_option("--out", out_dir, "tuning directory (default results/<name>-tune/)");
  tune->add_option("--threads", threads, "worker threads (results do not depend on it)")
      ->check(CLI::PositiveNumber);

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
      const tadell::ExperimentConfig config = tadell::LoadExperimentConfig(config_file, overrides);
      tadell::RunOptions options;
      options.out_dir = out_dir.empty() ? "results/" + config.name : out_dir;
      if (!resume_dir.empty()) {
        if (!out_dir.empty() && out_dir != resume_dir)
          throw tadell::InputError("--resume DIR and --out name different directories (" +
                                   resume_dir + ", " + out_dir +
                                   "); --resume is the output directory");
        options.out_dir = resume_dir;
        options.resume = true;
      }
      if (!shard.empty()) {
        const auto slash = shard.find('/');
        std::size_t end_i = 0, end_n = 0;
        try {
          if (slash == std::string::npos) throw std::invalid_argument("no /");
          options.shard_index = std::stoi(shard.substr(0, slash), &end_i);
          options.shard_count = std::stoi(shard.substr(slash + 1), &end_n);
        } catch (const std::exception&) {
          throw tadell::InputError("--shard '" + shard +
                                   "': expected I/N with whole numbers, e.g. 0/4");
        }
        if (end_i != slash || end_n != shard.size() - slash - 1 || options.shard_count < 1 ||
            options.shard_index < 0 || options.shard_index >= options.shard_count)
          throw tadell::InputError("--shard '" + shard +
                                   "': expected I/N with 0 <= I < N, e.g. 0/4");
      }
      options.threads = threads;
      options.command_line = command_line;
      spdlog::info("running {} ({} trials, domain {}{}) into {}", config.name, config.trials,
                   config.domain.name, options.shard_count > 1 ? ", shard " + shard : std::string(),
                   options.out_dir);
      tadell::InstallInterruptHandlers();
      tadell::RunExperiment(config, options);
      if (options.shard_count > 1)
        spdlog::info("shard done: {} (merge with `tadell merge`)", options.out_dir);
      else
        spdlog::info("done: {}", options.out_dir);
      return 0;
    }
    if (*merge) {
      tadell::RunOptions options;
      options.command_line = command_line;
      tadell::MergeRuns(merge_dirs, out_dir, options);
      spdlog::info("merged: {}", out_dir.empty() ? merge_dirs[0] : out_dir);
      return 0;
    }
    if (*units) {
      const tadell::ExperimentConfig config = tadell::LoadExperimentConfig(config_file, overrides);
      std::printf("%d\n", tadell::CountUnits(config));
      return 0;
    }
    if (*tune) {
      const tadell::ExperimentConfig config = tadell::LoadExperimentConfig(config_file, overrides);
      tadell::RunOptions options;
      options.out_dir = out_dir.empty() ? "results/" + config.name + "-tune" : out_dir;
      options.threads = threads;
      options.command_line = command_line;
      spdlog::info("tuning {} ({} grid points) into {}", config.name,
                   tadell::ExpandGrid(config.tune).size(), options.out_dir);
      const tadell::TuneResult result = tadell::RunTune(config, options);
      std::cout << tadell::TuneReport(result.rows, config);
      spdlog::info("done: {}/tune.csv, {}/best.yaml", options.out_dir, options.out_dir);
      return 0;
    }
    if (*validate) {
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
    if (*simulate) {
      std::cout << tadell::SimulateCsv(sim);
      return 0;
    }
    std::cout << app.help();
    return 0;
  } catch (const tadell::Interrupted& e) {
    std::fprintf(stderr, "tadell: %s; the finished units are kept: rerun with --resume\n",
                 e.what());
    return 128 + e.signal_number();
  } catch (const tadell::InputError& e) {
    std::fprintf(stderr, "tadell: error: %s\n", e.what());
    return kInputErrorStatus;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tadell: failed: %s\n", e.what());
    return 1;
  }
}
