#include "runs/meta.h"

#include <spdlog/spdlog.h>

#include "core/check.h"
#include "core/files.h"
#include "core/host.h"
#include "core/interrupt.h"
#include "core/kernel.h"
#include "core/version.h"
#include "results/summary.h"
#include "runs/runner.h"
#include "runs/units.h"

namespace tadell {

using json = nlohmann::json;

void Meta::Write(RunStatus status) {
  recorded = status;
  j["status"] = ToString(status);
  WriteStatusFile(path, DumpJson(j));
}

void Meta::Finish(RunStatus status) {
  j["end_time"] = IsoUtcTime(std::chrono::system_clock::now());
  j["wall_seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Write(status);
}

json NewMeta(const RunConfig& config, const RunOptions& options) {
  return {{"tadell_version", Version()},
          {"git_revision", GitRevision()},
          {"build_type", BuildType()},
          {"compiler", Compiler()},
          {"rollout_kernel", KernelName(ActiveKernel())},
          {"host", HostName()},
          {"command_line", options.command_line},
          {"name", config.Name()},
          {"seed", config.Seed()},
          {"threads", options.threads},
          {"config_hash", ConfigHash(config)},
          {"units", config.CountUnits()},
          {"start_time", IsoUtcTime(std::chrono::system_clock::now())},
          {"end_time", nullptr},
          {"wall_seconds", nullptr},
          {"error", nullptr}};
}

void WithMeta(Meta& meta, const std::function<void()>& body) {
  meta.Write(RunStatus::kRunning);
  auto record = [&](RunStatus status, const std::string& what) {
    meta.j["error"] = what;
    try {
      meta.Finish(status);
    } catch (const std::exception& e2) {
      spdlog::error("could not record the {} run in {}: {}", ToString(status),
                    meta.path.string(), e2.what());
    }
  };
  try {
    body();
    meta.Finish(RunStatus::kCompleted);
  } catch (const Interrupted& e) {
    record(RunStatus::kInterrupted, e.what());
    throw;
  } catch (const std::exception& e) {
    record(RunStatus::kFailed, ErrorText(e));
    throw;
  }
}

}  // namespace tadell
