#include "supervised/protocol.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/rng.h"

namespace tadell {

namespace {

template <class T>
void Shuffle(std::vector<T>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.UniformInt(i)]);
}

std::vector<int> Iota(int n) {
  std::vector<int> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = i;
  return v;
}

int Round(double x) { return static_cast<int>(std::lround(x)); }

// The training rows of one task, drawn without replacement: per class (one
// class for regression) round(samples * n_c) rows, at least 1, at most
// n_c - 1 when n_c > 1; the rest evaluate.
void SplitSamples(const SupervisedTask& task, Problem problem, double samples, Rng& rng,
                  std::vector<int>& train, std::vector<int>& eval) {
  const int n = static_cast<int>(task.y.size());
  std::vector<std::vector<int>> classes(problem == Problem::kClassification ? 2 : 1);
  for (int i = 0; i < n; ++i)
    classes[problem == Problem::kClassification && task.y(i) > 0.5 ? 1 : 0].push_back(i);
  std::vector<std::vector<int>> picked(classes.size());
  for (std::size_t c = 0; c < classes.size(); ++c) {
    std::vector<int> rows = classes[c];
    Shuffle(rows, rng);
    const int nc = static_cast<int>(rows.size());
    int take = std::max(1, Round(samples * nc));
    if (nc > 1) take = std::min(take, nc - 1);
    take = std::min(take, nc);
    picked[c].assign(rows.begin(), rows.begin() + take);
    for (int i = take; i < nc; ++i) eval.push_back(rows[static_cast<std::size_t>(i)]);
  }
  std::sort(eval.begin(), eval.end());
  // Draw order: for classification one row of each class first, then the
  // rest shuffled together.
  std::vector<int> rest;
  for (auto& p : picked) {
    if (picked.size() == 2 && !p.empty()) {
      train.push_back(p.front());
      rest.insert(rest.end(), p.begin() + 1, p.end());
    } else {
      rest.insert(rest.end(), p.begin(), p.end());
    }
  }
  Shuffle(rest, rng);
  train.insert(train.end(), rest.begin(), rest.end());
}

}  // namespace

TaskCounts3 CountTasks(const SplitOptions& split, int tasks) {
  TaskCounts3 c;
  c.train = std::max(1, Round(split.train * tasks));
  c.tune = std::min(tasks - c.train, Round(split.tune * tasks));
  c.test = tasks - c.train - c.tune;
  return c;
}

TrialSplit SplitTrial(const SupervisedConfig& config, const SupervisedData& data, int trial) {
  const int tasks = static_cast<int>(data.tasks.size());
  const auto t = static_cast<std::uint64_t>(trial);
  TrialSplit s;
  std::vector<int> order = Iota(tasks);
  Rng task_rng = Rng::ForStream(config.seed, {t, StreamLabel("tasks")});
  Shuffle(order, task_rng);
  const TaskCounts3 c = CountTasks(config.split, tasks);
  auto range = [&](int from, int count) {
    std::vector<int> v(order.begin() + from, order.begin() + from + count);
    std::sort(v.begin(), v.end());
    return v;
  };
  s.train = range(0, c.train);
  s.tune = range(c.train, c.tune);
  s.test = range(c.train + c.tune, c.test);
  if (config.tuning) {
    // docs/supervised.md, "Tuning": the tuning tasks alone, in draw order.
    const int half = (c.tune + 1) / 2;
    s.train = range(c.train, half);
    s.test = range(c.train + half, c.tune - half);
    s.tune.clear();
  }
  s.train_rows.resize(static_cast<std::size_t>(tasks));
  s.eval_rows.resize(static_cast<std::size_t>(tasks));
  for (int k = 0; k < tasks; ++k) {
    Rng rng = Rng::ForStream(config.seed, {t, StreamLabel("samples"), static_cast<std::uint64_t>(k)});
    SplitSamples(data.tasks[static_cast<std::size_t>(k)], data.problem, config.split.samples, rng,
                 s.train_rows[static_cast<std::size_t>(k)], s.eval_rows[static_cast<std::size_t>(k)]);
  }
  for (int pass = 0; pass < config.passes; ++pass) {
    std::vector<int> p = Iota(static_cast<int>(s.train.size()));
    Rng rng = Rng::ForStream(config.seed, {t, StreamLabel("stream"), static_cast<std::uint64_t>(pass)});
    if (config.stream_order == StreamOrder::kRandom) Shuffle(p, rng);
    s.stream.insert(s.stream.end(), p.begin(), p.end());
  }
  return s;
}

std::vector<Eigen::VectorXd> DescriptorFeatures(const SupervisedDescriptorOptions& options,
                                                const SupervisedData& data,
                                                const std::vector<int>& train,
                                                const std::vector<int>& tasks) {
  TADELL_CHECK(!train.empty());
  const Eigen::Index dm = data.tasks.front().descriptor.size();
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(dm), scale = Eigen::VectorXd::Ones(dm);
  if (options.transform == SupervisedDescriptorTransform::kStandardize) {
    for (int t : train) mean += data.tasks[static_cast<std::size_t>(t)].descriptor;
    mean /= static_cast<double>(train.size());
    Eigen::VectorXd var = Eigen::VectorXd::Zero(dm);
    Eigen::VectorXd lo = Eigen::VectorXd::Constant(dm, std::numeric_limits<double>::infinity());
    Eigen::VectorXd hi = -lo;
    for (int t : train) {
      const Eigen::VectorXd& m = data.tasks[static_cast<std::size_t>(t)].descriptor;
      var += (m - mean).array().square().matrix();
      lo = lo.cwiseMin(m);
      hi = hi.cwiseMax(m);
    }
    var /= static_cast<double>(train.size());
    // An entry equal on every training task has no spread: centred only.
    // Its computed variance is rounding noise, not 0 (1e-34 on the school
    // data), and dividing by its root made a test task's entry 1e16.
    for (Eigen::Index i = 0; i < dm; ++i) scale(i) = hi(i) > lo(i) ? std::sqrt(var(i)) : 1.0;
  }
  const int extra = options.constant != 0.0 ? 1 : 0;
  std::vector<Eigen::VectorXd> out;
  for (int t : tasks) {
    Eigen::VectorXd phi(dm + extra);
    phi.head(dm) = ((data.tasks[static_cast<std::size_t>(t)].descriptor - mean).array() /
                    scale.array()).matrix();
    if (extra) phi(dm) = options.constant;
    out.push_back(std::move(phi));
  }
  return out;
}

std::vector<int> TasksSeenCounts(const TasksSeenOptions& options, int train) {
  std::vector<int> out;
  for (double f : options.fractions) out.push_back(std::max(1, Round(f * train)));
  return out;
}

}  // namespace tadell
