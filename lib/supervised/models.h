// The saved models of a supervised trial (docs/results.md, "models/"): per
// learner, models/<method>_trial<r>.json in the RL family's format (L and
// D, and for every training task its alpha, Gamma, phi, s, rho and theta =
// L s, for every test task its phi, zero-shot code and theta), so that
// scripts/check_models.py re-computes its bases; and the trial's split,
// models/split_trial<r>.json (the tasks of each split, each task's training
// rows in draw order and evaluation rows, the stream), so that
// scripts/check_supervised.py re-computes alpha and Gamma from the data.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "supervised/config.h"
#include "supervised/methods.h"
#include "supervised/protocol.h"

namespace tadell {

nlohmann::json SupervisedModelJson(const std::string& method, int trial,
                                   const SupervisedConfig& config, const MethodInputs& in,
                                   const MethodModels& models,
                                   const std::vector<std::string>& train_names,
                                   const std::vector<std::string>& test_names);

nlohmann::json SplitJson(int trial, const SupervisedData& data, const TrialSplit& split);

}  // namespace tadell
