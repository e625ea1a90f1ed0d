// `tadell simulate`: one trajectory of a domain as CSV, for checking the
// dynamics against an independent implementation.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace tadell {

struct SimulateRequest {
  std::string domain;
  std::string task;          // "m=1,d=0.1,k=2"
  std::string x0;            // "1,0"
  std::string theta;         // "-1,-0.5" (action-major), or empty with actions_file
  std::string actions_file;  // rows of da numbers, or empty with theta
  double sigma = 0;          // policy noise; 0 = deterministic
  int steps = -1;            // -1: 100 with theta, the file's rows with actions
  std::uint64_t seed = 1;
  double action_cost = 0.1;
  double fail_reward = -10;
};

// The CSV: header `t,<state names>,<action names>,reward`, then one row per
// step h with t = h * dt, the state x_h, the action a_h and the reward r_h.
// Throws InputError for bad input (naming missing task parameters).
std::string SimulateCsv(const SimulateRequest& request);

// "a=1,b=2" -> {{"a",1},{"b",2}}; throws InputError naming `what`.
std::vector<std::pair<std::string, double>> ParseNamedNumbers(const std::string& text,
                                                              const std::string& what);
// "1,2,3" -> {1,2,3}; throws InputError naming `what`.
std::vector<double> ParseNumbers(const std::string& text, const std::string& what);

}  // namespace tadell
