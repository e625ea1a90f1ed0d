#include "experiment/simulate.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "core/check.h"
#include "core/files.h"
#include "core/format.h"
#include "core/rng.h"
#include "domains/domain.h"

namespace tadell {

namespace {

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool ToDouble(const std::string& s, double* out) {
  const std::string t = Trim(s);
  if (t.empty()) return false;
  const char* begin = t.data() + (t[0] == '+' ? 1 : 0);
  auto [end, ec] = std::from_chars(begin, t.data() + t.size(), *out);
  return ec == std::errc() && end == t.data() + t.size() && std::isfinite(*out);
}

std::vector<std::string> SplitFields(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(text);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

Eigen::MatrixXd ReadActions(const std::string& file, int action_dim) {
  const std::string content = ReadFile(file);
  std::vector<std::vector<double>> rows;
  std::istringstream in(content);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::string normalized = t;
    for (char& c : normalized)
      if (c == ' ' || c == '\t') c = ',';
    std::vector<double> row;
    bool numeric = true;
    for (const auto& field : SplitFields(normalized, ',')) {
      if (Trim(field).empty()) continue;
      double v = 0;
      if (!ToDouble(field, &v)) {
        numeric = false;
        break;
      }
      row.push_back(v);
    }
    if (!numeric) {
      if (rows.empty()) continue;  // a header line
      throw InputError(file + ":" + std::to_string(line_no) + ": not a row of numbers: '" + t +
                       "'");
    }
    if (static_cast<int>(row.size()) != action_dim)
      throw InputError(file + ":" + std::to_string(line_no) + ": expected " +
                       std::to_string(action_dim) + " action value(s), got " +
                       std::to_string(row.size()));
    rows.push_back(row);
  }
  Eigen::MatrixXd actions(static_cast<Eigen::Index>(rows.size()), action_dim);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int j = 0; j < action_dim; ++j) actions(static_cast<Eigen::Index>(i), j) = rows[i][j];
  return actions;
}

Eigen::VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

}  // namespace

std::vector<std::pair<std::string, double>> ParseNamedNumbers(const std::string& text,
                                                              const std::string& what) {
  std::vector<std::pair<std::string, double>> out;
  if (Trim(text).empty()) return out;
  for (const auto& part : SplitFields(text, ',')) {
    const auto eq = part.find('=');
    double v = 0;
    if (eq == std::string::npos || Trim(part.substr(0, eq)).empty() ||
        !ToDouble(part.substr(eq + 1), &v))
      throw InputError(what + ": '" + part + "' is not name=number");
    out.emplace_back(Trim(part.substr(0, eq)), v);
  }
  return out;
}

std::vector<double> ParseNumbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  for (const auto& part : SplitFields(text, ',')) {
    double v = 0;
    if (!ToDouble(part, &v)) throw InputError(what + ": '" + part + "' is not a number");
    out.push_back(v);
  }
  return out;
}

std::string SimulateCsv(const SimulateRequest& req) {
  const Domain& domain = GetDomain(req.domain);
  const DomainSpec& spec = domain.spec();
  Task task;
  task.params = ParamsFromNamed(spec, ParseNamedNumbers(req.task, "--task"));
  const std::vector<double> x0 = ParseNumbers(req.x0, "--x0");
  if (static_cast<int>(x0.size()) != spec.state_dim())
    throw InputError("--x0 has " + std::to_string(x0.size()) + " values; domain '" + spec.name +
                     "' has state (" +
                     [&] {
                       std::string s;
                       for (const auto& n : spec.state_names) s += (s.empty() ? "" : ",") + n;
                       return s;
                     }() +
                     ")");
  task.x0 = ToVector(x0);
  if (domain.Failed(task.x0))
    throw InputError("--x0 is outside the bounds of domain '" + spec.name + "' (" + spec.failure +
                     ")");
  if (req.theta.empty() == req.actions_file.empty())
    throw InputError("give exactly one of --theta and --actions");
  if (req.sigma < 0) throw InputError("--sigma must be >= 0");
  RewardOptions reward{req.action_cost, req.fail_reward};

  Trajectory traj;
  if (!req.theta.empty()) {
    const std::vector<double> theta = ParseNumbers(req.theta, "--theta");
    if (static_cast<int>(theta.size()) != spec.policy_dim())
      throw InputError("--theta has " + std::to_string(theta.size()) + " values; domain '" +
                       spec.name + "' needs d = ds * da = " + std::to_string(spec.policy_dim()) +
                       " (action-major: theta[j*ds+i] = Theta(j,i))");
    const int steps = req.steps < 0 ? 100 : req.steps;
    Rng rng = Rng::ForStream(req.seed, {StreamLabel("simulate")});
    traj = domain.SimulatePolicy(task, task.x0, ToVector(theta), req.sigma, steps, reward, rng);
  } else {
    if (req.sigma != 0) throw InputError("--sigma applies to --theta policies, not to --actions");
    Eigen::MatrixXd actions = ReadActions(req.actions_file, spec.action_dim());
    if (req.steps >= 0) {
      if (req.steps > actions.rows())
        throw InputError("--steps " + std::to_string(req.steps) + " but " + req.actions_file +
                         " has only " + std::to_string(actions.rows()) + " action rows");
      actions.conservativeResize(req.steps, Eigen::NoChange);
    }
    traj = domain.SimulateActions(task, task.x0, actions, reward);
  }

  std::string out = "t";
  for (const auto& n : spec.state_names) out += "," + n;
  for (const auto& n : spec.action_names) out += "," + n;
  out += ",reward\n";
  for (Eigen::Index h = 0; h < traj.rewards.size(); ++h) {
    AppendDouble(out, static_cast<double>(h) * spec.dt);
    for (Eigen::Index i = 0; i < traj.states.cols(); ++i) {
      out += ",";
      AppendDouble(out, traj.states(h, i));
    }
    for (Eigen::Index j = 0; j < traj.actions.cols(); ++j) {
      out += ",";
      AppendDouble(out, traj.actions(h, j));
    }
    out += ",";
    AppendDouble(out, traj.rewards[h]);
    out += "\n";
  }
  return out;
}

}  // namespace tadell
