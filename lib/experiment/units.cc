#include "experiment/units.h"

#include <cmath>
#include <limits>

#include "core/check.h"
#include "core/files.h"
#include "experiment/results.h"

namespace tadell {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// Doubles: JSON numbers (nlohmann writes a text that reads back exactly),
// non-finite values as strings.
json D(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double FromD(const json& j) {
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    throw std::runtime_error("bad number '" + s + "' in a unit file");
  }
  return j.get<double>();
}

json Vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(D(v[i]));
  return a;
}

json Vec(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(D(x));
  return a;
}

Eigen::VectorXd ToVector(const json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) v[static_cast<Eigen::Index>(i)] = FromD(j[i]);
  return v;
}

std::vector<double> ToStdVector(const json& j) {
  std::vector<double> v;
  v.reserve(j.size());
  for (const auto& x : j) v.push_back(FromD(x));
  return v;
}

json Mat(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) rows.push_back(Vec(Eigen::VectorXd(m.row(r).transpose())));
  return {{"rows", m.rows()}, {"cols", m.cols()}, {"data", rows}};
}

Eigen::MatrixXd ToMatrix(const json& j) {
  Eigen::MatrixXd m(j.at("rows").get<Eigen::Index>(), j.at("cols").get<Eigen::Index>());
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      m(r, c) = FromD(j.at("data")[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]);
  return m;
}

json Tasks(const std::vector<Task>& tasks) {
  json a = json::array();
  for (const Task& t : tasks) a.push_back({{"params", Vec(t.params)}, {"x0", Vec(t.x0)}});
  return a;
}

std::vector<Task> ToTasks(const json& j) {
  std::vector<Task> out;
  for (const auto& t : j) out.push_back({ToStdVector(t.at("params")), ToVector(t.at("x0"))});
  return out;
}

}  // namespace

std::string ConfigHash(const ExperimentConfig& config) {
  const std::string yaml = ResolvedYaml(config);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : yaml) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

json TrialResultToJson(const TrialResult& r) {
  json j;
  j["trial"] = r.trial;
  j["tasks"] = {{"train", Tasks(r.tasks.train)}, {"tune", Tasks(r.tasks.tune)}, {"test", Tasks(r.tasks.test)}};
  json stream = json::array();
  for (const Presentation& p : r.stream)
    stream.push_back({{"task", p.task}, {"visit", p.visit}, {"alpha", Vec(p.alpha)},
                      {"gamma", Mat(p.gamma)}, {"reward_first", D(p.reward_first)},
                      {"reward_last", D(p.reward_last)}});
  j["stream"] = stream;
  json curves = json::array();
  for (const TrialCurves& c : r.curves) {
    json values = json::array();
    for (const auto& task : c.values) values.push_back(Vec(task));
    curves.push_back({{"phase", c.phase}, {"method", c.method}, {"values", values}});
  }
  j["curves"] = curves;
  json zs = json::array();
  for (const ZeroShotRow& z : r.zero_shot)
    zs.push_back({{"task", z.task}, {"method", z.method}, {"reward", D(z.reward)}, {"jumpstart", D(z.jumpstart)}});
  j["zero_shot"] = zs;
  json rt = json::array();
  for (const RuntimeRow& x : r.runtime)
    rt.push_back({{"method", x.method}, {"n_tasks", x.n_tasks}, {"seconds_total", D(x.seconds_total)},
                  {"seconds_per_task", D(x.seconds_per_task)}});
  j["runtime"] = rt;
  json st = json::array();
  for (const StudyRow& s : r.studies)
    st.push_back({{"study", s.study}, {"variant", s.variant}, {"method", s.method}, {"task", s.task},
                  {"reward", D(s.reward)}, {"jumpstart", D(s.jumpstart)}});
  j["studies"] = st;
  json po = json::array();
  for (const PolicyRow& p : r.policies)
    po.push_back({{"split", p.split}, {"task", p.task}, {"method", p.method}, {"theta", Vec(p.theta)}});
  j["policies"] = po;
  j["coherence"] = r.coherence;
  json models = json::array();
  for (const auto& [file, model] : r.models) models.push_back({{"file", file}, {"model", model}});
  j["models"] = models;
  j["timings"] = r.timings;
  return j;
}

TrialResult TrialResultFromJson(const json& j) {
  TrialResult r;
  r.trial = j.at("trial").get<int>();
  r.tasks.train = ToTasks(j.at("tasks").at("train"));
  r.tasks.tune = ToTasks(j.at("tasks").at("tune"));
  r.tasks.test = ToTasks(j.at("tasks").at("test"));
  for (const auto& p : j.at("stream"))
    r.stream.push_back({p.at("task").get<int>(), p.at("visit").get<int>(), ToVector(p.at("alpha")),
                        ToMatrix(p.at("gamma")), FromD(p.at("reward_first")), FromD(p.at("reward_last"))});
  for (const auto& c : j.at("curves")) {
    TrialCurves tc{c.at("phase").get<std::string>(), c.at("method").get<std::string>(), {}};
    for (const auto& task : c.at("values")) tc.values.push_back(ToStdVector(task));
    r.curves.push_back(std::move(tc));
  }
  for (const auto& z : j.at("zero_shot"))
    r.zero_shot.push_back({r.trial, z.at("task").get<int>(), z.at("method").get<std::string>(),
                           FromD(z.at("reward")), FromD(z.at("jumpstart"))});
  for (const auto& x : j.at("runtime"))
    r.runtime.push_back({x.at("method").get<std::string>(), x.at("n_tasks").get<int>(), r.trial,
                         FromD(x.at("seconds_total")), FromD(x.at("seconds_per_task"))});
  for (const auto& s : j.at("studies"))
    r.studies.push_back({s.at("study").get<std::string>(), s.at("variant").get<std::string>(),
                         s.at("method").get<std::string>(), r.trial, s.at("task").get<int>(),
                         FromD(s.at("reward")), FromD(s.at("jumpstart"))});
  for (const auto& p : j.at("policies"))
    r.policies.push_back({r.trial, p.at("split").get<std::string>(), p.at("task").get<int>(),
                          p.at("method").get<std::string>(), ToStdVector(p.at("theta"))});
  r.coherence = j.at("coherence");
  for (const auto& m : j.at("models")) r.models.emplace_back(m.at("file").get<std::string>(), m.at("model"));
  r.timings = j.at("timings");
  return r;
}

fs::path UnitPath(const fs::path& dir, int unit) {
  return dir / "units" / ("trial" + std::to_string(unit) + ".json");
}

void WriteUnit(const fs::path& dir, const TrialResult& result, const std::string& config_hash) {
  fs::create_directories(dir / "units");
  const json j = {{"format", kUnitFormat}, {"config_hash", config_hash}, {"unit", result.trial},
                  {"result", TrialResultToJson(result)}};
  // dump(-1): compact; nlohmann writes each double as a text that reads back exactly.
  WriteFileAtomic(UnitPath(dir, result.trial), j.dump() + "\n");
}

std::optional<TrialResult> ReadUnit(const fs::path& dir, int unit, const std::string& config_hash,
                                    std::string* mismatch) {
  const fs::path path = UnitPath(dir, unit);
  std::error_code ec;
  if (!fs::exists(path, ec)) return std::nullopt;
  json j;
  try {
    j = json::parse(ReadFile(path));
  } catch (const json::exception& e) {
    // Cannot happen for files this program wrote (they are renamed into
    // place complete); someone else's file is reported, never reused.
    if (mismatch) *mismatch = path.string() + " is not a unit file: " + e.what();
    return std::nullopt;
  }
  if (j.value("format", 0) != kUnitFormat || j.value("config_hash", "") != config_hash ||
      j.value("unit", -1) != unit) {
    if (mismatch)
      *mismatch = path.string() + " belongs to another config (hash " + j.value("config_hash", "?") +
                  ", this run " + config_hash + ")";
    return std::nullopt;
  }
  return TrialResultFromJson(j.at("result"));
}

}  // namespace tadell
