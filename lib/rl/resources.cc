#include "rl/resources.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/check.h"
#include "learners/learner.h"

namespace tadell {

namespace {

constexpr double kRowBytes = 200;  // a table row in memory and in its unit's JSON

std::string Gib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return buf;
}

}  // namespace

MemoryEstimate EstimateRunMemory(const ExperimentConfig& config_in) {
  const ExperimentConfig config = EffectiveConfig(config_in);
  const DomainSpec& spec = GetDomain(config.domain.name).spec();
  const double d = spec.policy_dim();
  const double n = std::max(1, config.tasks.train);
  const double all_tasks = n + config.tasks.tune + config.tasks.test;
  const double methods = static_cast<double>(config.methods.size());
  // The expected number of draws until every task has been drawn (the
  // schedule, docs/method.md section 6.2): n H_n ~ n (ln n + 0.5772).
  const double presentations = n * (std::log(n) + 0.5772) + 1;
  MemoryEstimate parts[4];
  parts[0] = {presentations * (d + d * d + 8) * 8.0,
              "the lifelong stream of tasks.train=" + std::to_string(config.tasks.train) +
                  " tasks (about " + std::to_string(static_cast<long long>(presentations)) +
                  " presentations of alpha and Gamma)"};
  parts[1] = {methods * all_tasks * (d * d + 4 * d + 64) * 8.0,
              "the learners' codes and bases for " + std::to_string(config.methods.size()) +
                  " methods"};
  bool probes = false;
  for (const auto& m : config.methods) probes = probes || Methods().Get(m).probes_tasks;
  // Sinapov's transfer table and its regression over every ordered pair of
  // training tasks (the two tasks' descriptors and a constant per pair).
  const double pair_values = 2.0 * (static_cast<double>(spec.params.size()) + 1) + 2;
  parts[2] = {probes ? n * n * pair_values * 8.0 : 0.0,
              "Sinapov's transfer table and regression over tasks.train^2 pairs"};
  const double curve_rows = methods * (n * (config.evaluation.iterations + 1.0) +
                                       config.tasks.test * (config.warm_start.iterations + 1.0));
  parts[3] = {config.trials * (curve_rows + presentations + all_tasks) * kRowBytes,
              "the merged tables of " + std::to_string(config.trials) + " trials"};
  MemoryEstimate total;
  double largest = -1;
  for (const auto& p : parts) {
    total.bytes += p.bytes;
    if (p.bytes > largest) {
      largest = p.bytes;
      total.largest = p.largest;
    }
  }
  return total;
}

void CheckRunMemory(const ExperimentConfig& config, std::uint64_t limit_bytes) {
  if (limit_bytes == 0) return;  // unknown
  const MemoryEstimate e = EstimateRunMemory(config);
  if (e.bytes <= static_cast<double>(limit_bytes)) return;
  throw InputError("the run would need about " + Gib(e.bytes) + " of memory, mostly " +
                   e.largest + ", more than this machine's " +
                   Gib(static_cast<double>(limit_bytes)) +
                   ": lower tasks.train, tasks.test, the iterations or the trials");
}

}  // namespace tadell
