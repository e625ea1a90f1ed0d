#include "rl/tune.h"

#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "config/loader.h"
#include "core/check.h"
#include "core/format.h"
#include "runs/tune.h"
#include "learners/learner.h"

namespace tadell {

DictionaryOptions* TunedOptions(MethodOptions& options, const std::string& method) {
  if (!Methods().Contains(method)) return nullptr;
  const MethodInfo& info = Methods().Get(method);
  return info.tunable() ? info.tuned_options(options) : nullptr;
}

const DictionaryOptions* TunedOptions(const MethodOptions& options, const std::string& method) {
  return TunedOptions(const_cast<MethodOptions&>(options), method);
}

namespace {

template <class T>
bool HasRepeats(const std::vector<T>& v) {
  return std::set<T>(v.begin(), v.end()).size() != v.size();
}

constexpr double kNoNumber = std::numeric_limits<double>::quiet_NaN();

}  // namespace

bool TuneOptions::IsValid(std::string* error) const {
  auto fail = [error](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  for (double v : k)
    if (v != std::floor(v) || v > std::numeric_limits<int>::max())
      return fail("'tune.k' entries must be whole numbers, got " + FormatDouble(v));
  if (HasRepeats(k)) return fail("'tune.k' repeats a value");
  if (HasRepeats(mu)) return fail("'tune.mu' repeats a value");
  if (HasRepeats(lambda)) return fail("'tune.lambda' repeats a value");
  if (methods.empty()) return fail("'tune.methods' must name at least one method");
  if (HasRepeats(methods)) return fail("'tune.methods' repeats a method");
  return true;
}

SweepPlan TunePlan(const std::string& config_file, const std::vector<std::string>& args,
                   const std::string& grid_file) {
  const SweepPlan user = PlanFromArguments(args, grid_file);
  const ExperimentConfig config = LoadExperimentConfig(config_file, user.fixed);
  const TuneOptions& tune = config.tune;
  std::string error;
  if (!tune.IsValid(&error)) throw InputError(error);
  if (config.tasks.tune < 2)
    throw InputError("'tadell tune' needs at least 2 tuning tasks ('tasks.tune'), got " +
                     std::to_string(config.tasks.tune));
  for (const SweepAxis& a : user.axes)
    for (const std::string& k : a.keys)
      if (TuneSetsKey(k))
        throw InputError("'" + k + "' cannot be swept by tadell tune, which sets it itself (" +
                         "docs/tuning.md); the grid of k, mu, lambda is tune.k, tune.mu, "
                         "tune.lambda");
  const bool pg = tune.score == TuneScoreKind::kPg;
  if (pg && !(tune.k.empty() && tune.mu.empty() && tune.lambda.empty()))
    throw InputError(
        "tune.score pg scores single-task PG, which has no k, mu, lambda: set 'tune.k=[]' "
        "'tune.mu=[]' 'tune.lambda=[]' and sweep the base learner's keys (e.g. "
        "pg.sigma=0.1,0.5)");
  // docs/method.md, section 6.9: on the tuning tasks only (EffectiveConfig splits them).
  std::vector<std::string> fixed = user.fixed;
  fixed.push_back("tuning=true");
  if (pg) {
    fixed.push_back("experiments=[learning]");
    fixed.push_back("methods=[pg]");
  } else {
    fixed.push_back("experiments=[learning, zero_shot, warm_start]");
  }
  if (tune.trials > 0) fixed.push_back("trials=" + std::to_string(tune.trials));
  std::vector<SweepAxis> axes;
  auto add = [&](const char* name, const std::vector<double>& values, bool whole) {
    if (values.empty()) return;
    SweepAxis a;
    a.name = name;
    for (const std::string& m : tune.methods) a.keys.push_back(m + "." + name);
    for (double v : values)
      a.values.push_back(whole ? std::to_string(static_cast<int>(v)) : FormatDouble(v));
    axes.push_back(std::move(a));
  };
  add("k", tune.k, true);
  add("mu", tune.mu, false);
  add("lambda", tune.lambda, false);
  for (const auto& a : user.axes) axes.push_back(a);
  // A tuned list of one value stays an axis, so that tune.csv and best.yaml
  // name it.
  SweepPlan plan = MakeSweepPlan(fixed, axes, /*keep_single_axes=*/true);
  return plan;
}

namespace {

double AsNumber(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : kNoNumber; }

// Mean over iterations 0..N of a phase's mean curve.
double CurveMean(const nlohmann::json& summary, const std::string& phase,
                 const std::string& method) {
  const nlohmann::json& curve =
      SummaryEntry(summary, {"phases", phase, method, "curve", "mean"});
  if (!curve.is_array() || curve.empty()) return kNoNumber;
  double sum = 0.0;
  for (const auto& v : curve) sum += AsNumber(v);
  return sum / static_cast<double>(curve.size());
}

}  // namespace

TuneScore ScoreSummary(const nlohmann::json& summary, const ExperimentConfig& config) {
  TuneScore s;
  if (config.tune.score == TuneScoreKind::kPg) {
    s.parts.emplace_back("pg_learning", CurveMean(summary, "learning", "pg"));
    s.score = s.parts.front().second;
    return s;
  }
  // docs/tuning.md: the learning curve of every method that has one, then
  // the zero-shot reward and the warm-start curve of every zero-shot method.
  for (const std::string& m : config.methods)
    if (Methods().Get(m).learning_curve)
      s.parts.emplace_back(m + "_learning", CurveMean(summary, "learning", m));
  for (const std::string& m : config.methods) {
    if (!Methods().Get(m).zero_shot) continue;
    s.parts.emplace_back(m + "_zero_shot",
                         AsNumber(SummaryEntry(summary, {"zero_shot", m, "reward", "mean"})));
    s.parts.emplace_back(m + "_warm_start", CurveMean(summary, "warm_start", m));
  }
  TADELL_CHECK(!s.parts.empty());
  double sum = 0.0;
  for (const auto& part : s.parts) sum += part.second;
  s.score = sum / static_cast<double>(s.parts.size());
  return s;
}

namespace {

// The value the tune methods share in `config` ("" if they differ).
template <class Get>
std::string Shared(const ExperimentConfig& config, Get get) {
  std::optional<double> shared;
  for (const std::string& m : config.tune.methods) {
    const double x = static_cast<double>(get(*TunedOptions(config.method_options, m)));
    if (shared && *shared != x) return "";
    shared = x;
  }
  return shared ? FormatDouble(*shared) : "";
}

bool IsDictionaryAxis(const SweepAxis& a) {
  return a.name == "k" || a.name == "mu" || a.name == "lambda";
}

std::vector<std::string> PointHeader(const ExperimentConfig& config, const SweepPlan& plan) {
  std::vector<std::string> h;
  if (config.tune.score == TuneScoreKind::kCombined) h = {"k", "mu", "lambda"};
  for (const auto& a : plan.axes)
    if (!IsDictionaryAxis(a) || config.tune.score != TuneScoreKind::kCombined)
      h.push_back(a.name);
  return h;
}

std::vector<std::string> PointColumns(const ExperimentConfig& config, const SweepPlan& plan,
                                      const SweepPoint& point) {
  std::vector<std::string> c;
  if (config.tune.score == TuneScoreKind::kCombined) {
    c.push_back(Shared(config, [](const DictionaryOptions& o) { return o.k; }));
    c.push_back(Shared(config, [](const DictionaryOptions& o) { return o.mu; }));
    c.push_back(Shared(config, [](const DictionaryOptions& o) { return o.lambda; }));
  }
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    if (!IsDictionaryAxis(plan.axes[a]) || config.tune.score != TuneScoreKind::kCombined)
      c.push_back(point.values[a]);
  return c;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> TuneColumns(const ExperimentConfig& config,
                                                             const SweepPlan& plan,
                                                             const SweepPoint& point) {
  const std::vector<std::string> names = PointHeader(config, plan);
  const std::vector<std::string> values = PointColumns(config, plan, point);
  TADELL_CHECK_EQ(names.size(), values.size());
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], values[i]);
  return out;
}

}  // namespace tadell
