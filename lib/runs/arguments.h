// The command-line arguments every run-like command shares (`tadell run`,
// `sweep`, `tune`), checked and resolved once: --threads, --shard, --out
// beside --resume, and the CONFIG argument, which --resume DIR may stand
// for.
#pragma once

#include <string>
#include <vector>

namespace tadell {

struct RunOptions;  // runs/runner.h

// --threads N: a positive whole number. Throws InputError.
int ParseThreads(const std::string& text);

// --shard I/N into options (0 <= I < N). Throws InputError.
void ParseShard(const std::string& shard, RunOptions* options);

// --out and --resume: each a valid directory argument (run_dir.h), and not
// two different directories (--resume is the output directory).
void CheckOutAndResume(const std::string& out_dir, const std::string& resume_dir);

// What CONFIG is when --resume DIR may stand for it.
enum class ResumeKind {
  kRun,    // `run --resume DIR`: the config is DIR/config.yaml
  kSweep,  // `sweep|tune --resume DIR`: DIR's stored plan (config_file left empty)
};

// Resolves `command [CONFIG] [overrides] --resume DIR`: when CONFIG looks
// like an override (has '=' and names no file), it is the first override;
// without CONFIG, --resume DIR must hold what `kind` continues (for a run
// config_file becomes DIR/config.yaml; for a sweep it stays empty). A CONFIG
// that is a directory is an error. Throws InputError saying how to go on.
void ResolveConfigArgument(const std::string& command, ResumeKind kind,
                           const std::string& resume_dir, std::string* config_file,
                           std::vector<std::string>* overrides);

}  // namespace tadell
