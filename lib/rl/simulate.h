// `tadell simulate`: one trajectory of a domain as CSV, for checking the
// dynamics against an independent implementation.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace tadell {

// The most steps one simulation may take (a CSV of about 100 MB).
inline constexpr int kMaxSimulateSteps = 1000000;

// The arguments of `tadell simulate`, each checked by SimulateCsv (the
// command-line option it comes from is named in every error).
struct SimulateRequest {
  std::string domain;        // --domain: a registered domain
  std::string task;          // --task "m=1,d=0.1,k=2": every parameter, finite, in its range
  std::string x0;            // --x0 "1,0": ds finite numbers inside the failure bounds
  std::string theta;         // --theta "-1,-0.5" (action-major, d finite numbers), or empty
  std::string actions_file;  // --actions: rows of da finite numbers, or empty with theta
  double sigma = 0;          // --sigma: policy noise, finite, >= 0; 0 = deterministic
  // --steps, 1..kMaxSimulateSteps; unset: 100 with theta, the file's rows with actions.
  std::optional<int> steps;
  std::uint64_t seed = 1;    // --seed of the policy noise
  double action_cost = 0.1;  // --action-cost c_u: finite, >= 0 (as domain.action_cost)
  double fail_reward = -10;  // --fail-reward r_fail: finite (as domain.fail_reward)
};

// The CSV: header `t,<state names>,<action names>,reward`, then one row per
// step h with t = h * dt, the state x_h, the action a_h and the reward r_h.
// Throws InputError naming the option (and for the actions file its
// file:line) for bad input: an unknown domain; a missing, unknown,
// non-finite or out-of-range task parameter; an x0 or theta of the wrong
// length or with a non-finite entry, an x0 outside the failure bounds; a
// non-finite or negative --sigma or --action-cost, a non-finite
// --fail-reward; --steps outside 1..kMaxSimulateSteps or beyond the file's
// rows; an actions file that is binary, has no action rows, or a row with
// the wrong number of values, a non-finite value or text that is not a
// number (only the first line that is not blank or a # comment may be a
// header: one without any number).
std::string SimulateCsv(const SimulateRequest& request);

// "a=1,b=2" -> {{"a",1},{"b",2}}; throws InputError naming `what`.
std::vector<std::pair<std::string, double>> ParseNamedNumbers(const std::string& text,
                                                              const std::string& what);
// "1,2,3" -> {1,2,3}; throws InputError naming `what`.
std::vector<double> ParseNumbers(const std::string& text, const std::string& what);

}  // namespace tadell
