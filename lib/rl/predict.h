// `tadell predict`: the zero-shot policy of a saved TaDeLL or TaDeMTL model
// for a new task given only its parameters (Alg. 2: s~ = argmin
// ||phi - D s||^2 + mu0 ||s||_1, theta~ = L s~), optionally rolled out.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace tadell {

struct PredictRequest {
  std::string model;     // RUN/models/<method>_trial<r>.json, inside a run directory
  std::string task;      // "m=1,d=0.1,k=2": every task parameter of the run's domain
  bool simulate = false; // also roll the policy out and report its average reward
  std::string x0;        // start state for --simulate (default: the start box's centre)
  std::optional<int> steps;  // steps for --simulate, 1..kMaxSimulateSteps (unset: the run's horizon)
  double sigma = 0;      // policy noise for --simulate (default 0: deterministic)
  std::uint64_t seed = 1;
};

// The prediction as JSON: method, trial, the task, phi, the code s~ and
// theta~ (action-major), and with `simulate` the rollout's average reward.
// The descriptor map is the run's own (its config.yaml and the trial's
// training tasks), so for a task of the run the result equals the model's
// saved zero-shot policy bit for bit. Throws InputError naming bad or missing
// task parameters, a model without a descriptor basis, or a file that is
// not a model of a tadell run.
nlohmann::json Predict(const PredictRequest& request);

}  // namespace tadell
