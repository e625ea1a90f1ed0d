// The supervised family of lib/supervised/ from Python (the compiled part of
// tadell.supervised; docs/python.md, "Supervised estimators"): the base
// learner's alpha(t), Gamma(t), the predictions and metrics, the descriptor
// features and the CSV loader of the CLI, and the seed of a supervised
// trial's learners. The scikit-learn style estimators are written in Python
// over these and the learners (python/tadell/supervised.py). Every argument
// is checked here before it reaches the library.
#include <cstdint>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "convert.h"
#include "core/enum_names.h"
#include "core/rng.h"
#include "options.h"
#include "supervised/base_learner.h"
#include "supervised/baselines.h"
#include "supervised/config.h"
#include "supervised/csv_data.h"
#include "supervised/metrics.h"
#include "supervised/preprocess.h"
#include "supervised/protocol.h"

namespace tadell::python {

namespace {

Problem ProblemArg(const py::handle& obj) {
  if (!py::isinstance<py::str>(obj))
    throw py::type_error("problem must be 'regression' or 'classification'");
  const std::string name = obj.cast<std::string>();
  const std::optional<Problem> p = ParseEnum<Problem>(name);
  if (!p)
    throw py::value_error("problem must be 'regression' or 'classification', got '" + name + "'");
  return *p;
}

// Labels of a classification problem are 0 or 1.
void CheckLabels(const Eigen::VectorXd& y, const std::string& name) {
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (y(i) != 0.0 && y(i) != 1.0)
      throw py::value_error(name + " must hold labels 0 or 1, got " +
                            std::string(py::repr(py::float_(y(i)))) + " at index " +
                            std::to_string(i));
}

// X (n x p, n >= 1) and y (n), checked; labels 0/1 for classification.
std::pair<Eigen::MatrixXd, Eigen::VectorXd> Data(const py::handle& x, const py::handle& y,
                                                 Problem problem) {
  Eigen::MatrixXd xm = Matrix(x, "X", -1, -1);
  if (xm.rows() == 0 || xm.cols() == 0)
    throw py::value_error("X must have at least one row and one column, got " +
                          std::to_string(xm.rows()) + " x " + std::to_string(xm.cols()));
  Eigen::VectorXd yv = Vector(y, "y", xm.rows());
  if (problem == Problem::kClassification) CheckLabels(yv, "y");
  return {std::move(xm), std::move(yv)};
}

// Eqs. S1-S5 (supervised/base_learner.h) on X as given: its last column
// should be the constant 1 (the estimators append it).
py::dict BaseFitPy(const py::handle& x, const py::handle& y, const py::handle& problem,
                   const py::dict& kwargs) {
  const Problem p = ProblemArg(problem);
  auto [xm, yv] = Data(x, y, p);
  BaseLearnerOptions options;
  ReadOptions(kwargs, "base", options);
  BaseFit fit;
  {
    py::gil_scoped_release release;
    fit = p == Problem::kRegression ? FitRidge(xm, yv, options.beta, options.penalize_intercept)
                                    : FitLogistic(xm, yv, options.c, options);
  }
  py::dict out;
  out["alpha"] = fit.alpha;
  out["gamma"] = fit.gamma;
  out["iterations"] = fit.iterations;
  return out;
}

Eigen::MatrixXd Features(const py::handle& x, Eigen::Index cols) {
  const Eigen::MatrixXd xm = Matrix(x, "X", -1, cols);
  if (xm.rows() == 0) throw py::value_error("X must have at least one row");
  return xm;
}

Eigen::VectorXd PredictPy(const py::handle& x, const py::handle& theta, const py::handle& problem) {
  const Problem p = ProblemArg(problem);
  const Eigen::VectorXd t = Vector(theta, "theta");
  return Predict(p, Features(x, t.size()), t);
}

py::dict EvaluatePy(const py::handle& x, const py::handle& y, const py::handle& theta,
                    const py::handle& problem) {
  const Problem p = ProblemArg(problem);
  const Eigen::VectorXd t = Vector(theta, "theta");
  const Eigen::MatrixXd xm = Features(x, t.size());
  const Eigen::VectorXd yv = Vector(y, "y", xm.rows());
  if (p == Problem::kClassification) CheckLabels(yv, "y");
  py::dict out;
  for (const auto& [metric, value] : Evaluate(p, xm, yv, t)) out[ToString(metric).c_str()] = value;
  return out;
}

// A metric of (y, yhat) with equal lengths; labels 0/1 where `labels`.
template <double (*F)(const Eigen::VectorXd&, const Eigen::VectorXd&)>
double MetricPy(const py::handle& y, const py::handle& yhat, bool labels) {
  const Eigen::VectorXd yv = Vector(y, "y_true");
  if (labels) CheckLabels(yv, "y_true");
  return F(yv, Vector(yhat, labels ? "y_score" : "y_pred", yv.size()));
}

// The CLI's learner seed in a supervised trial (supervised/trial.cc,
// supervised/methods.cc): the fit's root {trial, "learners", n + 1, tasks}
// (n = -1 for all samples), then the method's {method}.
std::uint64_t LearnerSeedPy(const py::handle& seed, const py::handle& trial,
                            const std::string& method, const py::handle& train_tasks,
                            const py::handle& n) {
  const std::uint64_t root = Seed(seed, "seed");
  const auto r = static_cast<std::uint64_t>(Whole(trial, "trial", 0, 1 << 30));
  const auto tasks = static_cast<std::uint64_t>(Whole(train_tasks, "train_tasks", 1, 1 << 30));
  const long long samples = n.is_none() ? -1 : Whole(n, "n", 1, 1 << 30);
  const std::uint64_t fit =
      Rng::ForStream(root, {r, StreamLabel("learners"), static_cast<std::uint64_t>(samples + 1),
                            tasks})
          .NextU64();
  return Rng::ForStream(fit, {StreamLabel(method)}).NextU64();
}

// supervised/protocol.h's DescriptorFeatures with the statistics of the
// rows of `train` (one descriptor a row), applied to the rows of `descriptors`.
Eigen::MatrixXd DescriptorFeaturesPy(const py::handle& train, const py::handle& descriptors,
                                     const py::dict& kwargs) {
  const Eigen::MatrixXd tr = Matrix(train, "train_descriptors", -1, -1);
  if (tr.rows() == 0 || tr.cols() == 0)
    throw py::value_error("train_descriptors must have at least one row and one column");
  const Eigen::MatrixXd ds = Matrix(descriptors, "descriptors", -1, tr.cols());
  SupervisedDescriptorOptions options;
  ReadOptions(kwargs, "descriptor", options);
  SupervisedData data;
  std::vector<int> train_ids, ids;
  for (Eigen::Index i = 0; i < tr.rows(); ++i) {
    data.tasks.push_back(SupervisedTask{});
    data.tasks.back().descriptor = tr.row(i).transpose();
    train_ids.push_back(static_cast<int>(i));
  }
  for (Eigen::Index i = 0; i < ds.rows(); ++i) {
    data.tasks.push_back(SupervisedTask{});
    data.tasks.back().descriptor = ds.row(i).transpose();
    ids.push_back(static_cast<int>(tr.rows() + i));
  }
  const std::vector<Eigen::VectorXd> phi = DescriptorFeatures(options, data, train_ids, ids);
  Eigen::MatrixXd out(ds.rows(), phi.empty() ? tr.cols() + (options.constant != 0.0 ? 1 : 0)
                                             : phi.front().size());
  for (std::size_t i = 0; i < phi.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = phi[i];
  return out;
}

// supervised/csv_data.h's LoadCsvData with the config's data.csv keys.
py::dict LoadCsvPy(const py::dict& kwargs) {
  CsvDataOptions options;
  ReadOptions(kwargs, "data.csv", options);
  SupervisedData data;
  {
    py::gil_scoped_release release;
    data = LoadCsvData(options);
  }
  py::list tasks;
  for (const SupervisedTask& t : data.tasks) {
    py::dict task;
    task["name"] = t.name;
    task["x"] = t.x;
    task["y"] = t.y;
    task["descriptor"] = t.descriptor;
    tasks.append(task);
  }
  py::dict out;
  out["problem"] = ToString(data.problem);
  out["source"] = data.source;
  out["source_hash"] = data.source_hash;
  out["feature_names"] = data.feature_names;
  out["descriptor_names"] = data.descriptor_names;
  out["tasks"] = tasks;
  return out;
}


// A list of tasks' (X, y) as SupervisedTask parts: X with the constant
// column last and the same column count in every part, labels 0/1 for
// classification, at least one row in all.
std::vector<SupervisedTask> Parts(const py::handle& xs, const py::handle& ys, Problem problem) {
  const py::list xl = py::list(py::reinterpret_borrow<py::object>(xs));
  const py::list yl = py::list(py::reinterpret_borrow<py::object>(ys));
  if (xl.size() == 0 || xl.size() != yl.size())
    throw py::value_error("Xs and ys must be non-empty lists of equal length, got " +
                          std::to_string(xl.size()) + " and " + std::to_string(yl.size()));
  std::vector<SupervisedTask> parts;
  for (std::size_t i = 0; i < xl.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    SupervisedTask t;
    t.id = static_cast<int>(i);
    t.name = std::to_string(i);
    t.x = Matrix(xl[i], "Xs" + at, -1, parts.empty() ? -1 : parts.front().x.cols());
    if (t.x.cols() < 1) throw py::value_error("Xs" + at + " must have the constant column");
    t.y = Vector(yl[i], "ys" + at, t.x.rows());
    if (problem == Problem::kClassification) CheckLabels(t.y, "ys" + at);
    parts.push_back(std::move(t));
  }
  Eigen::Index rows = 0;
  for (const SupervisedTask& t : parts) rows += t.x.rows();
  if (rows == 0) throw py::value_error("Xs must hold at least one row in all");
  return parts;
}

py::dict PreprocessDict(const Preprocess& p) {
  py::dict out;
  out["feature_mean"] = p.feature_mean;
  out["feature_scale"] = p.feature_scale;
  out["target_mean"] = p.target_mean;
  out["target_scale"] = p.target_scale;
  out["coupling_scale"] = p.coupling_scale;
  return out;
}

Preprocess PreprocessArg(const py::dict& d) {
  for (const char* key :
       {"feature_mean", "feature_scale", "target_mean", "target_scale", "coupling_scale"})
    if (!d.contains(key)) throw py::value_error(std::string("preprocess needs '") + key + "'");
  Preprocess p;
  p.feature_mean = Vector(d["feature_mean"], "preprocess['feature_mean']");
  p.feature_scale = Vector(d["feature_scale"], "preprocess['feature_scale']",
                           p.feature_mean.size());
  if ((p.feature_scale.array() <= 0.0).any())
    throw py::value_error("preprocess['feature_scale'] must be > 0");
  p.target_mean = Finite(d["target_mean"], "preprocess['target_mean']");
  p.target_scale = Finite(d["target_scale"], "preprocess['target_scale']");
  p.coupling_scale = Finite(d["coupling_scale"], "preprocess['coupling_scale']");
  if (p.target_scale <= 0.0 || p.coupling_scale <= 0.0)
    throw py::value_error("preprocess['target_scale'] and ['coupling_scale'] must be > 0");
  return p;
}

// Eqs. P1-P3 (supervised/preprocess.h) from the rows of the parts.
py::dict FitPreprocessPy(const py::handle& xs, const py::handle& ys, const py::handle& problem,
                         const py::dict& kwargs) {
  const Problem p = ProblemArg(problem);
  PreprocessOptions options;
  ReadOptions(kwargs, "preprocess", options);
  return PreprocessDict(FitPreprocess(options, p, Parts(xs, ys, p)));
}

// Eqs. P1-P2 on (X, y): (X~, y~); y may be None (then y~ is None).
py::tuple ApplyPreprocessPy(const py::dict& pre, const py::handle& x, const py::handle& y) {
  const Preprocess p = PreprocessArg(pre);
  SupervisedTask t;
  t.x = Matrix(x, "X", -1, p.feature_mean.size() + 1);
  t.y = y.is_none() ? Eigen::VectorXd::Zero(t.x.rows()) : Vector(y, "y", t.x.rows());
  const SupervisedTask out = ApplyPreprocess(p, t);
  return py::make_tuple(out.x, y.is_none() ? py::object(py::none()) : py::cast(out.y));
}

Eigen::VectorXd RawModelPy(const py::dict& pre, const py::handle& theta) {
  const Preprocess p = PreprocessArg(pre);
  return RawModel(p, Vector(theta, "theta", p.feature_mean.size() + 1));
}

Eigen::VectorXd ConstantModelPy(const py::handle& xs, const py::handle& ys,
                                const py::handle& problem) {
  const Problem p = ProblemArg(problem);
  return ConstantModel(p, Parts(xs, ys, p));
}

}  // namespace

void BindSupervised(py::module_& m) {
  py::module_ s = m.def_submodule("_supervised", "The supervised family (tadell.supervised)");
  s.def(
      "base_fit",
      [](py::handle x, py::handle y, py::handle problem, const py::kwargs& options) {
        return BaseFitPy(x, y, problem, options);
      },
      py::arg("X"), py::arg("y"), py::arg("problem"),
      "alpha, Gamma of the base learner (ridge or L2-logistic) on X (constant column last), y");
  s.def("predict", &PredictPy, py::arg("X"), py::arg("theta"), py::arg("problem"),
        "X theta (regression) or sigmoid(X theta) (classification)");
  s.def("evaluate", &EvaluatePy, py::arg("X"), py::arg("y"), py::arg("theta"),
        py::arg("problem"), "Every metric of the problem for the model theta on (X, y)");
  s.def(
      "rmse", [](py::handle y, py::handle p) { return MetricPy<&Rmse>(y, p, false); },
      py::arg("y_true"), py::arg("y_pred"));
  s.def(
      "explained_variance",
      [](py::handle y, py::handle p) { return MetricPy<&ExplainedVariance>(y, p, false); },
      py::arg("y_true"), py::arg("y_pred"), "1 - MSE / Var(y) (scikit-learn's r2_score)");
  s.def(
      "auc", [](py::handle y, py::handle p) { return MetricPy<&Auc>(y, p, true); },
      py::arg("y_true"), py::arg("y_score"));
  s.def(
      "accuracy", [](py::handle y, py::handle p) { return MetricPy<&Accuracy>(y, p, true); },
      py::arg("y_true"), py::arg("margins"),
      "share of labels equal to [margin > 0] (a margin of exactly 0 predicts 0)");
  s.def(
      "fit_preprocess",
      [](py::handle xs, py::handle ys, py::handle problem, const py::kwargs& options) {
        return FitPreprocessPy(xs, ys, problem, options);
      },
      py::arg("Xs"), py::arg("ys"), py::arg("problem"),
      "Eqs. P1-P3: the preprocessing statistics of the rows of Xs (constant column last), ys; "
      "options are the config's preprocess: keys features, target");
  s.def("apply_preprocess", &ApplyPreprocessPy, py::arg("preprocess"), py::arg("X"),
        py::arg("y") = py::none(), "Eqs. P1-P2: (X~, y~) of (X, y) (constant column last)");
  s.def("raw_model", &RawModelPy, py::arg("preprocess"), py::arg("theta"),
        "Eq. P4: the model of the raw data equal to theta of the transformed data");
  s.def("constant_model", &ConstantModelPy, py::arg("Xs"), py::arg("ys"), py::arg("problem"),
        "Eq. S14: (0, ..., 0, b), b the mean target or the log-odds of label 1 of the rows");
  s.def("learner_seed", &LearnerSeedPy, py::arg("seed"), py::arg("trial"), py::arg("method"),
        py::arg("train_tasks"), py::arg("n") = py::none(),
        "The stream root of a method's learner in a supervised CLI trial");
  s.def(
      "descriptor_features",
      [](py::handle train, py::handle descriptors, const py::kwargs& options) {
        return DescriptorFeaturesPy(train, descriptors, options);
      },
      py::arg("train_descriptors"), py::arg("descriptors"),
      "phi(m): the CLI's descriptor transform with the training tasks' statistics");
  s.def(
      "load_csv", [](const py::kwargs& options) { return LoadCsvPy(options); },
      "A data set from a CSV file, with the keys of a config's data.csv section");
}

}  // namespace tadell::python
