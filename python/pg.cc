// Policy gradient from Python (lib/pg/): a PolicyGradient on a domain's task
// with the CLI's pg options, whose iterations draw from named random
// streams; the estimators (eNAC, REINFORCE) and the Hessian Gamma as pure
// functions of a batch, for a user's own simulator; the descriptor map and
// the CLI's seeds (learner_seed, lifelong_schedule).
#include <memory>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "convert.h"
#include "options.h"
#include "pg/estimators.h"
#include "pg/policy_gradient.h"
#include "rl/descriptors.h"
#include "rl/protocol.h"
#include "rollout_options.h"

namespace tadell::python {

namespace {

std::string DomainName(const py::handle& domain) {
  if (py::isinstance<py::str>(domain)) return domain.cast<std::string>();
  if (py::hasattr(domain, "name")) return py::str(domain.attr("name"));
  throw py::type_error("domain must be a domain name or a tadell.Domain");
}

const DomainSpec& SpecOf(const std::string& name) { return GetDomain(name).spec(); }

void CheckTask(const Task& t, const DomainSpec& spec) {
  if (t.params.size() != spec.params.size() || t.x0.size() != spec.state_dim())
    throw py::value_error("task: not a task of domain '" + spec.name + "'");
}

class PyPolicyGradient {
 public:
  PyPolicyGradient(const py::handle& domain, const Task& task, const py::dict& kwargs)
      : domain_(GetDomain(DomainName(domain))), task_(std::make_unique<Task>(task)) {
    CheckTask(*task_, domain_.spec());
    py::dict rollout_keys, pg_keys;
    for (const auto& [k, v] : kwargs) {
      const std::string key = py::str(k);
      const bool rollout = key == "horizon" || key == "start_noise" || key == "action_cost" ||
                           key == "fail_reward" || key == "start_box";
      (rollout ? rollout_keys : pg_keys)[k] = v;
    }
    rollout_ = ReadRolloutOptions(rollout_keys, domain_.spec(), "PolicyGradient");
    ReadOptions(pg_keys, "PolicyGradient", options_);
    if (!options_.theta_init.empty())
      throw py::value_error("PolicyGradient: 'theta_init' is not an option here; pass theta");
    pg_ = std::make_unique<PolicyGradient>(domain_, *task_, options_, rollout_);
  }

  py::tuple Iterate(const py::handle& theta, const py::handle& seed, const py::handle& stream) {
    Eigen::VectorXd th = Vector(theta, "theta", d());
    Rng rng = StreamRng(Seed(seed, "seed"), StreamPath(stream, "stream"));
    double reward = 0;
    {
      py::gil_scoped_release release;
      reward = pg_->Iterate(th, rng);
    }
    return py::make_tuple(th, reward);
  }
  Eigen::MatrixXd Hessian(const py::handle& theta, const py::handle& seed,
                          const py::handle& stream) {
    const Eigen::VectorXd th = Vector(theta, "theta", d());
    Rng rng = StreamRng(Seed(seed, "seed"), StreamPath(stream, "stream"));
    py::gil_scoped_release release;
    return pg_->Hessian(th, rng);
  }
  double Evaluate(const py::handle& theta, const py::handle& episodes, const py::handle& seed,
                  const py::handle& stream) {
    const Eigen::VectorXd th = Vector(theta, "theta", d());
    const int n = static_cast<int>(Whole(episodes, "episodes", 1, 10000000));
    Rng rng = StreamRng(Seed(seed, "seed"), StreamPath(stream, "stream"));
    py::gil_scoped_release release;
    return pg_->Evaluate(th, n, rng);
  }
  py::dict Options() { return OptionsDict(options_); }

 private:
  int d() const { return domain_.spec().policy_dim(); }

  const Domain& domain_;
  std::unique_ptr<Task> task_;  // PolicyGradient keeps a reference
  PgOptions options_;
  RolloutOptions rollout_;
  std::unique_ptr<PolicyGradient> pg_;
};

// A batch from a user's own episodes: psi (N x d) and the discounted returns.
RolloutBatch UserBatch(const py::handle& psi, const py::handle& disc_return) {
  RolloutBatch b;
  b.psi = Matrix(psi, "psi", -1, -1);
  if (b.psi.rows() < 1 || b.psi.cols() < 1)
    throw py::value_error("psi must have at least one episode and one column");
  b.disc_return = Vector(disc_return, "disc_return", b.psi.rows());
  b.reward_sum = Eigen::VectorXd::Zero(b.psi.rows());
  b.horizon = 1;
  return b;
}

Eigen::MatrixXd HessianOf(const py::handle& weighted_xx, const py::handle& episodes,
                          const py::handle& sigma, const py::handle& action_dim, bool diagonal,
                          const py::handle& ridge, bool normalize) {
  RolloutBatch b;
  b.weighted_xx = Matrix(weighted_xx, "weighted_xx", -1, -1);
  if (b.weighted_xx.rows() != b.weighted_xx.cols() || b.weighted_xx.rows() == 0)
    throw py::value_error("weighted_xx must be a non-empty square matrix");
  b.reward_sum = Eigen::VectorXd::Zero(Whole(episodes, "episodes", 1, 1000000000));
  const double s = Finite(sigma, "sigma");
  if (!(s >= kMinPgSigma)) throw py::value_error("sigma must be >= 1e-6");
  const int da = static_cast<int>(Whole(action_dim, "action_dim", 1, 100000));
  const double r = Finite(ridge, "ridge");
  if (r < 0) throw py::value_error("ridge must be >= 0");
  return HessianGamma(b, s, da, HessianOptions{diagonal, r, normalize});
}

class PyDescriptorMap {
 public:
  PyDescriptorMap(const py::handle& domain, const std::vector<Task>& train, const py::dict& kw)
      : spec_(SpecOf(DomainName(domain))) {
    for (const Task& t : train) CheckTask(t, spec_);
    ReadOptions(kw, "DescriptorMap", options_);
    for (const std::string& f : options_.features) {
      bool known = false;
      for (const ParamRange& p : spec_.params) known = known || p.name == f;
      if (!known)
        throw py::value_error("DescriptorMap: 'features' names '" + f +
                              "', not a parameter of domain '" + spec_.name + "'");
    }
    if (options_.transform == DescriptorTransform::kStandardize && train.size() < 2)
      throw py::value_error("DescriptorMap: transform 'standardize' needs >= 2 training tasks");
    map_ = std::make_unique<DescriptorMap>(spec_, options_, train);
  }
  Eigen::VectorXd Phi(const Task& t) const {
    CheckTask(t, spec_);
    return map_->Phi(t);
  }
  int dim() const { return map_->dim(); }
  py::dict Options() { return OptionsDict(options_); }

 private:
  const DomainSpec& spec_;
  DescriptorOptions options_;
  std::unique_ptr<DescriptorMap> map_;
};

}  // namespace

void BindPolicyGradient(py::module_& m) {
  py::class_<PyPolicyGradient>(m, "PolicyGradient",
                               "Policy gradient on one task with the CLI's pg options")
      .def(py::init([](py::handle domain, const Task& task, const py::kwargs& options) {
             return std::make_unique<PyPolicyGradient>(domain, task, options);
           }),
           py::arg("domain"), py::arg("task"))
      .def("iterate", &PyPolicyGradient::Iterate, py::arg("theta"), py::arg("seed"),
           py::arg("stream") = py::tuple())
      .def("hessian", &PyPolicyGradient::Hessian, py::arg("theta"), py::arg("seed"),
           py::arg("stream") = py::tuple())
      .def("evaluate", &PyPolicyGradient::Evaluate, py::arg("theta"), py::arg("episodes"),
           py::arg("seed"), py::arg("stream") = py::tuple())
      .def("options", &PyPolicyGradient::Options);
  m.def(
      "enac", [](py::handle psi, py::handle r) { return EnacGradient(UserBatch(psi, r)); },
      py::arg("psi"), py::arg("disc_return"),
      "eNAC's natural gradient w (docs/method.md, section 3)");
  m.def(
      "reinforce",
      [](py::handle psi, py::handle r) { return ReinforceGradient(UserBatch(psi, r)); },
      py::arg("psi"), py::arg("disc_return"), "REINFORCE's gradient with the optimal baseline");
  m.def("hessian_gamma", &HessianOf, py::arg("weighted_xx"), py::arg("episodes"), py::arg("sigma"),
        py::arg("action_dim"), py::arg("diagonal") = false, py::arg("ridge") = 1e-6,
        py::arg("normalize") = false);
  py::class_<PyDescriptorMap>(m, "DescriptorMap",
                              "Task descriptors phi(m) (docs/method.md, section 1)")
      .def(py::init(
               [](py::handle domain, const std::vector<Task>& train, const py::kwargs& options) {
                 return std::make_unique<PyDescriptorMap>(domain, train, options);
               }),
           py::arg("domain"), py::arg("train_tasks"))
      .def("phi", &PyDescriptorMap::Phi, py::arg("task"))
      .def_property_readonly("dim", &PyDescriptorMap::dim)
      .def("options", &PyDescriptorMap::Options);
  m.def(
      "learner_seed",
      [](py::handle seed, py::handle trial, const std::string& method) {
        return LearnerSeed(Seed(seed, "seed"), static_cast<int>(Whole(trial, "trial", 0, 1 << 30)),
                           method);
      },
      py::arg("seed"), py::arg("trial"), py::arg("method"),
      "The stream root of a method's learner in a CLI run's trial");
  m.def(
      "lifelong_schedule",
      [](py::handle seed, py::handle trial, py::handle n) {
        return LifelongSchedule(Seed(seed, "seed"),
                                static_cast<int>(Whole(trial, "trial", 0, 1 << 30)),
                                static_cast<int>(Whole(n, "n", 1, 1000000)));
      },
      py::arg("seed"), py::arg("trial"), py::arg("n"), "A CLI trial's order of training tasks");
}

}  // namespace tadell::python
