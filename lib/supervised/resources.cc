#include "supervised/resources.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "learners/learner.h"
#include "supervised/csv_data.h"
#include "supervised/methods.h"

namespace tadell {

namespace {

constexpr double kRowBytes = 200;  // a table row in memory and in its unit's JSON
// A presentation of the lifelong stream: its entry in the split, in each
// experiment's stream, in the split's saved JSON (node and text) and in the
// unit of every trial, which the runner holds until the results are written.
constexpr double kPresentationBytes = 48;
constexpr double kPresentationUnitBytes = 32;

std::string SupervisedGib(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3g GiB", bytes / (1024.0 * 1024.0 * 1024.0));
  return buf;
}

std::string Whole(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.0f", x);
  return buf;
}

bool Chosen(const std::vector<std::string>& v, const char* x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

}  // namespace

std::vector<std::pair<std::string, int>> LearnerBasisSizes(const SupervisedConfig& c) {
  std::vector<std::pair<std::string, int>> out;
  MethodOptions options = c.method_options;
  for (const std::string& m : c.methods) {
    if (!SupervisedMethods().Contains(m)) continue;  // refused with its name
    const SupervisedMethodInfo& info = SupervisedMethods().Get(m);
    if (info.kind != SupervisedMethodKind::kLearner || !Methods().Contains(info.learner)) continue;
    const MethodInfo& learner = Methods().Get(info.learner);
    if (learner.tunable()) out.emplace_back(m, learner.tuned_options(options)->k);
  }
  return out;
}

SupervisedShape ConfigShape(const SupervisedConfig& c, double csv_rows, double csv_tasks) {
  SupervisedShape s;
  if (c.data.source == DataSource::kSynthetic) {
    const SyntheticOptions& o = c.data.synthetic;
    s.tasks = o.tasks;
    s.samples = static_cast<double>(o.tasks) * o.samples;
    s.features = o.features;
    s.descriptors = o.descriptor_dim;
    return s;
  }
  s.tasks = csv_tasks;
  s.samples = csv_rows;
  try {
    s.features = static_cast<double>(ExpandColumnRanges(c.data.csv.features, "").size());
    s.descriptors =
        static_cast<double>(c.data.csv.descriptor.size()) +
        static_cast<double>(ExpandColumnRanges(c.data.csv.descriptor_columns, "").size());
  } catch (const InputError&) {
    // reported by CsvDataOptions::IsValid
  }
  return s;
}

SupervisedMemoryEstimate EstimateSupervisedMemory(const SupervisedConfig& c,
                                                  const SupervisedShape& shape) {
  const bool synthetic = c.data.source == DataSource::kSynthetic;
  const double d1 = shape.features + 1;  // the model dimension, with the intercept
  const double dm = shape.descriptors + 1;
  const double tasks = std::max(1.0, shape.tasks);
  const double train = std::max(1.0, std::round((c.tuning ? c.split.tune : c.split.train) * tasks));
  const double trials = c.trials;
  double fit_passes = 0;  // how many times each task's base fit is made in a trial
  if (Chosen(c.experiments, "learning") || Chosen(c.experiments, "zero_shot")) ++fit_passes;
  if (Chosen(c.experiments, "sample_efficiency"))
    fit_passes += static_cast<double>(c.sample_efficiency.n.size());
  if (Chosen(c.experiments, "tasks_seen"))
    fit_passes += static_cast<double>(c.tasks_seen.fractions.size());
  fit_passes = std::max(1.0, fit_passes);
  const std::string features_key = synthetic ? "data.synthetic.features" : "data.csv.features";
  const std::string tasks_key = synthetic ? "data.synthetic.tasks" : "data.csv.file";
  std::vector<SupervisedMemoryEstimate> parts;
  // The data, their evaluation parts and the training parts the fits see.
  parts.push_back(
      {3 * shape.samples * (d1 + 1) * 8,
       "the data: " + Whole(shape.samples) + " samples of " + Whole(d1) + " values each",
       synthetic && c.data.synthetic.samples > c.data.synthetic.tasks ? "data.synthetic.samples"
                                                                      : tasks_key});
  if (synthetic && shape.features > std::max(shape.samples / tasks, tasks))
    parts.back().key = features_key;
  // Every task's base fit alpha (d1) and Gamma (d1 x d1), kept for the
  // methods and in the saved models.
  parts.push_back({4 * tasks * (d1 * d1 + 2 * d1) * 8,
                   "the base fits of " + Whole(tasks) + " tasks (a " + Whole(d1) + " x " +
                       Whole(d1) + " Gamma each)",
                   features_key});
  // Each learner's basis update: the (rows k) x (rows k) system of Eq. 5
  // (sparse/basis.h), rows = d1, or d1 + dm with the descriptor basis.
  for (const auto& [m, k_int] : LearnerBasisSizes(c)) {
    const double k = k_int;
    const double rows = SupervisedMethods().Get(m).zero_shot ? d1 + dm : d1;
    parts.push_back(
        {3 * (rows * k) * (rows * k) * 8 + 2 * tasks * k * 8,
         m + "'s basis update (a " + Whole(rows * k) + "-square system for k = " + Whole(k) + ")",
         m + ".k"});
  }
  // The lifelong stream: passes x training tasks presentations.
  const double presentations = static_cast<double>(c.passes) * train;
  parts.push_back({presentations * (kPresentationBytes + kPresentationUnitBytes * trials),
                   "the lifelong stream of passes=" + std::to_string(c.passes) + " over " +
                       Whole(train) + " training tasks (" + Whole(presentations) +
                       " presentations, in every trial's unit)",
                   "passes"});
  // The merged table: a row per (method, task, metric, experiment pass).
  const double metrics = synthetic ? 3 : 2;
  const double rows_per_trial =
      static_cast<double>(c.methods.size()) * tasks * metrics * fit_passes;
  parts.push_back({trials * (rows_per_trial * kRowBytes + 4096),
                   "the merged tables of trials=" + std::to_string(c.trials) + " trials of " +
                       Whole(tasks) + " tasks",
                   trials >= tasks ? "trials" : tasks_key});
  SupervisedMemoryEstimate total;
  double largest = -1;
  for (const auto& p : parts) {
    total.bytes += p.bytes;
    if (p.bytes > largest) {
      largest = p.bytes;
      total.largest = p.largest;
      total.key = p.key;
    }
  }
  return total;
}

void CheckSupervisedMemory(const SupervisedConfig& c, const SupervisedShape& shape,
                           std::uint64_t limit_bytes, config::Context& ctx) {
  if (limit_bytes == 0) return;  // unknown
  const SupervisedMemoryEstimate e = EstimateSupervisedMemory(c, shape);
  if (e.bytes <= static_cast<double>(limit_bytes)) return;
  ctx.Error(e.key, "'" + e.key + "': the run would need about " + SupervisedGib(e.bytes) +
                       " of memory, mostly " + e.largest + ", more than this machine's " +
                       SupervisedGib(static_cast<double>(limit_bytes)) + "; lower '" + e.key + "'");
}

}  // namespace tadell
