#include "runs/arguments.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "core/check.h"
#include "runs/run_dir.h"
#include "runs/runner.h"
#include "runs/sweep_dir.h"

namespace tadell {

namespace fs = std::filesystem;

int ParseThreads(const std::string& text) {
  const bool digits =
      !text.empty() && text.size() <= 9 &&
      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  const int n = digits ? std::stoi(text) : 0;
  if (n < 1) throw InputError("--threads must be a positive integer, got '" + text + "'");
  return n;
}

void ParseShard(const std::string& shard, RunOptions* options) {
  const auto slash = shard.find('/');
  std::size_t end_i = 0, end_n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no /");
    options->shard_index = std::stoi(shard.substr(0, slash), &end_i);
    options->shard_count = std::stoi(shard.substr(slash + 1), &end_n);
  } catch (const std::exception&) {
    throw InputError("--shard '" + shard + "': expected I/N with whole numbers, e.g. 0/4");
  }
  if (end_i != slash || end_n != shard.size() - slash - 1 || options->shard_count < 1 ||
      options->shard_index < 0 || options->shard_index >= options->shard_count)
    throw InputError("--shard '" + shard + "': expected I/N with 0 <= I < N, e.g. 0/4");
}

void CheckOutAndResume(const std::string& out_dir, const std::string& resume_dir) {
  if (!out_dir.empty()) CheckDirArgument("--out", out_dir);
  if (resume_dir.empty()) return;
  CheckDirArgument("--resume", resume_dir);
  if (!out_dir.empty() && out_dir != resume_dir)
    throw InputError("--resume DIR and --out name different directories (" + resume_dir + ", " +
                     out_dir + "); --resume is the output directory");
}

namespace {

// `run --resume DIR` without CONFIG: DIR/config.yaml.
std::string StoredRunConfig(const std::string& resume_dir) {
  std::error_code ec;
  if (!fs::is_directory(resume_dir, ec))
    throw InputError("--resume " + resume_dir +
                     ": no such directory, so there is no run to resume");
  const std::string file = (fs::path(resume_dir) / "config.yaml").string();
  if (!fs::is_regular_file(file, ec))
    throw InputError("--resume " + resume_dir +
                     ": it holds no run to resume (no config.yaml); give the config: tadell run "
                     "CONFIG --resume " +
                     resume_dir);
  return file;
}

}  // namespace

void ResolveConfigArgument(const std::string& command, ResumeKind kind,
                           const std::string& resume_dir, std::string* config_file,
                           std::vector<std::string>* overrides) {
  std::error_code ec;
  if (!resume_dir.empty() && config_file->find('=') != std::string::npos &&
      !fs::exists(*config_file, ec)) {
    overrides->insert(overrides->begin(), *config_file);
    config_file->clear();
  }
  if (config_file->empty() && !resume_dir.empty()) {
    if (kind == ResumeKind::kRun) {
      *config_file = StoredRunConfig(resume_dir);
    } else if (!IsSweepDir(resume_dir)) {
      throw InputError("--resume " + resume_dir + ": it holds no " + command +
                       " (no sweep.json); give the config: tadell " + command + " CONFIG ... " +
                       "--resume " + resume_dir);
    }
  }
  if (config_file->empty() && resume_dir.empty()) {
    if (kind == ResumeKind::kRun)
      throw InputError(
          "run: give the CONFIG to run (or --resume DIR to continue a run); see tadell run "
          "--help");
    throw InputError(command + ": give the CONFIG (or --resume DIR to continue a " + command +
                     "); see tadell " + command + " --help");
  }
  if (!config_file->empty() && fs::is_directory(*config_file, ec))
    throw InputError("config " + *config_file + " is a directory, not a YAML file");
}

}  // namespace tadell
