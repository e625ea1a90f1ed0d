// `tadell simulate` (rl/simulate.h): good requests give the same
// CSV as version 0.2.1 (bytes recorded from that version), and every
// bad argument is an InputError naming its option (and, in an actions file,
// file:line and the cause), never a silently shortened or NaN trajectory.
#include "rl/simulate.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/check.h"

namespace tadell {
namespace {

namespace fs = std::filesystem;

SimulateRequest SimulateSmRequest() {
  SimulateRequest r;
  r.domain = "sm";
  r.task = "m=1,d=0.1,k=2";
  r.x0 = "1,0";
  r.theta = "-1,-0.5";
  return r;
}

// The error SimulateCsv throws for `r` (and a failure when it does not).
std::string SimulateErrorOf(const SimulateRequest& r) {
  try {
    SimulateCsv(r);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError";
  return "";
}

// A file under a scratch directory of this process, removed at exit.
class SimulateFiles {
 public:
  SimulateFiles() {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("tadell_simulate_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_);
  }
  ~SimulateFiles() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  SimulateFiles(const SimulateFiles&) = delete;
  SimulateFiles& operator=(const SimulateFiles&) = delete;
  std::string Write(const std::string& name, const std::string& content) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

TEST(Simulate, AGoodRequestGivesTheSameBytesAsBefore) {
  SimulateRequest r = SimulateSmRequest();
  r.steps = 5;
  // The README example, printed by tadell 0.2.1 before the checks were added.
  EXPECT_EQ(SimulateCsv(r),
            "t,p,v,F,reward\n"
            "0,1,0,-1,-1.1074125984325096\n"
            "0.05,0.9962578046875,-0.14950093671875,-0.921507336328125,-1.120141870446458\n"
            "0.1,0.9851726803249296,-0.2935993312472045,-0.8383730147013273,-1.1427256774791386\n"
            "0.15000000000000002,0.9670379643983203,-0.4313724240831144,-0.7513517523567632,-1."
            "1721930994465237\n"
            "0.2,0.9421913056131426,-0.5619712027326801,-0.6612057042468025,-1.2057045723027546\n");
  SimulateFiles files;
  r.theta.clear();
  r.steps.reset();
  r.actions_file = files.Write("a.csv", "# a comment\nF\n1\n\n -2 \n");
  EXPECT_EQ(SimulateCsv(r),
            "t,p,v,F,reward\n"
            "0,1,0,1,-1.09999507566735\n"
            "0.05,0.9987526015625,-0.04983364557291667,-2,-1.2219974711886004\n");
}

TEST(Simulate, StepsDefaultTo100WithThetaAndAreNeverSilentlyReplaced) {
  SimulateRequest r = SimulateSmRequest();
  const std::string csv = SimulateCsv(r);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 101) << "header + 100 steps";
  for (int steps : {-5, -1, 0, kMaxSimulateSteps + 1}) {
    r.steps = steps;
    EXPECT_EQ(SimulateErrorOf(r),
              "--steps must be a whole number in [1, 1000000], got " + std::to_string(steps));
  }
  r.steps = 1;
  const std::string one = SimulateCsv(r);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 2);
}

TEST(Simulate, EveryBadScalarOptionIsRejectedNamingIt) {
  const double nan = std::nan(""), inf = INFINITY;
  struct Case {
    std::function<void(SimulateRequest&)> set;
    std::string error;
  };
  const std::vector<Case> cases = {
      {[&](SimulateRequest& r) { r.sigma = nan; }, "--sigma must be a finite number >= 0, got nan"},
      {[&](SimulateRequest& r) { r.sigma = -1; }, "--sigma must be a finite number >= 0, got -1"},
      {[&](SimulateRequest& r) { r.sigma = inf; }, "--sigma must be a finite number >= 0, got inf"},
      {[&](SimulateRequest& r) { r.action_cost = nan; },
       "--action-cost must be a finite number >= 0, got nan"},
      {[&](SimulateRequest& r) { r.action_cost = -0.5; },
       "--action-cost must be a finite number >= 0, got -0.5"},
      {[&](SimulateRequest& r) { r.fail_reward = nan; },
       "--fail-reward must be a finite number, got nan"},
      {[&](SimulateRequest& r) { r.fail_reward = -inf; },
       "--fail-reward must be a finite number, got -inf"},
  };
  for (const Case& c : cases) {
    SimulateRequest r = SimulateSmRequest();
    c.set(r);
    EXPECT_EQ(SimulateErrorOf(r), c.error);
  }
  // A finite cost so large that c_u ||a|| overflows: refused, not an inf reward.
  SimulateRequest huge = SimulateSmRequest();
  huge.action_cost = 1e308;
  huge.theta = "-3,-0.5";  // |a_0| = 3: 3e308 overflows
  EXPECT_NE(SimulateErrorOf(huge).find("--action-cost 1e+308 times the action's norm overflows"),
            std::string::npos)
      << SimulateErrorOf(huge);
  SimulateRequest ok = SimulateSmRequest();
  ok.sigma = 0.3;
  ok.action_cost = 0;
  ok.fail_reward = 5;
  EXPECT_NO_THROW(SimulateCsv(ok));
}

TEST(Simulate, TaskParametersMustBeFiniteAndInTheirRanges) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"m=0,d=0.1,k=2", "--task: m = 0 is outside the range [0.5, 5] of domain 'sm' (mass)"},
      {"m=1,d=0.1,k=10.5",
       "--task: k = 10.5 is outside the range [1, 10] of domain 'sm' (spring constant)"},
      {"m=1,d=-0.1,k=2", "--task: d = -0.1 is outside the range [0.01, 0.2] of domain 'sm'"},
      {"m=nan,d=0.1,k=2", "--task m: 'nan' is not finite"},
      {"m=1,d=inf,k=2", "--task d: 'inf' is not finite"},
      {"m=1e999,d=0.1,k=2", "--task m: '1e999' is not finite"},
      {"m=abc,d=0.1,k=2", "--task m: 'abc' is not a number"},
      {"m=1,d=0.1", "--task: missing task parameter(s) for domain 'sm': k"},
      {"m=1,d=0.1,k=2,q=3", "--task: domain 'sm' has no task parameter 'q'"},
  };
  for (const auto& [task, error] : cases) {
    SimulateRequest r = SimulateSmRequest();
    r.task = task;
    const std::string e = SimulateErrorOf(r);
    EXPECT_NE(e.find(error), std::string::npos) << task << ": " << e;
  }
  SimulateRequest edge = SimulateSmRequest();
  edge.task = "m=0.5,d=0.2,k=10";  // the ranges are closed
  EXPECT_NO_THROW(SimulateCsv(edge));
}

TEST(Simulate, X0AndThetaMustBeFiniteAndOfTheRightCount) {
  const std::vector<std::pair<std::function<void(SimulateRequest&)>, std::string>> cases = {
      {[](SimulateRequest& r) { r.x0 = "1,nan"; }, "--x0: 'nan' is not finite"},
      {[](SimulateRequest& r) { r.x0 = "1"; }, "--x0 has 1 values; domain 'sm' has state (p,v)"},
      {[](SimulateRequest& r) { r.x0 = "1,0,0"; }, "--x0 has 3 values"},
      {[](SimulateRequest& r) { r.x0 = "1,"; }, "--x0: '' is not a number"},
      {[](SimulateRequest& r) { r.x0 = "100,0"; }, "--x0 is outside the bounds of domain 'sm'"},
      {[](SimulateRequest& r) { r.theta = "-1,inf"; }, "--theta: 'inf' is not finite"},
      {[](SimulateRequest& r) { r.theta = "-1"; }, "--theta has 1 values; domain 'sm' needs d"},
      {[](SimulateRequest& r) { r.theta = "-1,x"; }, "--theta: 'x' is not a number"},
      {[](SimulateRequest& r) { r.actions_file = "a.csv"; },
       "give exactly one of --theta and --actions"},
      {[](SimulateRequest& r) { r.domain = "smm"; }, "unknown domain 'smm'"},
  };
  for (const auto& [set, error] : cases) {
    SimulateRequest r = SimulateSmRequest();
    set(r);
    const std::string e = SimulateErrorOf(r);
    EXPECT_NE(e.find(error), std::string::npos) << e;
  }
}

TEST(Simulate, AMalformedActionsFileIsRejectedWithFileLineAndCause) {
  SimulateFiles files;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {std::string("\x7f"
                   "ELF\x02\x01\x01\x00\x00",
                   9),
       ":1: binary data (byte 0x7f at column 1)"},
      {std::string("1\n2\n\x00\x00", 6), ":3: binary data (byte 0x00 at column 1)"},
      {"", ": no action rows (expected one row of 1 number(s) (F) per step)"},
      {"# only a comment\nF\n\n", ": no action rows"},
      {"nan\n1\n", ":1: value 1 'nan' is not finite"},
      {"F\n1\n-inf\n", ":3: value 1 '-inf' is not finite"},
      {"F\n1\n1e999\n", ":3: value 1 '1e999' is not finite"},
      {"F\n1\n2,3\n", ":3: expected 1 action value(s) (F), got 2"},
      {"F\n1\n2 3\n", ":3: expected 1 action value(s) (F), got 2"},
      {"1\nabc\n", ":2: value 1 'abc' is not a number (only the first line may be a header)"},
      {"F\nG\n1\n", ":2: value 1 'G' is not a number"},
      {"F,1\n2\n", ":1: value 1 'F' is not a number"},
  };
  int n = 0;
  for (const auto& [content, error] : cases) {
    SimulateRequest r = SimulateSmRequest();
    r.theta.clear();
    r.actions_file = files.Write("case" + std::to_string(n++) + ".csv", content);
    const std::string e = SimulateErrorOf(r);
    EXPECT_EQ(e.rfind(r.actions_file, 0) == 0 || e.rfind("--actions " + r.actions_file, 0) == 0,
              true)
        << "names the file first: " << e;
    EXPECT_NE(e.find(error), std::string::npos) << e;
  }
  SimulateRequest r = SimulateSmRequest();
  r.theta.clear();
  r.actions_file = files.dir().string();
  EXPECT_NE(SimulateErrorOf(r).find("is a directory"), std::string::npos);
  r.actions_file = (files.dir() / "missing.csv").string();
  EXPECT_NE(SimulateErrorOf(r).find("cannot read"), std::string::npos);
  r.actions_file = files.Write("two.csv", "F\n1\n2\n");
  r.steps = 3;
  EXPECT_EQ(SimulateErrorOf(r), "--steps 3 but " + r.actions_file + " has only 2 action rows");
  r.steps = 1;
  const std::string one = SimulateCsv(r);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 2);
  r.sigma = 0.1;
  EXPECT_EQ(SimulateErrorOf(r), "--sigma applies to --theta policies, not to --actions");
}

TEST(Simulate, ThetaAndItsOwnActionsGiveTheSameTrajectory) {
  // The two modes share the episode loop: feeding the actions the theta
  // policy printed reproduces its states and rewards exactly.
  SimulateRequest r;
  r.domain = "cartpole";
  r.task = "m_c=1,m_p=0.1,l=0.5,d=0.05";
  r.x0 = "0.1,0,0.2,0";
  r.theta = "1,2,30,5";
  r.steps = 20;
  const std::string by_theta = SimulateCsv(r);
  std::istringstream in(by_theta);
  std::string line, actions = "F\n";
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    actions += cells.at(5) + "\n";  // t, x, xdot, th, thdot, F, reward
  }
  SimulateFiles files;
  r.theta.clear();
  r.steps.reset();
  r.actions_file = files.Write("theta_actions.csv", actions);
  EXPECT_EQ(SimulateCsv(r), by_theta);
}

}  // namespace
}  // namespace tadell
