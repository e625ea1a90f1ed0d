#include "supervised/synthetic.h"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numeric>

#include "config/loader.h"
#include "core/check.h"
#include "core/rng.h"

namespace tadell {
namespace {

constexpr std::uint64_t kSyntheticLabel = StreamLabel("synthetic");

// The random stream of one part (`what`) of task t's data.
Rng SyntheticTaskStream(std::uint64_t seed, int task, const char* what) {
  return Rng::ForStream(seed,
                        {kSyntheticLabel, static_cast<std::uint64_t>(task), StreamLabel(what)});
}

Eigen::MatrixXd SyntheticNormalMatrix(Eigen::Index rows, Eigen::Index cols, Rng& rng) {
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = rng.Normal();
  return m;
}

// Eq. D2: `nonzeros` distinct positions of k (a partial Fisher-Yates
// shuffle), each holding an N(0, 1) entry.
Eigen::VectorXd SyntheticCode(int k, int nonzeros, Rng& rng) {
  std::vector<int> positions(static_cast<std::size_t>(k));
  std::iota(positions.begin(), positions.end(), 0);
  Eigen::VectorXd s = Eigen::VectorXd::Zero(k);
  for (int i = 0; i < nonzeros; ++i) {
    const auto j = i + static_cast<int>(rng.UniformInt(static_cast<std::uint64_t>(k - i)));
    std::swap(positions[static_cast<std::size_t>(i)], positions[static_cast<std::size_t>(j)]);
    double value = rng.Normal();
    while (value == 0.0) value = rng.Normal();  // nonzero means nonzero
    s(positions[static_cast<std::size_t>(i)]) = value;
  }
  return s;
}

}  // namespace

bool SyntheticOptions::IsValid(const std::string& prefix, std::string* error) const {
  // The sizes as 64-bit products, checked: tasks x samples x (features + 1)
  // values of X, (features + 1) x k of L*, descriptor_dim x k of D*. (The
  // memory they take is checked against the machine by the config's
  // validation, supervised/resources.h; this is about arithmetic.)
  const auto product = [](std::initializer_list<std::int64_t> factors) {
    std::int64_t out = 1;
    for (std::int64_t f : factors)
      if (__builtin_mul_overflow(out, f, &out)) return std::numeric_limits<std::int64_t>::max();
    return out;
  };
  const std::int64_t cols = static_cast<std::int64_t>(features) + 1;
  const std::int64_t kMaxValues = std::int64_t{1} << 40;  // 8 TiB of doubles: no machine
  const char* too_large = nullptr;
  if (cols > std::numeric_limits<int>::max() ||
      product({samples, cols}) > std::numeric_limits<int>::max())
    too_large = samples > cols ? "samples" : "features";
  else if (product({tasks, samples, cols}) > kMaxValues)
    too_large = "tasks";
  else if (product({cols, k}) > kMaxValues || product({descriptor_dim, k}) > kMaxValues)
    too_large = "k";
  if (too_large != nullptr) {
    if (error)
      *error = "'" + config::internal::Join(prefix, too_large) +
               "' is too large: the data would hold " + std::to_string(tasks) + " x " +
               std::to_string(samples) + " x " + std::to_string(cols) +
               " values (tasks x samples x (features + 1)) and bases of " + std::to_string(cols) +
               " x " + std::to_string(k) + " and " + std::to_string(descriptor_dim) + " x " +
               std::to_string(k);
    return false;
  }
  if (nonzeros > k) {
    if (error)
      *error = "'" + config::internal::Join(prefix, "nonzeros") +
               "' = " + std::to_string(nonzeros) + " exceeds k = " + std::to_string(k) +
               " (a code has k entries)";
    return false;
  }
  return true;
}

SupervisedData GenerateSynthetic(const SyntheticOptions& o, std::uint64_t seed,
                                 SyntheticTruth* truth) {
  if (std::string error; !o.IsValid("data.synthetic", &error)) throw InputError(error);
  Rng bases = Rng::ForStream(seed, {kSyntheticLabel, StreamLabel("bases")});
  const Eigen::MatrixXd l = SyntheticNormalMatrix(Eigen::Index{o.features} + 1, o.k, bases);  // D1
  const Eigen::MatrixXd d = SyntheticNormalMatrix(o.descriptor_dim, o.k, bases);
  SupervisedData data;
  data.problem = o.problem;
  data.source = "synthetic";
  for (int j = 1; j <= o.features; ++j) data.feature_names.push_back("x" + std::to_string(j));
  for (int j = 1; j <= o.descriptor_dim; ++j)
    data.descriptor_names.push_back("m" + std::to_string(j));
  if (truth) *truth = {l, d, {}, {}};
  for (int t = 0; t < o.tasks; ++t) {
    Rng code_rng = SyntheticTaskStream(seed, t, "code");
    Rng sample_rng = SyntheticTaskStream(seed, t, "samples");
    Rng descriptor_rng = SyntheticTaskStream(seed, t, "descriptor");
    const Eigen::VectorXd s = SyntheticCode(o.k, o.nonzeros, code_rng);
    const Eigen::VectorXd theta = l * s;  // D3
    SupervisedTask task;
    task.id = t;
    task.name = std::to_string(t + 1);
    task.descriptor = d * s;  // D4
    for (Eigen::Index j = 0; j < task.descriptor.size(); ++j)
      task.descriptor(j) += o.descriptor_noise * descriptor_rng.Normal();
    task.x = SyntheticNormalMatrix(o.samples, Eigen::Index{o.features} + 1, sample_rng);  // D5
    task.x.col(o.features).setOnes();
    const Eigen::VectorXd f = task.x * theta;
    task.y.resize(o.samples);
    for (int i = 0; i < o.samples; ++i) {
      if (o.problem == Problem::kRegression) {
        task.y(i) = f(i) + o.noise * sample_rng.Normal();  // D6
      } else {
        const double p = 1.0 / (1.0 + std::exp(-f(i)));
        task.y(i) = sample_rng.Uniform() < p ? 1.0 : 0.0;  // D6'
      }
    }
    if (o.problem == Problem::kClassification && (task.y.array() == task.y(0)).all())
      throw InputError(
          "synthetic task " + task.name + " drew only label " +
          std::to_string(static_cast<int>(task.y(0))) + " in its " + std::to_string(o.samples) +
          " samples; classification needs both classes in every task: raise `samples`");
    if (truth) {
      truth->codes.push_back(s);
      truth->thetas.push_back(theta);
    }
    data.tasks.push_back(std::move(task));
  }
  return data;
}

}  // namespace tadell
