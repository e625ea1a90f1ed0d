#include "rollout_options.h"

#include <pybind11/eigen.h>

#include "convert.h"

namespace tadell::python {

namespace {

bool Bool(const py::handle& v, const std::string& name) {
  if (!py::isinstance<py::bool_>(v)) throw py::type_error(name + " must be True or False");
  return v.cast<bool>();
}

std::vector<Interval> StartBox(const py::handle& v, const DomainSpec& spec,
                               const std::string& name) {
  if (py::isinstance<py::bool_>(v))
    return v.cast<bool>() ? spec.start_box : std::vector<Interval>();
  const Eigen::MatrixXd box = Matrix(v, name, spec.state_dim(), 2);
  std::vector<Interval> out;
  for (Eigen::Index i = 0; i < box.rows(); ++i) {
    if (!(box(i, 0) <= box(i, 1)))
      throw py::value_error(name + ": row " + std::to_string(i) + " must have lo <= hi");
    out.push_back({box(i, 0), box(i, 1)});
  }
  return out;
}

// A finite number >= lo (or > lo when `open`).
double Bounded(const py::handle& v, const std::string& name, double lo, bool open) {
  const double x = Finite(v, name);
  if (open ? !(x > lo) : !(x >= lo))
    throw py::value_error(name + " must be " + (open ? "> " : ">= ") + std::to_string(lo) +
                          ", got " + std::string(py::repr(v)));
  return x;
}

}  // namespace

RolloutOptions ReadRolloutOptions(const py::dict& kwargs, const DomainSpec& spec,
                                  const std::string& who, py::dict* rest) {
  RolloutOptions o;
  for (const auto& [k, v] : kwargs) {
    const std::string key = py::str(k);
    const std::string name = who + ": " + key;
    if (key == "horizon") {
      o.horizon = static_cast<int>(Whole(v, name, 1, 1000000));
    } else if (key == "sigma") {
      o.sigma = Bounded(v, name, 0.0, /*open=*/true);
    } else if (key == "gamma") {
      o.gamma = Bounded(v, name, 0.0, false);
      if (o.gamma > 1) throw py::value_error(name + " must be in [0, 1]");
    } else if (key == "start_noise") {
      o.start_noise = Bounded(v, name, 0.0, false);
    } else if (key == "action_cost") {
      o.reward.action_cost = Bounded(v, name, 0.0, false);
    } else if (key == "fail_reward") {
      o.reward.fail_reward = Finite(v, name);
    } else if (key == "start_box") {
      o.start_box = StartBox(v, spec, name);
    } else if (key == "score") {
      o.accumulate_score = Bool(v, name);
    } else if (key == "xx") {
      o.accumulate_xx = Bool(v, name);
    } else if (rest) {
      (*rest)[k] = v;
    } else {
      throw py::key_error(who + ": unknown option '" + key +
                          "'; known: horizon, sigma, gamma, start_noise, action_cost, "
                          "fail_reward, start_box, score, xx");
    }
  }
  return o;
}

py::dict BatchDict(const RolloutBatch& batch) {
  py::dict out;
  out["psi"] = batch.psi;
  out["disc_return"] = batch.disc_return;
  out["reward_sum"] = batch.reward_sum;
  out["weighted_xx"] = batch.weighted_xx;
  out["horizon"] = batch.horizon;
  out["failures"] = batch.failures;
  out["mean_average_reward"] = batch.MeanAverageReward();
  return out;
}

}  // namespace tadell::python
