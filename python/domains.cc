// The domains of lib/domains/ from Python: their specs, tasks, the dynamics,
// an episode, a batch of rollouts from a named random stream (the CLI's
// streams: core/rng.h, rl/protocol.h), the linearisation and the LQR policy.
#include <memory>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "control/lqr.h"
#include "convert.h"
#include "domains/domain.h"
#include "rollout_options.h"

namespace tadell::python {

namespace {

py::dict SpecDict(const DomainSpec& spec) {
  py::dict d;
  d["name"] = spec.name;
  d["summary"] = spec.summary;
  d["state_names"] = spec.state_names;
  d["action_names"] = spec.action_names;
  py::list params;
  for (const ParamRange& p : spec.params)
    params.append(py::dict(py::arg("name") = p.name, py::arg("lo") = p.lo, py::arg("hi") = p.hi,
                           py::arg("doc") = p.doc));
  d["params"] = params;
  py::list box;
  for (const Interval& i : spec.start_box) box.append(py::make_tuple(i.lo, i.hi));
  d["start_box"] = box;
  d["dt"] = spec.dt;
  d["failure"] = spec.failure;
  d["base_learner"] = spec.base_learner;
  d["state_dim"] = spec.state_dim();
  d["action_dim"] = spec.action_dim();
  d["policy_dim"] = spec.policy_dim();
  return d;
}

// The parameters of a task, as a dict by name or a sequence in spec order,
// each finite and inside its sampling range (outside it the dynamics may be
// undefined: sm's m = 0 divides by zero).
std::vector<double> TaskParams(const DomainSpec& spec, const py::handle& params) {
  std::vector<double> values(spec.params.size());
  if (py::isinstance<py::dict>(params)) {
    const py::dict d = params.cast<py::dict>();
    for (const auto& [k, v] : d) {
      bool known = false;
      for (const ParamRange& p : spec.params)
        known = known || py::str(k).cast<std::string>() == p.name;
      if (!known)
        throw py::key_error("domain '" + spec.name + "' has no parameter " +
                            std::string(py::repr(k)));
    }
    for (std::size_t i = 0; i < spec.params.size(); ++i) {
      const std::string& name = spec.params[i].name;
      if (!d.contains(name))
        throw py::key_error("params: domain '" + spec.name + "' needs parameter '" + name + "'");
      values[i] = Finite(d[name.c_str()], "params['" + name + "']");
    }
  } else {
    const Eigen::VectorXd v = Vector(params, "params", static_cast<Eigen::Index>(values.size()));
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = v[static_cast<Eigen::Index>(i)];
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    const ParamRange& p = spec.params[i];
    if (!(values[i] >= p.lo && values[i] <= p.hi))
      throw py::value_error("params: " + p.name + " = " + std::to_string(values[i]) +
                            " is outside the range [" + std::to_string(p.lo) + ", " +
                            std::to_string(p.hi) + "] of domain '" + spec.name + "' (" + p.doc +
                            ")");
  }
  return values;
}

class PyDomain {
 public:
  explicit PyDomain(const std::string& name) : domain_(Domains().Get(name)) {}
  const DomainSpec& spec() const { return domain_->spec(); }
  const Domain& domain() const { return *domain_; }
  int ds() const { return spec().state_dim(); }
  int da() const { return spec().action_dim(); }

  Task MakeTask(const py::handle& params, const py::handle& x0) const {
    Task t;
    t.params = TaskParams(spec(), params);
    t.x0 = x0.is_none() ? Eigen::VectorXd::Zero(ds()) : Vector(x0, "x0", ds());
    return t;
  }
  Task Sample(const py::handle& seed, const py::handle& stream) const {
    Rng rng = StreamRng(Seed(seed, "seed"), StreamPath(stream, "stream"));
    return SampleTask(spec(), spec().start_box, rng);
  }
  void CheckTask(const Task& t) const {
    if (t.params.size() != spec().params.size() || t.x0.size() != ds())
      throw py::value_error("task: not a task of domain '" + spec().name + "'");
  }
  Eigen::VectorXd Derivative(const Task& t, const py::handle& x, const py::handle& u) const {
    CheckTask(t);
    return domain_->Derivative(t, Vector(x, "x", ds()), Vector(u, "u", da()));
  }
  Eigen::VectorXd Step(const Task& t, const py::handle& x, const py::handle& u) const {
    CheckTask(t);
    return domain_->Step(t, Vector(x, "x", ds()), Vector(u, "u", da()));
  }
  bool Failed(const py::handle& x) const { return domain_->Failed(Vector(x, "x", ds())); }
  py::tuple Linearize(const Task& t) const {
    CheckTask(t);
    const Linearization lin = domain_->Linearize(t);
    return py::make_tuple(lin.A, lin.B);
  }
  Eigen::VectorXd Lqr(const Task& t, const py::handle& action_cost) const {
    CheckTask(t);
    const double c = Finite(action_cost, "action_cost");
    if (c < 0) throw py::value_error("action_cost must be >= 0");
    py::gil_scoped_release release;
    return LqrPolicy(*domain_, t, c);
  }
  py::dict Simulate(const Task& t, const py::handle& theta, const py::handle& x0,
                    const py::handle& sigma, const py::handle& steps, const py::handle& seed,
                    const py::handle& action_cost, const py::handle& fail_reward) const;
  py::dict Rollouts(const Task& t, const py::handle& theta, const py::handle& episodes,
                    const py::handle& seed, const py::handle& stream,
                    const py::dict& options) const;

 private:
  std::shared_ptr<const Domain> domain_;
};

// One trajectory from exactly x0 (default: the task's x0) with the policy
// theta and noise sigma drawn from the stream `tadell simulate --seed` uses.
py::dict PyDomain::Simulate(const Task& t, const py::handle& theta, const py::handle& x0,
                            const py::handle& sigma, const py::handle& steps,
                            const py::handle& seed, const py::handle& action_cost,
                            const py::handle& fail_reward) const {
  CheckTask(t);
  const Eigen::VectorXd th = Vector(theta, "theta", spec().policy_dim());
  const Eigen::VectorXd start = x0.is_none() ? t.x0 : Vector(x0, "x0", ds());
  const double s = Finite(sigma, "sigma");
  if (s < 0) throw py::value_error("sigma must be >= 0");
  const int n = static_cast<int>(Whole(steps, "steps", 1, 1000000));
  RewardOptions reward;
  reward.action_cost = Finite(action_cost, "action_cost");
  if (reward.action_cost < 0) throw py::value_error("action_cost must be >= 0");
  reward.fail_reward = Finite(fail_reward, "fail_reward");
  Rng rng = StreamRng(Seed(seed, "seed"), {StreamLabel("simulate")});
  Trajectory traj;
  {
    py::gil_scoped_release release;
    traj = domain_->SimulatePolicy(t, start, th, s, n, reward, rng);
  }
  py::dict out;
  out["states"] = traj.states;
  out["actions"] = traj.actions;
  out["rewards"] = traj.rewards;
  out["failed_at"] = traj.failed_at;
  return out;
}

py::dict PyDomain::Rollouts(const Task& t, const py::handle& theta, const py::handle& episodes,
                            const py::handle& seed, const py::handle& stream,
                            const py::dict& options) const {
  CheckTask(t);
  const Eigen::VectorXd th = Vector(theta, "theta", spec().policy_dim());
  const int n = static_cast<int>(Whole(episodes, "episodes", 1, 10000000));
  const RolloutOptions o = ReadRolloutOptions(options, spec(), "rollouts");
  Rng rng = StreamRng(Seed(seed, "seed"), StreamPath(stream, "stream"));
  RolloutBatch batch;
  {
    py::gil_scoped_release release;
    domain_->Rollouts(t, th, o, n, rng, &batch);
  }
  return BatchDict(batch);
}

}  // namespace

void BindDomains(py::module_& m) {
  py::class_<Task>(m, "Task", "A task: its parameters (in the spec's order) and its start state")
      .def_property_readonly("params",
                             [](const Task& t) {
                               return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
                                   t.params.data(), static_cast<Eigen::Index>(t.params.size())));
                             })
      .def_property_readonly("x0", [](const Task& t) { return t.x0; })
      .def("__repr__", [](const Task& t) {
        std::string s = "Task(params=[";
        for (std::size_t i = 0; i < t.params.size(); ++i)
          s += (i ? ", " : "") + std::to_string(t.params[i]);
        return s + "])";
      });
  py::class_<PyDomain>(m, "Domain", "A registered domain (tadell.domain_names())")
      .def(py::init<const std::string&>(), py::arg("name"))
      .def_property_readonly("spec", [](const PyDomain& d) { return SpecDict(d.spec()); })
      .def_property_readonly("name", [](const PyDomain& d) { return d.spec().name; })
      .def("task", &PyDomain::MakeTask, py::arg("params"), py::arg("x0") = py::none())
      .def("sample_task", &PyDomain::Sample, py::arg("seed"), py::arg("stream") = py::tuple())
      .def("derivative", &PyDomain::Derivative, py::arg("task"), py::arg("x"), py::arg("u"))
      .def("step", &PyDomain::Step, py::arg("task"), py::arg("x"), py::arg("u"))
      .def("failed", &PyDomain::Failed, py::arg("x"))
      .def("linearize", &PyDomain::Linearize, py::arg("task"))
      .def("lqr_policy", &PyDomain::Lqr, py::arg("task"), py::arg("action_cost") = 0.1)
      .def("simulate", &PyDomain::Simulate, py::arg("task"), py::arg("theta"),
           py::arg("x0") = py::none(), py::arg("sigma") = 0.0, py::arg("steps") = 100,
           py::arg("seed") = 1, py::arg("action_cost") = 0.1, py::arg("fail_reward") = -10.0)
      .def(
          "rollouts",
          [](const PyDomain& d, const Task& t, py::handle theta, py::handle episodes,
             py::handle seed, py::handle stream, const py::kwargs& options) {
            return d.Rollouts(t, theta, episodes, seed, stream, options);
          },
          py::arg("task"), py::arg("theta"), py::arg("episodes"), py::arg("seed"),
          py::arg("stream") = py::tuple());
  m.def(
      "domain_names", [] { return Domains().Names(); }, "Every registered domain");
}

}  // namespace tadell::python
