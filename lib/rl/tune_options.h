// The config section `tune:`: the grid of `tadell tune` (rl/tune.h,
// docs/tuning.md). Only the options, so that config.h need not include the
// tuning machinery.
#pragma once

#include <string>
#include <vector>

#include "config/schema.h"
#include "core/enum_names.h"
#include "learners/learner.h"

namespace tadell {

// tune.score: what a grid point is scored by (TuneOptions::score).
enum class TuneScoreKind { kCombined, kPg };
template <>
struct EnumNames<TuneScoreKind> {
  static constexpr NameTable<TuneScoreKind, 2> kNames = {{
      {TuneScoreKind::kCombined, "combined"},
      {TuneScoreKind::kPg, "pg"},
  }};
};

// The config section `tune:`. An empty list keeps each method's own value.
struct TuneOptions {
  std::vector<double> k = {1, 2, 4};              // basis sizes (whole numbers)
  std::vector<double> mu = {0.1, 1, 100};         // sparsity weights mu
  std::vector<double> lambda = {0.001, 0.1, 10};  // ridge weights lambda
  std::vector<std::string> methods = {"pg_ella", "tadell", "go_mtl", "tademtl"};
  int trials = 0;  // trials per grid point; 0 = the config's `trials`
  // What a point is scored by (docs/tuning.md): `combined`, every method's
  // performance (the learners' k, mu, lambda); `pg`, single-task PG's
  // learning curve (the base learner's settings, swept as key=v1,v2).
  TuneScoreKind score = TuneScoreKind::kCombined;

  template <class V>
  void Visit(V& v) {
    v("k", k, "basis sizes k to try (whole numbers); [] = keep each method's k",
      config::AtLeast(1));
    v("mu", mu, "sparsity weights mu to try; [] = keep each method's mu", config::NonNegative());
    v("lambda", lambda, "ridge weights lambda to try; [] = keep each method's lambda",
      config::Positive());
    v("methods", methods, "methods whose k, mu, lambda every grid point sets",
      config::EachOneOf{MethodNames([](const MethodInfo& m) { return m.tunable(); })});
    v("trials", trials, "trials per grid point; 0 = the config's trials", config::AtLeast(0));
    v("score", score,
      "combined: the mean of every method's learning, zero-shot and warm-start numbers; pg: "
      "single-task PG's mean learning curve (tuning the base learner)",
      config::Choice{});
  }

  // Checks what the schema cannot: whole-number k, no repeated values, at
  // least one method. On failure writes the problem to *error.
  bool IsValid(std::string* error) const;
};

}  // namespace tadell
