// Synthetic supervised tasks with a known truth (docs/supervised_data.md,
// "The synthetic generator", Eqs. D1-D6): shared bases L* ((d+1) x k) and
// D* (dm x k) with N(0, 1) entries, a sparse code s(t) per task,
//   theta(t) = L* s(t)                                   (D3)
//   phi(t)   = D* s(t) + descriptor_noise * N(0, I)      (D4)
//   X(t) ~ N(0, I) with a constant column appended       (D5)
//   y = X theta + noise * N(0, 1)            regression  (D6)
//   y ~ Bernoulli(sigmoid(X theta))      classification  (D6')
// so recovered models and zero-shot predictions can be checked against the
// truth. Every task draws from its own random streams: task t's data do not
// depend on how many tasks are generated after it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "config/schema.h"
#include "supervised/task.h"

namespace tadell {

struct SyntheticOptions {
  Problem problem = Problem::kRegression;
  int tasks = 60;                 // T
  int samples = 100;              // n, per task
  int features = 10;              // d (the constant feature comes on top)
  int k = 4;                      // columns of L* and D*
  int descriptor_dim = 8;         // dm
  int nonzeros = 2;               // nonzero entries of every code s(t), <= k
  double noise = 0.1;             // std of the target noise (regression)
  double descriptor_noise = 0.0;  // std of the noise on phi(t)

  template <class V>
  void Visit(V& v) {
    v("problem", problem, "regression or classification", config::Choice{});
    v("tasks", tasks, "number of tasks T", config::AtLeast(1));
    v("samples", samples, "samples per task", config::AtLeast(1));
    v("features", features, "features d (plus the constant feature)", config::AtLeast(1));
    v("k", k, "columns of the true bases L* and D*", config::AtLeast(1));
    v("descriptor_dim", descriptor_dim, "descriptor entries dm", config::AtLeast(1));
    v("nonzeros", nonzeros, "nonzero entries of each true code s(t) (<= k)", config::AtLeast(1));
    v("noise", noise, "std of the target noise (regression)", config::NonNegative());
    v("descriptor_noise", descriptor_noise, "std of the Gaussian noise on phi(t)",
      config::NonNegative());
  }

  // What the schema cannot say: nonzeros <= k. The message names
  // `prefix`.nonzeros (e.g. "data.synthetic.nonzeros").
  bool IsValid(const std::string& prefix, std::string* error) const;
};

// The truth behind a generated data set.
struct SyntheticTruth {
  Eigen::MatrixXd l;                    // L*, (d + 1) x k (its last row: the intercepts)
  Eigen::MatrixXd d;                    // D*, dm x k
  std::vector<Eigen::VectorXd> codes;   // s(t), k entries, `nonzeros` of them nonzero
  std::vector<Eigen::VectorXd> thetas;  // theta(t) = L* s(t)
};

// The data set of Eqs. D1-D6 for `seed`: tasks named "1".."T", features
// x1..xd, descriptors m1..m_dm, source "synthetic"; the truth to *truth when
// not null. Throws InputError when the options are invalid or a
// classification task draws a single class (then more samples help).
SupervisedData GenerateSynthetic(const SyntheticOptions& options, std::uint64_t seed,
                                 SyntheticTruth* truth);

}  // namespace tadell
