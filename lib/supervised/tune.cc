// `tadell tune` and the sweep numbers of the supervised family
// (docs/tuning.md, "Supervised runs").
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "core/check.h"
#include "core/format.h"
#include "runs/tune.h"
#include "supervised/family.h"
#include "supervised/methods.h"
#include "supervised/summary.h"

namespace tadell {

using json = nlohmann::json;

namespace {

constexpr double kNoNumber = std::numeric_limits<double>::quiet_NaN();

double AsNumber(const json& j) { return j.is_number() ? j.get<double>() : kNoNumber; }

const json* FindPath(const json& j, const std::vector<std::string>& path) {
  const json* cur = &j;
  for (const auto& key : path) {
    if (!cur->is_object() || !cur->contains(key)) return nullptr;
    cur = &(*cur)[key];
  }
  return cur;
}

template <class T>
bool HasRepeats(const std::vector<T>& v) {
  return std::set<T>(v.begin(), v.end()).size() != v.size();
}

void CheckTuneOptions(const SupervisedTuneOptions& t) {
  for (double v : t.k)
    if (v != std::floor(v) || v > 1e9)
      throw InputError("'tune.k' entries must be whole numbers, got " + FormatDouble(v));
  if (HasRepeats(t.k) || HasRepeats(t.mu) || HasRepeats(t.lambda) || HasRepeats(t.beta) ||
      HasRepeats(t.c) || HasRepeats(t.rho_scale))
    throw InputError("'tune.k', 'tune.mu', 'tune.lambda', 'tune.beta', 'tune.c' and "
                     "'tune.rho_scale' must not repeat a value");
  if (t.methods.empty() || HasRepeats(t.methods))
    throw InputError("'tune.methods' must name at least one method, each once");
}

}  // namespace

SweepPlan SupervisedTunePlan(const std::string& config_file, const std::vector<std::string>& args,
                             const std::string& grid_file) {
  const SweepPlan user = PlanFromArguments(args, grid_file);
  const SupervisedConfig config = LoadSupervisedConfig(config_file, user.fixed);
  CheckTuneOptions(config.tune);
  for (const SweepAxis& a : user.axes)
    for (const std::string& k : a.keys)
      if (TuneSetsKey(k))
        throw InputError("'" + k + "' cannot be swept by tadell tune, which sets it itself (" +
                         "docs/tuning.md); the grid of k, mu, lambda is tune.k, tune.mu, "
                         "tune.lambda");
  std::vector<std::string> fixed = user.fixed;
  fixed.push_back("tuning=true");
  fixed.push_back("experiments=[learning, zero_shot]");
  if (config.tune.trials > 0) fixed.push_back("trials=" + std::to_string(config.tune.trials));
  std::vector<SweepAxis> axes;
  auto add = [&](const char* name, const std::vector<double>& values, bool whole) {
    if (values.empty()) return;
    SweepAxis a;
    a.name = name;
    for (const std::string& m : config.tune.methods) a.keys.push_back(m + "." + name);
    for (double v : values)
      a.values.push_back(whole ? std::to_string(static_cast<int>(v)) : FormatDouble(v));
    axes.push_back(std::move(a));
  };
  add("k", config.tune.k, true);
  add("mu", config.tune.mu, false);
  add("lambda", config.tune.lambda, false);
  if (!config.tune.rho_scale.empty()) {
    SweepAxis a;
    a.name = "rho_scale";
    for (const std::string& m : config.tune.methods)
      if (m == "tadell" || m == "tademtl") a.keys.push_back(m + ".rho_scale");
    if (a.keys.empty())
      throw InputError("'tune.rho_scale' needs tadell or tademtl among 'tune.methods'");
    for (double v : config.tune.rho_scale) a.values.push_back(FormatDouble(v));
    axes.push_back(std::move(a));
  }
  auto add_base = [&](const char* name, const std::vector<double>& values) {
    if (values.empty()) return;
    SweepAxis a;
    a.name = std::string("base.") + name;
    a.keys = {a.name};
    for (double v : values) a.values.push_back(FormatDouble(v));
    axes.push_back(std::move(a));
  };
  add_base("beta", config.tune.beta);
  add_base("c", config.tune.c);
  for (const auto& a : user.axes) axes.push_back(a);
  return MakeSweepPlan(fixed, axes, /*keep_single_axes=*/true);
}

TuneScore SupervisedScore(const json& summary, const SupervisedConfig& config) {
  TuneScore s;
  for (const std::string& m : config.methods)
    if (SupervisedMethods().Get(m).learning)
      s.parts.emplace_back(
          m + "_learning", AsNumber(SummaryEntry(summary, {"phases", "learning", m, "auc", "mean"})));
  for (const std::string& m : config.methods) {
    const SupervisedMethodInfo& info = SupervisedMethods().Get(m);
    if (info.zero_shot && !info.reference)
      s.parts.emplace_back(m + "_zero_shot",
                           AsNumber(SummaryEntry(summary, {"zero_shot", m, "reward", "mean"})));
  }
  TADELL_CHECK(!s.parts.empty());
  double sum = 0.0;
  for (const auto& part : s.parts) sum += part.second;
  s.score = sum / static_cast<double>(s.parts.size());
  return s;
}

TuneScore SupervisedRunConfig::Score(const json& summary) const {
  return SupervisedScore(summary, config_);
}

std::vector<std::pair<std::string, double>> SupervisedRunConfig::HeadlineNumbers(
    const json& summary) const {
  std::vector<std::pair<std::string, double>> out;
  for (const std::string& m : config_.methods) {
    const SupervisedMethodInfo& info = SupervisedMethods().Get(m);
    if (info.learning)
      if (const json* v = FindPath(summary, {"phases", "learning", m, "auc", "mean"}))
        out.emplace_back(m + "_learning", AsNumber(*v));
    if (info.zero_shot)
      if (const json* v = FindPath(summary, {"zero_shot", m, "reward", "mean"}))
        out.emplace_back(m + "_zero_shot", AsNumber(*v));
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> SupervisedRunConfig::TuneColumns(
    const SweepPlan& plan, const SweepPoint& point) const {
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    out.emplace_back(plan.axes[a].name, point.values[a]);
  return out;
}

}  // namespace tadell
