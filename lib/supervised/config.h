// The config of a supervised run (docs/supervised.md): a YAML file with the
// top-level `family: supervised`. Every key has a default here; `tadell
// validate` prints the resolved config.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/schema.h"
#include "core/enum_names.h"
#include "learners/method_options.h"
#include "supervised/base_learner.h"
#include "supervised/csv_data.h"
#include "supervised/preprocess.h"
#include "supervised/synthetic.h"
#include "supervised/task.h"

namespace tadell {

// data.source: where the tasks come from.
enum class DataSource { kSynthetic, kCsv };
template <>
struct EnumNames<DataSource> {
  static constexpr NameTable<DataSource, 2> kNames = {{
      {DataSource::kSynthetic, "synthetic"},
      {DataSource::kCsv, "csv"},
  }};
};

struct DataOptions {
  std::string name = "synthetic";  // the data set's name in summaries and reports
  DataSource source = DataSource::kSynthetic;
  SyntheticOptions synthetic;  // used when source = synthetic
  CsvDataOptions csv;          // used when source = csv

  template <class V>
  void Visit(V& v) {
    v("name", name, "the data set's name (summary.json's domain)", config::AnyString{});
    v("source", source, "synthetic: the generator of docs/supervised.md; csv: a CSV file",
      config::Choice{});
    v("synthetic", synthetic, "the synthetic generator (source: synthetic)");
    v("csv", csv, "the CSV file (source: csv)");
  }
  Problem problem() const {
    return source == DataSource::kCsv ? csv.problem : synthetic.problem;
  }
};

// How each trial splits the tasks and each task's samples.
struct SplitOptions {
  double train = 0.5;    // share of the tasks that are training tasks
  double tune = 0.2;     // ... tuning tasks (only for `tadell tune`)
  double samples = 0.5;  // share of each task's samples in its training part

  template <class V>
  void Visit(V& v) {
    v("train", train, "share of the tasks that are training tasks", config::Range{0, 1, true, false});
    v("tune", tune, "share of the tasks that are tuning tasks (the rest are test tasks)",
      config::Between(0, 1));
    v("samples", samples,
      "share of each task's samples in its training part (stratified by class); the rest "
      "evaluates", config::Range{0, 1, true, true});
  }
};

// descriptor.transform: phi(m) from the descriptor m.
enum class SupervisedDescriptorTransform { kStandardize, kRaw };
template <>
struct EnumNames<SupervisedDescriptorTransform> {
  static constexpr NameTable<SupervisedDescriptorTransform, 2> kNames = {{
      {SupervisedDescriptorTransform::kStandardize, "standardize"},
      {SupervisedDescriptorTransform::kRaw, "raw"},
  }};
};

// stream_order: the order of each pass of the lifelong stream.
enum class StreamOrder { kRandom, kData };
template <>
struct EnumNames<StreamOrder> {
  static constexpr NameTable<StreamOrder, 2> kNames = {{
      {StreamOrder::kRandom, "random"},
      {StreamOrder::kData, "data"},
  }};
};

struct SupervisedDescriptorOptions {
  // standardize: (m - mean) / std over the trial's training tasks (an entry
  // without spread is centred only); raw: m itself.
  SupervisedDescriptorTransform transform = SupervisedDescriptorTransform::kStandardize;
  double constant = 1.0;  // c of the constant feature appended to phi; 0 = none

  template <class V>
  void Visit(V& v) {
    v("transform", transform,
      "standardize: (m - mean) / std over the trial's training tasks; raw: m", config::Choice{});
    v("constant", constant, "constant feature c appended to phi (an intercept for D); 0 = none",
      config::AnyNumber());
  }
};

struct SampleEfficiencyOptions {
  std::vector<double> n = {5, 10, 20, 40};  // training samples per task

  template <class V>
  void Visit(V& v) {
    v("n", n, "training samples per task (whole numbers >= 2, increasing)", config::AtLeast(2));
  }
};

struct TasksSeenOptions {
  std::vector<double> fractions = {0.25, 0.5, 0.75, 1.0};  // of the training tasks

  template <class V>
  void Visit(V& v) {
    v("fractions", fractions,
      "shares of the training tasks seen (the first of the stream; at least 1 task)",
      config::Range{0, 1, true, false});
  }
};

// The part of `tadell tune`'s grid that is the learners' k, mu, lambda
// (docs/tuning.md); any other key is swept as key=v1,v2.
struct SupervisedTuneOptions {
  std::vector<double> k = {1, 2, 4};
  std::vector<double> mu = {0.01, 0.1, 1};
  std::vector<double> lambda = {1e-4, 1e-2, 1};
  std::vector<std::string> methods = {"ella", "tadell", "go_mtl", "tademtl"};
  // The base learner's penalty, an axis of its own: base.beta (regression)
  // and base.c (classification); [] = the config's.
  std::vector<double> beta = {};
  std::vector<double> c = {};
  // The descriptor coupling's weight: rho_scale of the methods of `methods`
  // that couple descriptors (tadell, tademtl), one axis; [] = the config's.
  std::vector<double> rho_scale = {};
  int trials = 0;  // trials per grid point; 0 = the config's trials

  template <class V>
  void Visit(V& v);
};

struct SupervisedConfig {
  std::string family = "supervised";
  std::string name = "supervised";
  std::uint64_t seed = 1;
  int trials = 10;
  bool tuning = false;  // on the tuning tasks: the first half trains, the second half tests
  DataOptions data;
  SplitOptions split;
  SupervisedDescriptorOptions descriptor;
  PreprocessOptions preprocess;
  BaseLearnerOptions base;
  int passes = 1;  // presentations of each training task in the lifelong stream
  StreamOrder stream_order = StreamOrder::kRandom;
  MethodOptions method_options;  // ella:, tadell:, go_mtl:, tademtl:, descriptor_ridge:
  SampleEfficiencyOptions sample_efficiency;
  TasksSeenOptions tasks_seen;
  SupervisedTuneOptions tune;
  std::vector<std::string> methods = {"single_task", "ella",   "tadell", "go_mtl",
                                      "tademtl",     "pooled", "mean",   "nearest",
                                      "descriptor_ridge"};
  std::vector<std::string> experiments = {"learning", "zero_shot"};

  template <class V>
  void Visit(V& v);
};

// The supervised methods (supervised/methods.h) and experiments by name.
std::vector<std::string> SupervisedMethodNames();
std::vector<std::string> SupervisedExperimentNames();

template <class V>
void SupervisedTuneOptions::Visit(V& v) {
  v("k", k, "basis sizes k to try (whole numbers); [] = keep each method's k", config::AtLeast(1));
  v("mu", mu, "sparsity weights mu to try; [] = keep each method's mu", config::NonNegative());
  v("lambda", lambda, "ridge weights lambda to try; [] = keep each method's lambda",
    config::Positive());
  v("methods", methods, "methods whose k, mu, lambda every grid point sets",
    config::EachOneOf{{"ella", "tadell", "go_mtl", "tademtl"}});
  v("beta", beta, "base.beta values to try (regression); [] = keep the config's",
    config::Positive());
  v("c", c, "base.c values to try (classification); [] = keep the config's", config::Positive());
  v("rho_scale", rho_scale,
    "rho_scale values to try for tadell and tademtl (the descriptor coupling); [] = keep the "
    "config's",
    config::Positive());
  v("trials", trials, "trials per grid point; 0 = the config's trials", config::AtLeast(0));
}

template <class V>
void SupervisedConfig::Visit(V& v) {
  v("family", family, "problem family: supervised (docs/supervised.md)",
    config::OneOf{{"supervised"}});
  v("name", name, "run name; results go to results/<name>/ by default", config::RunName{});
  v("seed", seed, "root random seed", config::NonNegative());
  v("trials", trials, "independent trials (task and sample splits, stream order)",
    config::AtLeast(1));
  v("tuning", tuning,
    "run on the tuning tasks only: the first half as training tasks, the second as test tasks");
  v("data", data, "the tasks: their data and descriptors");
  v("split", split, "task and sample splits of every trial");
  v("descriptor", descriptor, "the descriptor features phi(m)");
  v("preprocess", preprocess,
    "feature and target transforms fitted on each fit's training rows (docs/supervised.md)");
  v("base", base, "the single-task base learner (ridge or L2-logistic regression)");
  v("passes", passes, "presentations of each training task in the lifelong stream",
    config::AtLeast(1));
  v("stream_order", stream_order,
    "random: each pass in a fresh random order; data: in the data's task order",
    config::Choice{});
  v("ella", method_options.pg_ella, "ELLA options (the online learner without descriptors)");
  v("tadell", method_options.tadell, "TaDeLL options");
  v("go_mtl", method_options.go_mtl, "GO-MTL options");
  v("tademtl", method_options.tademtl, "TaDeMTL options");
  v("descriptor_ridge", method_options.descriptor_ridge,
    "the direct descriptor-to-model ridge regression (zero-shot baseline)");
  v("sample_efficiency", sample_efficiency, "the sample_efficiency experiment");
  v("tasks_seen", tasks_seen, "the tasks_seen experiment");
  v("tune", tune, "the k, mu, lambda grid of `tadell tune` (docs/tuning.md)");
  v("methods", methods, "methods to compare", config::EachOneOf{SupervisedMethodNames()});
  v("experiments", experiments, "experiments to run",
    config::EachOneOf{SupervisedExperimentNames()});
}

// Reads and validates a supervised config file; throws config::ConfigError
// naming file, line and key.
SupervisedConfig LoadSupervisedConfig(const std::string& file,
                                      const std::vector<std::string>& overrides);
std::string ResolvedYaml(const SupervisedConfig& config);

}  // namespace tadell
