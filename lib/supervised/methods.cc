#include "supervised/methods.h"

#include "core/interrupt.h"
#include "core/rng.h"
#include "supervised/baselines.h"

namespace tadell {

const SupervisedMethodRegistry& SupervisedMethods() {
  static const SupervisedMethodRegistry registry = [] {
    SupervisedMethodRegistry r("supervised method");
    using K = SupervisedMethodKind;
    r.Add("single_task", "alpha(t): the base learner on the task's own training part",
          {K::kSingleTask, "", true, true, true});
    r.Add("ella", "ELLA (Ruvolo & Eaton 2013): PG-ELLA's online basis update on these alpha, Gamma",
          {K::kLearner, "pg_ella", true, false, false});
    r.Add("tadell", "TaDeLL: ELLA with the descriptor basis D; zero-shot from descriptors",
          {K::kLearner, "tadell", true, true, false});
    r.Add("go_mtl", "GO-MTL: the batch basis of every training task",
          {K::kLearner, "go_mtl", true, false, false});
    r.Add("tademtl", "TaDeMTL: the batch coupled bases; zero-shot from descriptors",
          {K::kLearner, "tademtl", true, true, false});
    if (Methods().Contains("descriptor_ridge"))
      r.Add("descriptor_ridge", "zero-shot theta = W [phi; 1], W a ridge map from descriptors",
            {K::kLearner, "descriptor_ridge", false, true, false});
    r.Add("pooled", "zero-shot: one base fit on the union of the training tasks' data",
          {K::kPooled, "", false, true, false});
    r.Add("mean", "zero-shot: the mean of the training tasks' alpha(t)",
          {K::kMean, "", false, true, false});
    r.Add("nearest", "zero-shot: alpha(t) of the training task with the nearest descriptor",
          {K::kNearest, "", false, true, false});
    r.Add("constant",
          "zero-shot: the training rows' mean target (regression) or log-odds (classification)",
          {K::kConstant, "", false, true, false});
    return r;
  }();
  return registry;
}

namespace {

MethodModels FitLearner(const std::string& method, const std::string& name,
                        const MethodInputs& in) {
  const MethodInfo& info = Methods().Get(name);
  LearnerContext ctx;
  ctx.policy_dim = static_cast<int>(in.train_fits.front().alpha.size());
  ctx.descriptor_dim = static_cast<int>(in.train_phi.front().size());
  ctx.descriptor_constant_features = in.descriptor_constant_features;
  ctx.train_tasks = static_cast<int>(in.train_fits.size());
  ctx.theta_init = Eigen::VectorXd::Zero(ctx.policy_dim);
  ctx.seed = Rng::ForStream(in.seed, {StreamLabel(method)}).NextU64();
  std::unique_ptr<Learner> learner = info.make(ctx, *in.options);
  // Eq. P3: the learners see alpha / c (x / 1.0 and 1.0 * x are exact, so
  // c = 1 changes nothing).
  const double c = in.coupling_scale;
  for (int pos : in.stream) {
    ThrowIfInterrupted();  // a stream may be long (passes): stop within one presentation
    const auto p = static_cast<std::size_t>(pos);
    learner->Observe({pos, in.train_fits[p].alpha / c, in.train_fits[p].gamma, in.train_phi[p]});
  }
  learner->Finish();
  MethodModels out;
  if (info.learning_curve)
    for (std::size_t t = 0; t < in.train_fits.size(); ++t)
      out.train.push_back(c * learner->Policy(static_cast<int>(t)));
  if (info.zero_shot)
    for (const auto& phi : in.test_phi) {
      std::optional<ZeroShotPolicy> z = learner->ZeroShot(phi);
      TADELL_CHECK(z.has_value());
      z->theta = c * z->theta;
      out.test.push_back(z->theta);
      out.zero_shot.push_back(std::move(*z));
    }
  out.model = learner->Model();
  out.report = learner->Report();
  return out;
}

}  // namespace

MethodModels FitMethod(const std::string& method, const MethodInputs& in) {
  const SupervisedMethodInfo& info = SupervisedMethods().Get(method);
  MethodModels out;
  switch (info.kind) {
    case SupervisedMethodKind::kLearner:
      return FitLearner(method, info.learner, in);
    case SupervisedMethodKind::kSingleTask:
      for (const auto& f : in.train_fits) out.train.push_back(f.alpha);
      for (const auto& f : in.test_fits) out.test.push_back(f.alpha);
      return out;
    case SupervisedMethodKind::kPooled: {
      const Eigen::VectorXd theta = PooledModel(in.problem, in.train_parts, *in.base).alpha;
      out.test.assign(in.test_phi.size(), theta);
      return out;
    }
    case SupervisedMethodKind::kMean: {
      std::vector<Eigen::VectorXd> alphas;
      for (const auto& f : in.train_fits) alphas.push_back(f.alpha);
      out.test.assign(in.test_phi.size(), MeanModel(alphas));
      return out;
    }
    case SupervisedMethodKind::kConstant:
      out.test.assign(in.test_phi.size(), ConstantModel(in.problem, in.train_parts));
      return out;
    case SupervisedMethodKind::kNearest:
      for (const auto& phi : in.test_phi)
        out.test.push_back(
            in.train_fits[static_cast<std::size_t>(NearestDescriptor(in.train_phi, phi))].alpha);
      return out;
  }
  TADELL_CHECK_MSG(false, "unhandled supervised method kind");
  return out;
}

}  // namespace tadell
