#include "rl/simulate.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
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

enum class NumberText { kFinite, kNonFinite, kNotANumber };

// A whole field as a number: from_chars reads nan and inf too, which are
// numbers but not finite ones (the message says which).
NumberText ReadNumberText(const std::string& s, double* out) {
  const std::string t = Trim(s);
  if (t.empty()) return NumberText::kNotANumber;
  const char* begin = t.data() + (t[0] == '+' ? 1 : 0);
  auto [end, ec] = std::from_chars(begin, t.data() + t.size(), *out);
  // Out of range (1e999) reads as no number; call it what it is.
  if (ec == std::errc::result_out_of_range && end == t.data() + t.size())
    return NumberText::kNonFinite;
  if (ec != std::errc() || end != t.data() + t.size()) return NumberText::kNotANumber;
  return std::isfinite(*out) ? NumberText::kFinite : NumberText::kNonFinite;
}

// One number of option `what`, finite, or InputError naming it.
double FiniteNumberOf(const std::string& field, const std::string& what) {
  double v = 0;
  switch (ReadNumberText(field, &v)) {
    case NumberText::kFinite:
      return v;
    case NumberText::kNonFinite:
      throw InputError(what + ": '" + Trim(field) + "' is not finite");
    case NumberText::kNotANumber:
      break;
  }
  throw InputError(what + ": '" + field + "' is not a number");
}

std::vector<std::string> SplitFields(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  std::istringstream in(text);
  while (std::getline(in, cur, sep)) parts.push_back(cur);
  if (!text.empty() && text.back() == sep) parts.emplace_back();
  return parts;
}

std::string CommaJoined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

// The actions file: rows of da numbers (comma and/or whitespace separated),
// blank lines and # comments skipped, and one header line (no field a
// number) allowed before the first row. Every error names file:line.
Eigen::MatrixXd ReadActions(const std::string& file, int action_dim,
                            const std::vector<std::string>& action_names) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError("--actions " + file + ": is a directory, not a file of actions");
  const std::string content = ReadFile(file);
  std::vector<std::vector<double>> rows;
  std::istringstream in(content);
  std::string line;
  int line_no = 0;
  bool may_be_header = true;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = file + ":" + std::to_string(line_no) + ": ";
    for (std::size_t i = 0; i < line.size(); ++i) {
      const auto c = static_cast<unsigned char>(line[i]);
      if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f) {
        char hex[8];
        std::snprintf(hex, sizeof(hex), "0x%02x", c);
        throw InputError(where + "binary data (byte " + hex + " at column " +
                         std::to_string(i + 1) + "); expected text rows of " +
                         std::to_string(action_dim) + " number(s)");
      }
    }
    const std::string t = Trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::string normalized = t;
    for (char& c : normalized)
      if (c == ' ' || c == '\t') c = ',';
    std::vector<std::string> fields;
    for (const auto& field : SplitFields(normalized, ','))
      if (!Trim(field).empty()) fields.push_back(Trim(field));
    std::vector<double> row;
    std::vector<NumberText> kinds;
    for (const auto& field : fields) {
      double v = 0;
      kinds.push_back(ReadNumberText(field, &v));
      row.push_back(v);
    }
    const bool header = std::none_of(kinds.begin(), kinds.end(),
                                     [](NumberText k) { return k != NumberText::kNotANumber; });
    if (may_be_header && header) {  // e.g. "F" or "u_roll,u_pitch,u_yaw"
      may_be_header = false;
      continue;
    }
    may_be_header = false;
    for (std::size_t j = 0; j < fields.size(); ++j) {
      if (kinds[j] == NumberText::kNotANumber)
        throw InputError(where + "value " + std::to_string(j + 1) + " '" + fields[j] +
                         "' is not a number (only the first line may be a header)");
      if (kinds[j] == NumberText::kNonFinite)
        throw InputError(where + "value " + std::to_string(j + 1) + " '" + fields[j] +
                         "' is not finite");
    }
    if (static_cast<int>(row.size()) != action_dim)
      throw InputError(where + "expected " + std::to_string(action_dim) + " action value(s) (" +
                       CommaJoined(action_names) + "), got " + std::to_string(row.size()));
    rows.push_back(row);
  }
  if (rows.empty())
    throw InputError("--actions " + file + ": no action rows (expected one row of " +
                     std::to_string(action_dim) + " number(s) (" + CommaJoined(action_names) +
                     ") per step)");
  Eigen::MatrixXd actions(static_cast<Eigen::Index>(rows.size()), action_dim);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int j = 0; j < action_dim; ++j) actions(static_cast<Eigen::Index>(i), j) = rows[i][j];
  return actions;
}

Eigen::VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// A scalar option: finite and, with `non_negative`, >= 0.
void RequireFiniteOption(const std::string& option, double v, bool non_negative) {
  if (!std::isfinite(v) || (non_negative && v < 0))
    throw InputError(option + " must be a finite number" + (non_negative ? " >= 0" : "") +
                     ", got " + FormatDouble(v));
}

}  // namespace

std::vector<std::pair<std::string, double>> ParseNamedNumbers(const std::string& text,
                                                              const std::string& what) {
  std::vector<std::pair<std::string, double>> out;
  if (Trim(text).empty()) return out;
  for (const auto& part : SplitFields(text, ',')) {
    const auto eq = part.find('=');
    if (eq == std::string::npos || Trim(part.substr(0, eq)).empty())
      throw InputError(what + ": '" + part + "' is not name=number");
    const std::string name = Trim(part.substr(0, eq));
    out.emplace_back(name, FiniteNumberOf(part.substr(eq + 1), what + " " + name));
  }
  return out;
}

std::vector<double> ParseNumbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  for (const auto& part : SplitFields(text, ',')) out.push_back(FiniteNumberOf(part, what));
  return out;
}

namespace {

// The task of --task and --x0: every parameter inside the range tasks are
// drawn from, and a start state inside the failure bounds.
Task SimulateTask(const Domain& domain, const SimulateRequest& req) {
  const DomainSpec& spec = domain.spec();
  Task task;
  try {
    task.params = ParamsFromNamed(spec, ParseNamedNumbers(req.task, "--task"));
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind("--task", 0) == 0) throw;
    throw InputError("--task: " + what);  // name the option, as every other error here does
  }
  // The ranges tasks are drawn from (DomainSpec::params): outside them the
  // dynamics may not be defined (sm's m = 0 divides by zero).
  for (std::size_t i = 0; i < spec.params.size(); ++i) {
    const ParamRange& p = spec.params[i];
    if (!(task.params[i] >= p.lo && task.params[i] <= p.hi))
      throw InputError("--task: " + p.name + " = " + FormatDouble(task.params[i]) +
                       " is outside the range [" + FormatDouble(p.lo) + ", " + FormatDouble(p.hi) +
                       "] of domain '" + spec.name + "' (" + p.doc + ")");
  }
  const std::vector<double> x0 = ParseNumbers(req.x0, "--x0");
  if (static_cast<int>(x0.size()) != spec.state_dim())
    throw InputError("--x0 has " + std::to_string(x0.size()) + " values; domain '" + spec.name +
                     "' has state (" + CommaJoined(spec.state_names) + ")");
  task.x0 = ToVector(x0);
  if (domain.Failed(task.x0))
    throw InputError("--x0 is outside the bounds of domain '" + spec.name + "' (" + spec.failure +
                     ")");
  return task;
}

// The options besides the task: one policy source, finite reward and noise
// options, --steps in range.
void CheckSimulateOptions(const SimulateRequest& req) {
  if (req.theta.empty() == req.actions_file.empty())
    throw InputError("give exactly one of --theta and --actions");
  RequireFiniteOption("--sigma", req.sigma, /*non_negative=*/true);
  RequireFiniteOption("--action-cost", req.action_cost, /*non_negative=*/true);
  RequireFiniteOption("--fail-reward", req.fail_reward, /*non_negative=*/false);
  if (req.steps && (*req.steps < 1 || *req.steps > kMaxSimulateSteps))
    throw InputError("--steps must be a whole number in [1, " + std::to_string(kMaxSimulateSteps) +
                     "], got " + std::to_string(*req.steps));
}

// The trajectory of the linear policy --theta (with noise --sigma), or of
// the actions of the --actions file.
Trajectory SimulateTrajectory(const Domain& domain, const Task& task, const SimulateRequest& req,
                              const RewardOptions& reward) {
  const DomainSpec& spec = domain.spec();
  if (!req.theta.empty()) {
    const std::vector<double> theta = ParseNumbers(req.theta, "--theta");
    if (static_cast<int>(theta.size()) != spec.policy_dim())
      throw InputError("--theta has " + std::to_string(theta.size()) + " values; domain '" +
                       spec.name + "' needs d = ds * da = " + std::to_string(spec.policy_dim()) +
                       " (action-major: theta[j*ds+i] = Theta(j,i))");
    const int steps = req.steps.value_or(100);
    Rng rng = Rng::ForStream(req.seed, {StreamLabel("simulate")});
    return domain.SimulatePolicy(task, task.x0, ToVector(theta), req.sigma, steps, reward, rng);
  }
  if (req.sigma != 0) throw InputError("--sigma applies to --theta policies, not to --actions");
  Eigen::MatrixXd actions = ReadActions(req.actions_file, spec.action_dim(), spec.action_names);
  if (req.steps) {
    if (*req.steps > actions.rows())
      throw InputError("--steps " + std::to_string(*req.steps) + " but " + req.actions_file +
                       " has only " + std::to_string(actions.rows()) + " action rows");
    actions.conservativeResize(*req.steps, Eigen::NoChange);
  }
  return domain.SimulateActions(task, task.x0, actions, reward);
}

// The CSV of SimulateCsv's contract (rl/simulate.h).
std::string TrajectoryCsv(const DomainSpec& spec, const Trajectory& traj) {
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

}  // namespace

std::string SimulateCsv(const SimulateRequest& req) {
  const Domain& domain = GetDomain(req.domain);
  const Task task = SimulateTask(domain, req);
  CheckSimulateOptions(req);
  RewardOptions reward{req.action_cost, req.fail_reward};
  const Trajectory traj = SimulateTrajectory(domain, task, req, reward);

  // A finite but huge --action-cost (or action) can overflow c_u ||a|| to
  // inf; the failure reward is finite and the state in bounds is too, so a
  // non-finite reward can only come from there.
  for (Eigen::Index h = 0; h < traj.rewards.size(); ++h)
    if (!std::isfinite(traj.rewards[h]))
      throw InputError("--action-cost " + FormatDouble(req.action_cost) +
                       " times the action's norm overflows at step " + std::to_string(h) +
                       ": the reward is not finite");
  return TrajectoryCsv(domain.spec(), traj);
}

}  // namespace tadell
