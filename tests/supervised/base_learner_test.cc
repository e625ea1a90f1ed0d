// The supervised base learners (docs/supervised_method.md, section 1): ridge
// against an independent QR solve, first-order optimality and Gamma = one half
// of the Hessian by finite differences of the mean loss, the logistic
// learner's convergence and its errors.
#include "supervised/base_learner.h"

#include <cmath>
#include <cstdint>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/check.h"
#include "core/rng.h"

namespace tadell::base_learner_test {
namespace {

// Qualified: a unity build may put another test's tadell::(anonymous)::Problem
// into this translation unit.
using ::tadell::Problem;

// n samples of d N(0, 1) features plus the constant feature; regression
// targets x theta* + N(0, 0.1^2), or labels drawn from sigmoid(x theta*).
struct Data {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
};
Data MakeData(Problem problem, int n, int d, std::uint64_t seed) {
  Rng rng(seed);
  Data data{Eigen::MatrixXd::Ones(n, d + 1), Eigen::VectorXd(n)};
  Eigen::VectorXd theta(d + 1);
  for (int j = 0; j <= d; ++j) theta[j] = rng.Normal();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < d; ++j) data.x(i, j) = rng.Normal();
  const Eigen::VectorXd f = data.x * theta;
  for (int i = 0; i < n; ++i) {
    data.y[i] = problem == Problem::kRegression ? f[i] + 0.1 * rng.Normal()
                                                : (rng.Uniform() < Sigmoid(f[i]) ? 1.0 : 0.0);
  }
  return data;
}

BaseFit Fit(Problem problem, const Data& data, const BaseLearnerOptions& options) {
  if (problem == Problem::kRegression)
    return FitRidge(data.x, data.y, options.beta, options.penalize_intercept);
  return FitLogistic(data.x, data.y, options.c, options);
}

// Central differences of MeanLoss at theta: the gradient (step h) and the
// Hessian (step h per coordinate, four evaluations per entry).
Eigen::VectorXd NumericGradient(Problem problem, const Data& data, const Eigen::VectorXd& theta,
                                const BaseLearnerOptions& options, double h) {
  Eigen::VectorXd g(theta.size());
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    Eigen::VectorXd plus = theta, minus = theta;
    plus[i] += h;
    minus[i] -= h;
    g[i] = (MeanLoss(problem, data.x, data.y, plus, options) -
            MeanLoss(problem, data.x, data.y, minus, options)) /
           (2.0 * h);
  }
  return g;
}
Eigen::MatrixXd NumericHessian(Problem problem, const Data& data, const Eigen::VectorXd& theta,
                               const BaseLearnerOptions& options, double h) {
  const Eigen::Index p = theta.size();
  Eigen::MatrixXd hess(p, p);
  auto f = [&](Eigen::Index i, double si, Eigen::Index j, double sj) {
    Eigen::VectorXd t = theta;
    t[i] += si * h;
    t[j] += sj * h;
    return MeanLoss(problem, data.x, data.y, t, options);
  };
  for (Eigen::Index i = 0; i < p; ++i)
    for (Eigen::Index j = 0; j < p; ++j)
      hess(i, j) =
          (f(i, 1, j, 1) - f(i, 1, j, -1) - f(i, -1, j, 1) + f(i, -1, j, -1)) / (4 * h * h);
  return hess;
}

// A visitor that checks each default against its declared range.
struct RangeChecker {
  template <class T>
  void operator()(const char* key, T& value, const char*, config::Range range) {
    EXPECT_TRUE(range.Contains(static_cast<double>(value))) << key << " = " << value;
  }
  void operator()(const char*, bool&, const char*) {}  // a flag has no range
};

TEST(BaseLearnerOptions, DefaultsAreInTheirRanges) {
  BaseLearnerOptions options;
  RangeChecker checker;
  options.Visit(checker);
}

TEST(Ridge, MatchesQrOfTheAugmentedLeastSquaresSystem) {
  const Data data = MakeData(Problem::kRegression, 30, 4, 1);
  const double beta = 0.05, n = 30.0;
  for (bool penalize_intercept : {false, true}) {
    // argmin ||[X/sqrt(n); sqrt(beta) P] theta - [y/sqrt(n); 0]||^2 is Eq. S1's
    // minimiser (P = I, or I with a 0 at the intercept).
    Eigen::MatrixXd p = Eigen::MatrixXd::Identity(5, 5);
    if (!penalize_intercept) p(4, 4) = 0.0;
    Eigen::MatrixXd a(30 + 5, 5);
    a << data.x / std::sqrt(n), std::sqrt(beta) * p;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(35);
    b.head(30) = data.y / std::sqrt(n);
    const Eigen::VectorXd expected = a.householderQr().solve(b);
    const BaseFit fit = FitRidge(data.x, data.y, beta, penalize_intercept);
    EXPECT_LE((fit.alpha - expected).norm(), 1e-12 * expected.norm()) << penalize_intercept;
    EXPECT_EQ(fit.iterations, 0);
    EXPECT_LE((fit.gamma - (data.x.transpose() * data.x / n + beta * p)).norm(), 1e-14 * n);
  }
}

TEST(Ridge, AnUnpenalisedInterceptIsTheMeanOfAnInterceptOnlyFit) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Ones(4, 1);
  const Eigen::Vector4d y(1, 2, 4, 9);
  EXPECT_NEAR(FitRidge(x, y, 0.5, false).alpha(0), 4.0, 1e-15);
  EXPECT_NEAR(FitRidge(x, y, 0.5, true).alpha(0), 4.0 / 1.5, 1e-15);  // shrunk by 1 / (1 + beta)
}

// A column constant within the task (an indicator that one school's students
// all share) is collinear with the intercept there: with the intercept
// unpenalised its weight is 0, so it cannot carry the task's level into
// another task where the column varies; penalising every entry splits the
// level between the two.
TEST(BaseLearner, AColumnConstantWithinTheTaskGetsNoWeightWithAnUnpenalisedIntercept) {
  for (Problem problem : {Problem::kRegression, Problem::kClassification}) {
    Data data = MakeData(problem, 40, 3, 7);
    data.x.col(1).setConstant(2.5);
    if (problem == Problem::kRegression) data.y.array() += 20.0;  // a high level
    BaseLearnerOptions options;
    options.beta = 0.1;
    options.c = 0.5;
    const BaseFit fit = Fit(problem, data, options);
    EXPECT_LE(std::abs(fit.alpha(1)), 1e-9 * fit.alpha.norm()) << fit.alpha.transpose();
    options.penalize_intercept = true;
    const BaseFit shared = Fit(problem, data, options);
    EXPECT_GT(std::abs(shared.alpha(1)), 1e-3 * shared.alpha.norm()) << shared.alpha.transpose();
  }
}

TEST(Ridge, WithFewerSamplesThanFeaturesTheFitLiesInTheRowSpace) {
  // n = 3 < p = 7: still well posed, and alpha = X'w for some w (the ridge
  // solution has no component in X's null space).
  // (Every entry penalised: with the intercept free it is the row space of
  // the centred features plus the intercept.)
  const Data data = MakeData(Problem::kRegression, 3, 6, 2);
  const BaseFit fit = FitRidge(data.x, data.y, 1e-3, true);
  const Eigen::VectorXd w = data.x.transpose().colPivHouseholderQr().solve(fit.alpha);
  EXPECT_LE((data.x.transpose() * w - fit.alpha).norm(), 1e-9 * fit.alpha.norm());
  EXPECT_TRUE(fit.alpha.allFinite());
}

TEST(BaseLearner, GradientOfTheMeanLossVanishesAtAlpha) {
  BaseLearnerOptions options;
  options.beta = 0.1;  // large enough that leaving the penalty out would show
  options.c = 0.5;
  for (Problem problem : {Problem::kRegression, Problem::kClassification}) {
    const Data data = MakeData(problem, 50, 3, 3);
    const BaseFit fit = Fit(problem, data, options);
    const Eigen::VectorXd g = NumericGradient(problem, data, fit.alpha, options, 1e-5);
    EXPECT_LE(g.lpNorm<Eigen::Infinity>(), 1e-8) << ToString(problem) << ": " << g.transpose();
    // A point off the optimum has a gradient the check sees.
    Eigen::VectorXd off = fit.alpha;
    off[0] += 0.01;
    EXPECT_GT(NumericGradient(problem, data, off, options, 1e-5).norm(), 1e-4);
  }
}

TEST(BaseLearner, TwiceGammaIsTheHessianOfTheMeanLoss) {
  BaseLearnerOptions options;
  options.beta = 0.1;
  options.c = 0.5;
  for (Problem problem : {Problem::kRegression, Problem::kClassification}) {
    const Data data = MakeData(problem, 40, 3, 4);
    const BaseFit fit = Fit(problem, data, options);
    const Eigen::MatrixXd hess = NumericHessian(problem, data, fit.alpha, options, 1e-4);
    const double scale = fit.gamma.cwiseAbs().maxCoeff();
    EXPECT_LE((2.0 * fit.gamma - hess).cwiseAbs().maxCoeff(), 1e-6 * 2.0 * scale)
        << ToString(problem) << "\n2 Gamma =\n"
        << 2.0 * fit.gamma << "\nfinite differences =\n"
        << hess;
    EXPECT_LE((fit.gamma - fit.gamma.transpose()).norm(), 1e-14 * scale);
  }
}

TEST(BaseLearner, MeanLossOnHandExamples) {
  BaseLearnerOptions options;
  options.beta = 0.25;
  Eigen::MatrixXd x(2, 2);
  x << 1, 1, 2, 1;
  const Eigen::Vector2d theta(1, 0);
  // Residuals 0 and 1: 1/2 + 0.25 * 1.
  EXPECT_DOUBLE_EQ(MeanLoss(Problem::kRegression, x, Eigen::Vector2d(1, 3), theta, options), 0.75);
  // theta = 0: every sample costs log 2 and the penalty is 0.
  EXPECT_DOUBLE_EQ(MeanLoss(Problem::kClassification, x, Eigen::Vector2d(0, 1),
                            Eigen::Vector2d::Zero(), options),
                   std::log(2.0));
  // Margins 1 and 2, labels 1 and 0: (log(1 + e^-1) + log(1 + e^2)) / 2 + 1 / (2 C n).
  options.c = 2.0;
  EXPECT_NEAR(MeanLoss(Problem::kClassification, x, Eigen::Vector2d(1, 0), theta, options),
              (std::log1p(std::exp(-1.0)) + std::log1p(std::exp(2.0))) / 2 + 1.0 / 8.0, 1e-15);
}

TEST(BaseLearner, FitBaseDispatchesWithTheOptionsWeights) {
  BaseLearnerOptions options;
  options.beta = 0.2;
  options.c = 3.0;
  for (Problem problem : {Problem::kRegression, Problem::kClassification}) {
    const Data data = MakeData(problem, 25, 2, 5);
    SupervisedTask task{0, "t", data.x, data.y, Eigen::VectorXd()};
    const BaseFit a = FitBase(problem, task, options);
    const BaseFit b = Fit(problem, data, options);
    EXPECT_EQ(a.alpha, b.alpha) << ToString(problem);
    EXPECT_EQ(a.gamma, b.gamma) << ToString(problem);
  }
}

TEST(Logistic, SeparableDataConvergesThanksToThePenalty) {
  // Labels 1[x_0 > 0]: separable, so without the penalty alpha would diverge.
  Data data = MakeData(Problem::kClassification, 60, 2, 6);
  for (Eigen::Index i = 0; i < data.y.size(); ++i) data.y[i] = data.x(i, 0) > 0 ? 1.0 : 0.0;
  BaseLearnerOptions options;
  double previous_norm = 0.0;
  for (double c : {1.0, 100.0, 1e4}) {
    const BaseFit fit = FitLogistic(data.x, data.y, c, options);
    EXPECT_TRUE(fit.alpha.allFinite()) << c;
    // Newton's method converges quadratically: few steps even here (measured 6 to 13).
    EXPECT_LE(fit.iterations, 30) << c;
    EXPECT_GT(fit.alpha[0], 0.0) << c;
    // A weaker penalty lets alpha grow (towards the unpenalised divergence).
    EXPECT_GT(fit.alpha.norm(), previous_norm) << c;
    previous_norm = fit.alpha.norm();
    options.c = c;
    EXPECT_LE(NumericGradient(Problem::kClassification, data, fit.alpha, options, 1e-6).norm(),
              1e-7)
        << c;
  }
}

TEST(Logistic, TooFewIterationsThrowAnErrorThatSaysWhatToChange) {
  const Data data = MakeData(Problem::kClassification, 40, 3, 7);
  BaseLearnerOptions options;
  options.max_iterations = 1;
  SupervisedTask task{0, "school 7", data.x, data.y, Eigen::VectorXd()};
  try {
    FitBase(Problem::kClassification, task, options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("task 'school 7': ", 0), 0u) << what;
    for (const char* part : {"did not converge in 1 Newton iterations", "gradient norm",
                             "base.max_iterations", "base.c"})
      EXPECT_NE(what.find(part), std::string::npos) << part << " in: " << what;
  }
  options.max_iterations = 100;
  EXPECT_NO_THROW(FitBase(Problem::kClassification, task, options));
}

TEST(Logistic, RejectsLabelsOtherThanZeroAndOne) {
  Data data = MakeData(Problem::kClassification, 10, 1, 8);
  data.y[3] = -1.0;
  EXPECT_THROW(FitLogistic(data.x, data.y, 1.0, BaseLearnerOptions{}), InputError);
}

TEST(Logistic, SigmoidAndLog1pExpAreStableAtExtremeArguments) {
  EXPECT_EQ(Sigmoid(1000.0), 1.0);
  EXPECT_EQ(Sigmoid(-1000.0), 0.0);
  EXPECT_DOUBLE_EQ(Sigmoid(-30.0), std::exp(-30.0) / (1.0 + std::exp(-30.0)));
  EXPECT_EQ(Log1pExp(1000.0), 1000.0);
  EXPECT_EQ(Log1pExp(-1000.0), 0.0);
  EXPECT_DOUBLE_EQ(Log1pExp(-40.0), std::exp(-40.0));  // where log(1 + e^z) rounds to 0
  for (double z : {-5.0, -0.5, 0.0, 0.5, 5.0}) {
    EXPECT_NEAR(Log1pExp(z), std::log(1.0 + std::exp(z)), 1e-15) << z;
    EXPECT_NEAR(Sigmoid(z) + Sigmoid(-z), 1.0, 1e-15) << z;
  }
}

TEST(BaseLearner, PredictIsTheLinearModelOrItsSigmoid) {
  Eigen::MatrixXd x(2, 2);
  x << 1, 1, -2, 1;
  const Eigen::Vector2d theta(0.5, 0.25);
  EXPECT_EQ(Predict(Problem::kRegression, x, theta), Eigen::Vector2d(0.75, -0.75));
  const Eigen::VectorXd p = Predict(Problem::kClassification, x, theta);
  EXPECT_DOUBLE_EQ(p[0], 1.0 / (1.0 + std::exp(-0.75)));
  EXPECT_DOUBLE_EQ(p[1], 1.0 / (1.0 + std::exp(0.75)));
}

}  // namespace
}  // namespace tadell::base_learner_test
