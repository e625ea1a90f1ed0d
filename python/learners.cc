// The learners of lib/learners/ from Python: one wrapper over the Learner
// interface, built from the method registry by its YAML name with that
// method's options section as keyword arguments (python/tadell/__init__.py
// names the classes: PgElla, TaDeLL, GoMtl, TaDeMtl). Every argument is
// checked here, before it reaches the library.
#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include <Eigen/Eigenvalues>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "convert.h"
#include "learners/learner.h"
#include "learners/method_options.h"
#include "options.h"
#include "sparse/lasso.h"

namespace tadell::python {

namespace {

// Gamma(t) must be symmetric positive semi-definite (docs/method.md, Eq. 4):
// asymmetry above 1e-10 of its largest entry, or an eigenvalue below -1e-10 d
// times it, is refused, naming the task.
void CheckGamma(const Eigen::MatrixXd& g, int task) {
  const double scale = g.size() > 0 ? g.cwiseAbs().maxCoeff() : 0.0;
  const std::string who = "gamma of task " + std::to_string(task);
  if (scale == 0.0) return;
  const double asym = (g - g.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-10 * scale)
    throw py::value_error(who + " must be symmetric (|G - G'| up to " + std::to_string(asym) +
                          ")");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(g, Eigen::EigenvaluesOnly);
  const double lowest = eig.eigenvalues().minCoeff();
  if (lowest < -1e-10 * static_cast<double>(g.rows()) * scale)
    throw py::value_error(who + " must be positive semi-definite (an eigenvalue " +
                          std::to_string(lowest) + ")");
}

class PyLearner {
 public:
  PyLearner(const std::string& method, const py::handle& policy_dim,
            const py::handle& descriptor_dim, const py::handle& seed, const py::handle& theta_init,
            const py::handle& constant_features, const py::dict& kwargs)
      : method_(method), info_(Methods().Get(method)) {
    if (info_.probes_tasks || info_.theta_init_baseline || !info_.tunable())
      throw py::value_error("method '" + method +
                            "' is not a dictionary learner (the module has pg_ella, tadell, "
                            "go_mtl, tademtl and the other tunable methods)");
    ctx_.policy_dim = static_cast<int>(Whole(policy_dim, "policy_dim", 1, 100000));
    ctx_.descriptor_dim = static_cast<int>(
        Whole(descriptor_dim, "descriptor_dim", info_.uses_descriptors ? 1 : 0, 100000));
    ctx_.descriptor_constant_features =
        static_cast<int>(Whole(constant_features, "constant_features", 0, ctx_.descriptor_dim));
    ctx_.seed = Seed(seed, "seed");
    ctx_.theta_init = theta_init.is_none() ? Eigen::VectorXd::Zero(ctx_.policy_dim)
                                           : Vector(theta_init, "theta_init", ctx_.policy_dim);
    ctx_.train_tasks = 1;
    if (!info_.options_section.empty())
      ReadSection(kwargs, info_.options_section, info_.options_section, options_);
    else if (!kwargs.empty())
      throw py::value_error("method '" + method + "' has no options");
    const DictionaryOptions* dict = info_.tuned_options(options_);
    if (const std::string e = BasisSizeError("k", dict->k, ctx_.policy_dim, ""); !e.empty())
      throw py::value_error(method + ": " + e);
    learner_ = info_.make(ctx_, options_);
  }

  // One observation; `task` a whole number >= 0.
  void Observe(const py::handle& task, const py::handle& alpha, const py::handle& gamma,
               const py::handle& phi) {
    const int t = static_cast<int>(Whole(task, "task", 0, 1 << 30));
    const Eigen::VectorXd a = Vector(alpha, "alpha", ctx_.policy_dim);
    const Eigen::MatrixXd g = Matrix(gamma, "gamma", ctx_.policy_dim, ctx_.policy_dim);
    CheckGamma(g, t);
    Eigen::VectorXd p;
    if (info_.uses_descriptors) {
      if (phi.is_none()) throw py::value_error(method_ + " needs the descriptor phi of the task");
      p = Vector(phi, "phi", ctx_.descriptor_dim);
    } else if (!phi.is_none() && ctx_.descriptor_dim > 0) {
      p = Vector(phi, "phi", ctx_.descriptor_dim);
    }
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(mutex_);
    learner_->Observe(Observation{t, a, g, p});
    seen_.insert(t);
  }

  void Finish() {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(mutex_);
    learner_->Finish();
  }

  Eigen::VectorXd Theta(const py::handle& task) const {
    const int t = static_cast<int>(Whole(task, "task", 0, 1 << 30));
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!seen_.count(t))
      throw py::key_error("task " + std::to_string(t) + " was never given to " + method_);
    return learner_->Policy(t);
  }

  py::tuple ZeroShot(const py::handle& phi) const {
    if (!info_.zero_shot) throw py::value_error(method_ + " has no zero-shot policy");
    const Eigen::VectorXd p = Vector(phi, "phi", ctx_.descriptor_dim);
    std::optional<ZeroShotPolicy> z;
    {
      py::gil_scoped_release release;
      const std::lock_guard<std::mutex> lock(mutex_);
      z = learner_->ZeroShot(p);
    }
    if (!z) throw py::value_error(method_ + " has no zero-shot policy");
    return py::make_tuple(z->theta, z->code);
  }

  // The learned model (bases, codes, rhos) as a dict.
  py::dict Model() const {
    py::dict out;
    std::optional<LearnedModel> m;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      m = learner_->Model();
    }
    if (!m) return out;
    out["L"] = m->l;
    out["D"] = m->d.size() > 0 ? py::cast(m->d) : py::none();
    out["codes"] = m->codes;
    out["rhos"] = m->rhos;
    out["mu"] = m->mu;
    out["zero_shot_mu"] = m->zero_shot_mu;
    out["lambda"] = m->lambda;
    out["objective"] = m->objective;
    return out;
  }

  py::dict Options() {
    return info_.options_section.empty() ? py::dict()
                                         : SectionDict(options_, info_.options_section);
  }
  const std::string& method() const { return method_; }
  bool uses_descriptors() const { return info_.uses_descriptors; }
  bool has_zero_shot() const { return info_.zero_shot; }
  std::set<int> tasks() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return seen_;
  }
  int policy_dim() const { return ctx_.policy_dim; }
  int descriptor_dim() const { return ctx_.descriptor_dim; }

 private:
  std::string method_;
  const MethodInfo& info_;
  LearnerContext ctx_;
  MethodOptions options_;
  std::unique_ptr<Learner> learner_;
  std::set<int> seen_;
  // The GIL is released during updates: one learner used from several
  // Python threads takes its calls one at a time.
  mutable std::mutex mutex_;
};

// LASSO (sparse/lasso.h): min s'Gs - 2 s'c + mu ||s||_1.
Eigen::VectorXd Lasso(const py::handle& gram, const py::handle& c, const py::handle& mu,
                      const py::dict& kwargs) {
  const Eigen::MatrixXd g = Matrix(gram, "gram", -1, -1);
  if (g.rows() != g.cols() || g.rows() == 0)
    throw py::value_error("gram must be a non-empty square matrix");
  const double scale = std::max(1.0, g.cwiseAbs().maxCoeff());
  if ((g - g.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw py::value_error("gram must be symmetric");
  if ((g.diagonal().array() < 0).any())
    throw py::value_error("gram must be positive semi-definite (a negative diagonal entry)");
  const Eigen::VectorXd cv = Vector(c, "c", g.rows());
  const double m = Finite(mu, "mu");
  if (m < 0) throw py::value_error("mu must be >= 0");
  LassoOptions options;
  ReadOptions(kwargs, "lasso", options);
  py::gil_scoped_release release;
  return SolveLassoGram(g, cv, m, options).s;
}

}  // namespace

void BindLearners(py::module_& m) {
  py::class_<PyLearner>(m, "_Learner",
                        "A dictionary learner of the method registry (see tadell.TaDeLL)")
      .def(py::init<const std::string&, py::handle, py::handle, py::handle, py::handle, py::handle,
                    const py::dict&>(),
           py::arg("method"), py::arg("policy_dim"), py::arg("descriptor_dim"), py::arg("seed"),
           py::arg("theta_init"), py::arg("constant_features"), py::arg("options"))
      .def("observe", &PyLearner::Observe, py::arg("task"), py::arg("alpha"), py::arg("gamma"),
           py::arg("phi") = py::none())
      .def("finish", &PyLearner::Finish)
      .def("theta", &PyLearner::Theta, py::arg("task"))
      .def("zero_shot", &PyLearner::ZeroShot, py::arg("phi"))
      .def("model", &PyLearner::Model)
      .def("options", &PyLearner::Options)
      .def_property_readonly("method", &PyLearner::method)
      .def_property_readonly("uses_descriptors", &PyLearner::uses_descriptors)
      .def_property_readonly("has_zero_shot", &PyLearner::has_zero_shot)
      .def_property_readonly("tasks", &PyLearner::tasks)
      .def_property_readonly("policy_dim", &PyLearner::policy_dim)
      .def_property_readonly("descriptor_dim", &PyLearner::descriptor_dim);
  m.def(
      "lasso",
      [](py::handle gram, py::handle c, py::handle mu, const py::kwargs& options) {
        return Lasso(gram, c, mu, options);
      },
      py::arg("gram"), py::arg("c"), py::arg("mu"),
      "s = argmin s'Gs - 2 s'c + mu ||s||_1 (coordinate descent; docs/method.md, section 4.2)");
  m.def(
      "method_names", [] { return Methods().Names(); }, "Every registered method");
}

}  // namespace tadell::python
